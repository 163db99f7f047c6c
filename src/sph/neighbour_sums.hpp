#pragma once
//! The density pass's kernel sums over one particle's neighbour list, in
//! lanes (docs/physics.md §3; docs/notes/sph.md "Sums in lanes"). The list
//! is a struct of arrays padded to a multiple of kLanes, and every sum keeps
//! kLanes partial sums, entry e going to lane e mod kLanes, added in lane
//! order at the end. The compiler turns the lane loops into SIMD
//! instructions; the order of every sum is fixed by the list, so the result
//! does not depend on the thread count.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/vec.hpp"
#include "sph/density.hpp"
#include "sph/kernels.hpp"

namespace virial::sph {

//! Partial sums per sum: eight doubles are one AVX-512 register (two AVX2 ones).
inline constexpr std::size_t kLanes = 8;

//! n rounded up to a multiple of kLanes: the length of a padded list.
constexpr std::size_t padded_length(std::size_t n) {
  return (n + kLanes - 1) / kLanes * kLanes;
}

//! The candidates of one particle within its search radius R, as arrays of
//! kLanes-padded length. A padding entry has r = +inf, m = 0, dx = 0 (and
//! dv = 0, sign = 0): every kernel sum takes q = min(r / h, 1), at which each
//! kernel and its derivative are exactly 0, so padding adds exact zeros.
template <int Dim>
struct NeighbourList {
  std::vector<double> r;                    //!< |x_i - x_j| [L]
  std::vector<double> rinv;                 //!< 1 / r, 0 for r = 0 [1/L]
  std::vector<double> m;                    //!< m_j [M]
  std::array<std::vector<double>, Dim> dx;  //!< x_i - x_j, per component [L]
  std::vector<std::uint32_t> j;             //!< store index (padding: 0)
  //! Staged by stage_velocities for the velocity sums (padding: 0):
  std::array<std::vector<double>, Dim> dv;  //!< v_i - v_j, per component [L/T]
  std::vector<double> sign;                 //!< sign of the neighbour's div_v_prev
  std::size_t n = 0;                        //!< entries that are candidates
  std::size_t padded = 0;                   //!< n rounded up to kLanes
  bool staged = false;                      //!< dv and sign belong to this list

  //! Room for `count` entries plus the padding.
  void reserve(std::size_t count) {
    const std::size_t need = count + kLanes;
    if (r.size() >= need) return;
    for (auto* v : {&r, &rinv, &m, &sign}) v->resize(need);
    for (int d = 0; d < Dim; ++d) {
      dx[d].resize(need);
      dv[d].resize(need);
    }
    j.resize(need);
  }

  //! After the n entries are written: pads to kLanes, fills r from r^2 and 1/r.
  void finish(std::size_t count) {
    n = count;
    padded = padded_length(count);
    for (std::size_t e = n; e < padded; ++e) {
      r[e] = std::numeric_limits<double>::infinity();
      m[e] = 0.0;
      j[e] = 0;
      for (int d = 0; d < Dim; ++d) dx[d][e] = 0.0;
    }
    for (std::size_t e = 0; e < padded; ++e) {
      r[e] = std::sqrt(r[e]);
      rinv[e] = r[e] > 0.0 ? 1.0 / r[e] : 0.0;
    }
    staged = false;
  }
};

namespace detail_lanes {

inline double add_lanes(const std::array<double, kLanes>& a) {
  double s = 0.0;
  for (const double x : a) s += x;
  return s;
}

}  // namespace detail_lanes

//! rho and d rho / d h at h over the list (self with r = 0), the shape sums
//! normalised once at the end; n_within counts r < h, as the h iteration's.
template <Kernel K>
DensitySums density_sums(const NeighbourList<K::dim>& nl, double h) {
  const double hinv = 1.0 / h;
  std::array<double, kLanes> sw{}, sdh{}, nw{}, nd{};
  for (std::size_t k = 0; k < nl.padded; k += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double r = nl.r[k + l], m = nl.m[k + l];
      const double q = std::min(r * hinv, 1.0);
      const double w = K::w_q(q);
      sw[l] += m * w;
      sdh[l] += m * (K::dim * w + q * K::dw_q(q));
      nw[l] += r < h ? 1.0 : 0.0;
      nd[l] += (r < h) & (r > 0.0) ? 1.0 : 0.0;
    }
  }
  DensitySums s;
  s.rho = K::w_norm(hinv) * detail_lanes::add_lanes(sw);
  s.drho_dh = -K::dw_norm(hinv) * detail_lanes::add_lanes(sdh);
  s.n_within = static_cast<int>(detail_lanes::add_lanes(nw));
  s.n_distinct = static_cast<int>(detail_lanes::add_lanes(nd));
  return s;
}

//! The density sums at h and, in the same loop (the kernel evaluated once
//! per pair), the velocity gradient sum and the sign sum of the shear
//! limiter (needs stage_velocities). div v and curl v are the trace and the
//! antisymmetric part of the gradient sum.
template <Kernel K>
DensitySums density_and_velocity_sums(const NeighbourList<K::dim>& nl, double h, VelocitySums& vs,
                                      ShearSums<K::dim>& ss) {
  constexpr int Dim = K::dim;
  const double hinv = 1.0 / h;
  const double dnorm = K::dw_norm(hinv);
  std::array<double, kLanes> sw{}, sdh{}, nw{}, nd{}, sg{};
  std::array<std::array<double, kLanes>, Dim * Dim> grad{};
  for (std::size_t k = 0; k < nl.padded; k += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::size_t e = k + l;
      const double r = nl.r[e], m = nl.m[e];
      const double q = std::min(r * hinv, 1.0);
      const double w = K::w_q(q), dw = K::dw_q(q);
      sw[l] += m * w;
      sdh[l] += m * (K::dim * w + q * dw);
      nw[l] += r < h ? 1.0 : 0.0;
      nd[l] += (r < h) & (r > 0.0) ? 1.0 : 0.0;
      sg[l] += nl.sign[e] * m * w;
      const double g = m * dnorm * dw * nl.rinv[e];  // m_j dW/dr / r_j, 0 at r = 0
      for (int a = 0; a < Dim; ++a) {
        const double g_dv = g * nl.dv[a][e];
        for (int b = 0; b < Dim; ++b) grad[a * Dim + b][l] += g_dv * nl.dx[b][e];
      }
    }
  }
  DensitySums s;
  s.rho = K::w_norm(hinv) * detail_lanes::add_lanes(sw);
  s.drho_dh = -K::dw_norm(hinv) * detail_lanes::add_lanes(sdh);
  s.n_within = static_cast<int>(detail_lanes::add_lanes(nw));
  s.n_distinct = static_cast<int>(detail_lanes::add_lanes(nd));
  ss = ShearSums<Dim>{};
  for (int c = 0; c < Dim * Dim; ++c) ss.grad[c] = detail_lanes::add_lanes(grad[c]);
  ss.sign_w = detail_lanes::add_lanes(sg);
  vs = velocity_sums_from_gradient<Dim>(ss);
  return s;
}

}  // namespace virial::sph
