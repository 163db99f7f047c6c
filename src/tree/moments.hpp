#pragma once
//! The node moments of the octree (mass, centre of mass, raw second moment,
//! bounding box, h_max): a leaf's from its particles, an inner node's from
//! its children by the parallel-axis theorem. One copy of the arithmetic for
//! tree::refit (tree/octree.cpp) and the locally essential tree of several
//! processes (parallel/let_assembly.cpp), which must agree bit for bit: the
//! assembled tree's moments are then the one-process tree's
//! (docs/notes/parallel.md "Gravity: the locally essential tree").
#include <algorithm>
#include <cstdint>
#include <limits>

#include "core/particle_store.hpp"
#include "tree/octree.hpp"

namespace virial::tree {

//! Adds the symmetric outer product m d d^T to q, in Quad component order.
template <int Dim>
inline void add_outer(typename Octree<Dim>::Quad& q, double m, const Vec<Dim>& d) {
  for (int b = 0; b < Dim; ++b)
    for (int a = 0; a <= b; ++a) q[quad_index(a, b)] += m * d[a] * d[b];
}

//! Moments of leaf n from its particles: rows row(k) of `s`, for k in
//! [begin[n], end[n]) (the identity for the tree's own store). `s` needs the
//! store's pos, mass, type and (when `gas`) h.
template <int Dim, class Rows, class RowOf>
void leaf_moments(Octree<Dim>& t, std::int32_t n, const Rows& s, RowOf&& row, bool gas) {
  using V = Vec<Dim>;
  const std::uint32_t b = t.begin[n], e = t.end[n];
  t.quad[n].setZero();
  if (b == e) {
    t.bbox_lo[n] = t.bbox_hi[n] = t.com[n] = t.centre[n];
    t.h_max[n] = 0.0;
    t.mass[n] = 0.0;
    return;
  }
  // Sums about the first particle (not the origin) keep the digits of a
  // small, far leaf.
  const V x0 = s.pos[row(b)];
  V lo = x0, hi = x0, sum = V::Zero();
  double m = 0.0, hmax = 0.0;
  for (std::uint32_t k = b; k < e; ++k) {
    const std::size_t i = row(k);
    const V& x = s.pos[i];
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
    m += s.mass[i];
    sum += s.mass[i] * (x - x0);
    if (gas && s.type[i] == ParticleType::Gas) hmax = std::max(hmax, s.h[i]);
  }
  const V c = m > 0.0 ? V(x0 + sum / m) : V(0.5 * (lo + hi));
  for (std::uint32_t k = b; k < e; ++k) {
    const std::size_t i = row(k);
    add_outer<Dim>(t.quad[n], s.mass[i], V(s.pos[i] - c));
  }
  t.bbox_lo[n] = lo;
  t.bbox_hi[n] = hi;
  t.h_max[n] = hmax;
  t.mass[n] = m;
  t.com[n] = c;
}

//! Moments of inner node n from its children (parallel-axis theorem).
template <int Dim>
void inner_moments(Octree<Dim>& t, std::int32_t n) {
  using V = Vec<Dim>;
  const std::int32_t c0 = t.first_child[n];
  // Reference point near the particles (not the cell centre, which may be far
  // from a small clump and would cost digits).
  std::int32_t cref = c0;
  while (t.count(cref) == 0) ++cref;
  const V ref = t.com[cref];
  V lo = V::Constant(std::numeric_limits<double>::infinity()), hi = -lo, sum = V::Zero();
  double m = 0.0, hmax = 0.0;
  for (int k = 0; k < Octree<Dim>::kChildren; ++k) {
    const std::int32_t c = c0 + k;
    if (t.count(c) == 0) continue;
    lo = lo.cwiseMin(t.bbox_lo[c]);
    hi = hi.cwiseMax(t.bbox_hi[c]);
    hmax = std::max(hmax, t.h_max[c]);
    m += t.mass[c];
    sum += t.mass[c] * (t.com[c] - ref);
  }
  const V com = m > 0.0 ? V(ref + sum / m) : V(0.5 * (lo + hi));
  typename Octree<Dim>::Quad q = Octree<Dim>::Quad::Zero();
  for (int k = 0; k < Octree<Dim>::kChildren; ++k) {
    const std::int32_t c = c0 + k;
    if (t.count(c) == 0) continue;
    q += t.quad[c];
    add_outer<Dim>(q, t.mass[c], V(t.com[c] - com));
  }
  t.bbox_lo[n] = lo;
  t.bbox_hi[n] = hi;
  t.h_max[n] = hmax;
  t.mass[n] = m;
  t.com[n] = com;
  t.quad[n] = q;
}

}  // namespace virial::tree
