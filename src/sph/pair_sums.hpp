#pragma once
//! The force pass's sums over one target's neighbour pairs, in lanes
//! (docs/physics.md §5-6; docs/notes/sph.md "Sums in lanes"), as the density
//! pass's (sph/neighbour_sums.hpp): the pairs' data are staged into arrays
//! padded to a multiple of kLanes, every sum keeps kLanes partial sums and
//! adds them in lane order, so the result does not depend on the thread
//! count, and each pair's scalars are hydro_pair's (bitwise symmetric in the
//! two particles: the pair forces cancel to round-off).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "sph/conduction.hpp"
#include "sph/forces.hpp"
#include "sph/neighbour_sums.hpp"

namespace virial::sph {

//! One target's pairs as arrays: the separation, velocity difference and
//! neighbour state of each, and (filled by hydro_pair_sums) the pair's r,
//! 1 / r, w = v_ab . x_ab / r and kernel gradients for loops that follow.
//! Padding pairs have m = 0, r = 2 h_a (outside both kernels), rho = 1 and
//! zero speeds: they add exact zeros.
template <int Dim>
struct PairList {
  std::array<std::vector<double>, Dim> dx, dv;  //!< x_a - x_b, v_a - v_b (+ Hubble flow)
  std::vector<double> m, rho, p_term, c, visc, hinv, dw_norm;  //!< of b (HydroState)
  std::vector<double> u, alpha_cond;                           //!< of b (conduction only)
  std::vector<double> r, rinv, w, dw_a, dw_b;                  //!< out, per pair
  std::size_t n = 0, padded = 0;

  //! Room for `count` pairs plus the padding.
  void reserve(std::size_t count) {
    const std::size_t need = count + kLanes;
    if (m.size() >= need) return;
    for (auto* v : {&m, &rho, &p_term, &c, &visc, &hinv, &dw_norm, &u, &alpha_cond, &r, &rinv, &w,
                    &dw_a, &dw_b})
      v->resize(need);
    for (int d = 0; d < Dim; ++d) {
      dx[d].resize(need);
      dv[d].resize(need);
    }
  }

  //! Stores pair e's neighbour state.
  void set_state(std::size_t e, double mass, const HydroState& b) {
    m[e] = mass;
    rho[e] = b.rho;
    p_term[e] = b.p_term;
    c[e] = b.c;
    visc[e] = b.visc;
    hinv[e] = b.hinv;
    dw_norm[e] = b.dw_norm;
  }

  //! After n pairs are written: pads to kLanes around a target of support h_a.
  void finish(std::size_t count, double h_a, double u_a) {
    n = count;
    padded = padded_length(count);
    for (std::size_t e = n; e < padded; ++e) {
      for (int d = 0; d < Dim; ++d) dx[d][e] = dv[d][e] = 0.0;
      dx[0][e] = 2.0 * h_a;
      set_state(e, 0.0, HydroState{0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0});
      u[e] = u_a;
      alpha_cond[e] = 0.0;
    }
  }
};

//! What a target gathers from its pairs.
template <int Dim>
struct PairSums {
  Vec<Dim> acc = Vec<Dim>::Zero();  //!< hydro acceleration [L/T^2]
  double dA = 0.0;                  //!< sum m_b Pi_ab dWbar/dr w (Springel 2005 eq. 10's sum)
  double v_sig = 0.0;               //!< largest signal speed, at least c_a [L/T]
  double du_cond = 0.0;             //!< conduction du_a/dt (C enabled)
  double lap_u = 0.0;               //!< Brookshaw's lap u_a (C enabled)
};

//! The sums of target a (state `a`, u_a and alpha_u,a for conduction) over
//! its staged pairs, with mu = fac_mu w in the viscosity. With
//! `keep_pair_terms`, each pair's r, 1 / r, w and kernel gradients stay in
//! the list (the magnetic terms' loop reads them).
template <Kernel K, Viscosity V, Conduction C, bool keep_pair_terms>
PairSums<K::dim> hydro_pair_sums(const HydroState& target, double u_a, double alpha_cond_a,
                                 PairList<K::dim>& pl, double fac_mu, const V& viscosity_in) {
  constexpr int Dim = K::dim;
  // Copies: no store to the list can alias them (else the loop stays scalar).
  const HydroState a = target;
  const V viscosity = viscosity_in;
  std::array<std::array<double, kLanes>, Dim> acc{};
  std::array<double, kLanes> dA{}, du{}, lap{}, vsig;
  vsig.fill(a.c);
  for (std::size_t k = 0; k < pl.padded; k += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::size_t e = k + l;
      double r2 = 0.0, dvdx = 0.0;
      for (int d = 0; d < Dim; ++d) {
        r2 += pl.dx[d][e] * pl.dx[d][e];
        dvdx += pl.dv[d][e] * pl.dx[d][e];
      }
      const double rinv = 1.0 / std::sqrt(r2);
      const double r = r2 * rinv;
      const double w = dvdx * rinv;
      const HydroState b{0.0,        pl.rho[e],  pl.p_term[e], pl.c[e],
                         pl.visc[e], pl.hinv[e], pl.dw_norm[e]};
      const PairTerms pt = hydro_pair<K>(a, b, r, fac_mu * w, viscosity);
      const double mb = pl.m[e];
      const double f = mb * pt.s * rinv;
      for (int d = 0; d < Dim; ++d) acc[d][l] -= f * pl.dx[d][e];
      dA[l] += mb * pt.visc * w;
      vsig[l] = std::max(vsig[l], pt.v_sig);
      if constexpr (C::enabled) {
        // w, not mu: with the comoving u, rho and dW/dr the sum is a^2 times
        // the physical du/dt times d A / du, as dA above.
        const double du_ab = u_a - pl.u[e];
        du[l] += mb * du_ab *
                 C::pair_coefficient(alpha_cond_a, pl.alpha_cond[e], w, pt.dw_a, pt.dw_b, a.rho,
                                     pl.rho[e]);
        lap[l] += C::laplacian_term(mb, pl.rho[e], du_ab, pt.dw_a, r);
      }
      if constexpr (keep_pair_terms) {
        pl.r[e] = r;
        pl.rinv[e] = rinv;
        pl.w[e] = w;
        pl.dw_a[e] = pt.dw_a;
        pl.dw_b[e] = pt.dw_b;
      }
    }
  }
  PairSums<Dim> s;
  for (int d = 0; d < Dim; ++d) s.acc[d] = detail_lanes::add_lanes(acc[d]);
  s.dA = detail_lanes::add_lanes(dA);
  s.v_sig = *std::max_element(vsig.begin(), vsig.end());
  s.du_cond = detail_lanes::add_lanes(du);
  s.lap_u = detail_lanes::add_lanes(lap);
  return s;
}

}  // namespace virial::sph
