#pragma once
//! The per-particle tests on a leaf's neighbour candidates (docs/notes/sph.md
//! "Sums in lanes"): the candidates' positions, h and masses come as arrays
//! from the tree's cut (tree/candidate_set.hpp), so that each of the leaf's
//! particles tests them with contiguous loads in SIMD lanes and keeps the
//! ones that pass branch-free.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/box.hpp"
#include "core/vec.hpp"
#include "tree/candidate_set.hpp"

namespace virial::sph {

template <int Dim>
struct CandidateArrays {
  tree::CandidateSet<Dim> set;              //!< the leaf's candidates (filled by the tree's cut)
  std::vector<double> r2;                   //!< squared distance to the current particle [L^2]
  std::array<std::vector<double>, Dim> dx;  //!< its separation x_i - x_j, wrapped [L]
  std::vector<std::uint32_t> kept;          //!< positions (in set) that passed
  std::vector<std::uint8_t> flags;          //!< keep()'s test results

  std::size_t size() const { return set.size(); }

  //! Room in the per-particle arrays for the current set (call once it is filled).
  void prepare() {
    const std::size_t n = size();
    if (r2.size() >= n) return;
    for (auto& v : dx) v.resize(n);
    r2.resize(n);
    kept.resize(n);
    flags.resize(n);
  }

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
      const double* __restrict in = set.x[d].data();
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
