#pragma once
//! A leaf's neighbour candidates as arrays (docs/notes/sph.md "Sums in
//! lanes"): their positions and one more per-candidate value (the mass for
//! the density pass, h for the force pass) gathered from the store once per
//! leaf, so that each of the leaf's particles tests the candidates with
//! contiguous loads in SIMD lanes and keeps the ones that pass branch-free.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/vec.hpp"

namespace virial::sph {

template <int Dim>
struct CandidateArrays {
  std::array<std::vector<double>, Dim> x;   //!< positions [L]
  std::vector<double> value;                //!< the caller's per-candidate value
  std::vector<std::uint32_t> index;         //!< store index
  std::vector<double> r2;                   //!< squared distance to the current particle [L^2]
  std::array<std::vector<double>, Dim> dx;  //!< its separation x_i - x_j, wrapped [L]
  std::vector<std::uint32_t> kept;          //!< positions (in these arrays) that passed
  std::vector<std::uint8_t> flags;          //!< keep()'s test results

  //! Gathers pos[j] and value[j] of the candidates `cand`.
  void stage(std::span<const Vec<Dim>> pos, std::span<const double> values,
             std::span<const std::uint32_t> cand) {
    const std::size_t n = cand.size();
    for (auto& v : x) v.resize(n);
    for (auto& v : dx) v.resize(n);
    value.resize(n);
    r2.resize(n);
    kept.resize(n);
    flags.resize(n);
    index.assign(cand.begin(), cand.end());
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t j = cand[k];
      for (int d = 0; d < Dim; ++d) x[d][k] = pos[j][d];
      value[k] = values[j];
    }
  }

  std::size_t size() const { return index.size(); }

  //! r2 and dx of every candidate to xi, wrapped as Box::separation does
  //! (the same values: one image within half a side).
  void distances(const Box<Dim>& box, const Vec<Dim>& xi) {
    const std::size_t n = size();
    for (std::size_t k = 0; k < n; ++k) r2[k] = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double L = box.periodic ? box.size[d] : 0.0, half = 0.5 * L;
      const bool periodic = box.periodic;
      const double xd = xi[d];
      double* __restrict out = dx[d].data();
      const double* __restrict in = x[d].data();
      double* __restrict sq = r2.data();
      for (std::size_t k = 0; k < n; ++k) {
        double s = xd - in[k];
        if (periodic) s = s > half ? s - L : (s < -half ? s + L : s);
        out[k] = s;
        sq[k] += s * s;
      }
    }
  }

  //! kept = the positions k with pass(k), in order; returns how many. The
  //! tests first, in lanes, then the compaction, branch-free.
  template <class Pass>
  std::size_t keep(Pass&& pass) {
    const std::size_t n = size();
    std::uint8_t* __restrict f = flags.data();
    for (std::size_t k = 0; k < n; ++k) f[k] = pass(k) ? 1 : 0;
    std::size_t c = 0;
    for (std::size_t k = 0; k < n; ++k) {
      kept[c] = static_cast<std::uint32_t>(k);
      c += f[k];
    }
    return c;
  }
};

}  // namespace virial::sph
