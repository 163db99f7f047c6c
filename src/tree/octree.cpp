//! Octree construction (Morton-sorted, top-down) and bottom-up refit of the
//! node moments. Barnes & Hut 1986 (Nature 324, 446) for the tree; the moments
//! are the monopole and raw second moment used by the gravity walk.
#include "tree/octree.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <parallel/algorithm>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "tree/keys.hpp"
#include "tree/moments.hpp"

namespace virial::tree {

namespace {

struct KeyIndex {
  std::uint64_t key;
  std::uint32_t index;
  bool operator<(const KeyIndex& o) const {
    return key < o.key || (key == o.key && index < o.index);
  }
};

//! Chooses the cubic root cell: the (largest side of the) periodic box, or
//! the particles' bounding box, slightly enlarged, when open.
template <int Dim>
void choose_root(const ParticleStore<Dim>& store, const Box<Dim>& box, Vec<Dim>& lo, double& size) {
  using V = Vec<Dim>;
  if (box.periodic) {
    lo = V::Zero();
    size = box.size.maxCoeff();
    if (!(size > 0.0)) throw InputError("tree::build: periodic box with non-positive size");
    return;
  }
  const std::size_t n = store.size();
  if (n == 0) {
    lo = V::Zero();
    size = 1.0;
    return;
  }
  V blo = store.pos[0], bhi = store.pos[0];
  for (std::size_t i = 1; i < n; ++i) {
    blo = blo.cwiseMin(store.pos[i]);
    bhi = bhi.cwiseMax(store.pos[i]);
  }
  if (!blo.allFinite() || !bhi.allFinite())
    throw InputError("tree::build: non-finite particle position");
  const double ext = (bhi - blo).maxCoeff();
  const double scale = std::max(blo.cwiseAbs().maxCoeff(), bhi.cwiseAbs().maxCoeff());
  if (ext > 0.0) {
    size = ext * (1.0 + 1e-6) + 1e-12 * scale;
  } else {
    size = scale > 0.0 ? 1e-6 * scale : 1.0;
  }
  lo = 0.5 * (blo + bhi) - V::Constant(0.5 * size);
}

//! Splits node n (already filled) into kChildren contiguous children, depth first.
template <int Dim>
void split(Octree<Dim>& t, std::int32_t n, int max_depth, std::uint32_t leaf_size) {
  constexpr int K = Octree<Dim>::kChildren;
  const std::uint32_t b = t.begin[n], e = t.end[n];
  const int d = t.depth[n];
  if (e - b <= leaf_size || d >= max_depth) {
    if (e > b) t.leaves.push_back(n);
    return;
  }
  const int shift = (kKeyBits<Dim> - d - 1) * Dim;
  const std::uint64_t base = (t.keys[b] >> (shift + Dim)) << (shift + Dim);
  const auto c0 = static_cast<std::int32_t>(t.size());
  t.first_child[n] = c0;
  const double hs = 0.5 * t.half_size[n];
  const int lev = d + 1;  // children's level: centres from their key prefix (no drift)
  const auto* kb = t.keys.data();
  std::uint32_t start = b;
  for (int k = 0; k < K; ++k) {
    std::uint32_t stop = e;
    if (k + 1 < K) {
      const std::uint64_t bound = base + (static_cast<std::uint64_t>(k + 1) << shift);
      stop = static_cast<std::uint32_t>(
          std::partition_point(kb + start, kb + e, [&](std::uint64_t x) { return x < bound; }) -
          kb);
    }
    const auto q = morton_decode<Dim>(base + (static_cast<std::uint64_t>(k) << shift));
    Vec<Dim> c;
    for (int a = 0; a < Dim; ++a)
      c[a] = t.root_lo[a] + (static_cast<double>(q[a] >> (kKeyBits<Dim> - lev)) + 0.5) * (2.0 * hs);
    t.first_child.push_back(-1);
    t.begin.push_back(start);
    t.end.push_back(stop);
    t.depth.push_back(static_cast<std::uint8_t>(d + 1));
    t.centre.push_back(c);
    t.half_size.push_back(hs);
    start = stop;
  }
  for (int k = 0; k < K; ++k) split(t, c0 + k, max_depth, leaf_size);
}

//! Moments of the whole subtree of n, post-order.
template <int Dim>
void refit_subtree(Octree<Dim>& t, const ParticleStore<Dim>& s, std::int32_t n, bool gas) {
  if (t.is_leaf(n)) {
    leaf_moments(t, n, s, std::identity{}, gas);
    return;
  }
  for (int k = 0; k < Octree<Dim>::kChildren; ++k) refit_subtree(t, s, t.first_child[n] + k, gas);
  inner_moments(t, n);
}

template <class T>
std::size_t vec_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace

template <int Dim>
std::size_t Octree<Dim>::bytes() const {
  return vec_bytes(first_child) + vec_bytes(begin) + vec_bytes(end) + vec_bytes(depth) +
         vec_bytes(centre) + vec_bytes(half_size) + vec_bytes(bbox_lo) + vec_bytes(bbox_hi) +
         vec_bytes(h_max) + vec_bytes(mass) + vec_bytes(com) + vec_bytes(quad) + vec_bytes(leaves) +
         vec_bytes(keys);
}

template <int Dim>
void check_build(const ParticleStore<Dim>& store, const TreeParams& params) {
  if (store.size() >= std::numeric_limits<std::uint32_t>::max())
    throw InputError("tree::build: more than 2^32 - 1 particles in one store");
  if (params.leaf_size < 1) throw InputError("tree::build: leaf_size must be >= 1");
}

template <int Dim>
Octree<Dim> build(ParticleStore<Dim>& store, const Box<Dim>& box, const TreeParams& params) {
  check_build(store, params);
  Vec<Dim> lo;
  double size = 0;
  choose_root(store, box, lo, size);
  return build_in_cell(store, params, lo, size);
}

template <int Dim>
Octree<Dim> build_in_cell(ParticleStore<Dim>& store, const TreeParams& params,
                          const Vec<Dim>& root_lo, double root_size) {
  check_build(store, params);
  if (!(root_size > 0) || !std::isfinite(root_size) || !root_lo.allFinite())
    throw std::invalid_argument("tree::build_in_cell: root cell must be finite with size > 0");
  Octree<Dim> t;
  const std::size_t n = store.size();
  t.root_lo = root_lo;
  t.root_size = root_size;

  // Keys, sorted with the store index as tie-breaker (a total order, so the
  // result does not depend on the sort's thread count).
  compute_keys<Dim>(store.pos, t.root_lo, t.root_size, t.keys);
  std::vector<KeyIndex> ki(n);
  for (std::size_t i = 0; i < n; ++i) ki[i] = {t.keys[i], static_cast<std::uint32_t>(i)};
  if (n > 4096 && omp_get_max_threads() > 1) {
    __gnu_parallel::sort(ki.begin(), ki.end());
  } else {
    std::sort(ki.begin(), ki.end());
  }
  {
    std::vector<std::uint32_t> order(n);
    for (std::size_t i = 0; i < n; ++i) {
      order[i] = ki[i].index;
      t.keys[i] = ki[i].key;
    }
    std::vector<KeyIndex>().swap(ki);
    // A store already in curve order (redistributed, or a distributed run's
    // SPH work store) keeps its fields: no copy.
    bool sorted = true;
    for (std::size_t i = 0; i < n && sorted; ++i) sorted = order[i] == i;
    if (!sorted) store.permute(order);
  }

  // Nodes, top-down and depth first: children are contiguous, the leaves come
  // out in curve order.
  const int max_depth =
      params.max_depth > 0 ? std::min(params.max_depth, kKeyBits<Dim>) : kKeyBits<Dim>;
  t.first_child.push_back(-1);
  t.begin.push_back(0);
  t.end.push_back(static_cast<std::uint32_t>(n));
  t.depth.push_back(0);
  t.centre.push_back(t.root_lo + Vec<Dim>::Constant(0.5 * t.root_size));
  t.half_size.push_back(0.5 * t.root_size);
  split(t, 0, max_depth, static_cast<std::uint32_t>(params.leaf_size));
  t.first_child.shrink_to_fit();
  t.begin.shrink_to_fit();
  t.end.shrink_to_fit();
  t.depth.shrink_to_fit();
  t.centre.shrink_to_fit();
  t.half_size.shrink_to_fit();
  t.leaves.shrink_to_fit();

  refit(t, store);
  return t;
}

template <int Dim>
void refit(Octree<Dim>& t, const ParticleStore<Dim>& s) {
  const std::size_t nn = t.size();
  if (s.size() != (nn ? t.end[0] : 0))
    throw std::invalid_argument("tree::refit: store size differs from the tree's");
  t.bbox_lo.resize(nn);
  t.bbox_hi.resize(nn);
  t.h_max.resize(nn);
  t.mass.resize(nn);
  t.com.resize(nn);
  t.quad.resize(nn);
  if (nn == 0) return;
  const bool gas = s.has_gas_fields() && s.h.size() == s.size();

  // Parallel over the subtrees below a cut level (one task each, no barrier
  // per level), then the few nodes above the cut serially. Every node is
  // computed by the same arithmetic whatever the thread count.
  std::vector<std::size_t> per_level(kKeyBits<Dim> + 2, 0);
  int max_d = 0;
  for (std::size_t i = 0; i < nn; ++i) {
    ++per_level[t.depth[i]];
    max_d = std::max<int>(max_d, t.depth[i]);
  }
  int cut = 0;
  while (cut < max_d && per_level[cut] < 256) ++cut;
  std::vector<std::int32_t> roots, top;
  roots.reserve(per_level[cut]);
  for (std::size_t i = 0; i < nn; ++i) {
    if (t.depth[i] == cut)
      roots.push_back(static_cast<std::int32_t>(i));
    else if (t.depth[i] < cut)
      top.push_back(static_cast<std::int32_t>(i));
  }
  const auto nroots = static_cast<std::ptrdiff_t>(roots.size());
#pragma omp parallel for schedule(dynamic, 4) if (nn > 8192)
  for (std::ptrdiff_t k = 0; k < nroots; ++k) refit_subtree(t, s, roots[k], gas);
  // children have larger indices than their parent: reverse order is bottom-up
  for (std::size_t k = top.size(); k-- > 0;) {
    const std::int32_t n = top[k];
    if (t.is_leaf(n))
      leaf_moments(t, n, s, std::identity{}, gas);
    else
      inner_moments(t, n);
  }
}

#define VIRIAL_INSTANTIATE(D)                                                              \
  template struct Octree<D>;                                                               \
  template Octree<D> build<D>(ParticleStore<D>&, const Box<D>&, const TreeParams&);        \
  template Octree<D> build_in_cell<D>(ParticleStore<D>&, const TreeParams&, const Vec<D>&, \
                                      double);                                             \
  template void refit<D>(Octree<D>&, const ParticleStore<D>&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::tree
