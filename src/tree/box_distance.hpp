#pragma once
//! The one box-to-box distance of the tree walks (neighbour search, gravity
//! groups): boxes given by centre and half-width.
#include <algorithm>
#include <cmath>

#include "core/vec.hpp"

namespace virial::tree {

//! Squared distance between the box c +- w and the box qc +- qw (0 when they
//! overlap or touch); minimum image per dimension when Periodic, as
//! Box::separation: |d| > L/2 -> L - |d|.
//! Always inlined and branch-free: the walks call it for every node and
//! candidate, and GCC kept the periodic version out of line.
template <int Dim, bool Periodic = false>
[[gnu::always_inline]] inline double box_gap2(const Vec<Dim>& L, const Vec<Dim>& c,
                                              const Vec<Dim>& w, const Vec<Dim>& qc,
                                              const Vec<Dim>& qw) {
  double g2 = 0.0;
  for (int a = 0; a < Dim; ++a) {
    double d = std::abs(c[a] - qc[a]);
    // The minimum image, L - d where d > L / 2, as a min: the same value
    // (L - d > d below L / 2, equal at it).
    if constexpr (Periodic) d = std::min(d, L[a] - d);
    // max(x, 0) as (x + |x|) / 2, exact in both cases: the candidate filters'
    // outcome is unpredictable, and the compiler turns `if (x > 0)` and even
    // std::max here into a branch.
    const double x = d - w[a] - qw[a];
    const double g = 0.5 * (x + std::abs(x));
    g2 += g * g;
  }
  return g2;
}

//! box_gap2 of two open-boundary boxes given by their corners [alo, ahi], [blo, bhi].
template <int Dim>
inline double box_gap2_corners(const Vec<Dim>& alo, const Vec<Dim>& ahi, const Vec<Dim>& blo,
                               const Vec<Dim>& bhi) {
  const Vec<Dim> zero = Vec<Dim>::Zero();
  return box_gap2<Dim, false>(zero, 0.5 * (alo + ahi), 0.5 * (ahi - alo), 0.5 * (blo + bhi),
                              0.5 * (bhi - blo));
}

}  // namespace virial::tree
