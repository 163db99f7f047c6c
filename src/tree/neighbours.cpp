//! Neighbour search over the octree (see neighbours.hpp). Interaction lists
//! per leaf as in SPH-EXA/SWIFT practice: one walk per walk group, cut down
//! to each leaf's box, then an exact per-particle filter.
#include "tree/neighbours.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "tree/box_distance.hpp"

namespace virial::tree {

namespace {

//! Round-off margin added to every search radius so the candidates stay a
//! superset of the exact test despite the centre/half-width arithmetic.
inline double margin(double radius, double scale) {
  return 1e-12 * radius + 1e-13 * scale;
}

template <int Dim>
void check_radius(const Box<Dim>& box, double radius, const char* who) {
  if (box.periodic && !(2.0 * radius < box.size.minCoeff())) {
    throw InputError(std::string(who) + ": search radius " + std::to_string(radius) +
                     " is not below half the smallest periodic box side " +
                     std::to_string(box.size.minCoeff()) +
                     "; use a larger box or fewer neighbours");
  }
}

//! A box query: the box's centre and half-width, the squared search radius
//! with its round-off margin, and the coordinate scale of that margin.
template <int Dim>
struct BoxQuery {
  Vec<Dim> qc, qw;
  double r2, scale;
};

template <int Dim>
BoxQuery<Dim> box_query(const Octree<Dim>& tree, const Vec<Dim>& lo, const Vec<Dim>& hi,
                        double radius) {
  BoxQuery<Dim> q{0.5 * (lo + hi), 0.5 * (hi - lo), 0.0, 0.0};
  q.scale = std::max({tree.bbox_lo[0].cwiseAbs().maxCoeff(), tree.bbox_hi[0].cwiseAbs().maxCoeff(),
                      lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()});
  const double r = radius + margin(radius, q.scale);
  q.r2 = r * r;
  return q;
}

//! Calls f(periodic, symmetric) with both as compile-time constants.
template <class F>
void with_modes(bool periodic, NeighbourMode mode, F&& f) {
  const bool sym = mode == NeighbourMode::Symmetric;
  if (periodic) {
    if (sym)
      f(std::true_type{}, std::true_type{});
    else
      f(std::true_type{}, std::false_type{});
  } else {
    if (sym)
      f(std::false_type{}, std::true_type{});
    else
      f(std::false_type{}, std::false_type{});
  }
}

//! Appends a leaf's passing particles as store indices.
struct IndexSink {
  std::vector<std::uint32_t>& out;
  template <class Pass>
  void leaf(std::uint32_t b, std::uint32_t e, Pass&& pass) {
    const std::size_t base = out.size();
    out.resize(base + (e - b));
    std::uint32_t* o = out.data() + base;
    std::size_t c = 0;
    for (std::uint32_t j = b; j < e; ++j) {  // branch-free append
      o[c] = j;
      c += pass(j);
    }
    out.resize(base + c);
  }
};

//! Appends a leaf's passing particles with their positions, h and masses.
template <int Dim>
struct SetSink {
  const ParticleStore<Dim>& store;
  CandidateSet<Dim>& out;
  template <class Pass>
  void leaf(std::uint32_t b, std::uint32_t e, Pass&& pass) {
    const std::size_t base = out.size();
    out.reserve(base + (e - b));
    std::size_t c = base;
    for (std::uint32_t j = b; j < e; ++j) {  // branch-free append
      for (int d = 0; d < Dim; ++d) out.x[d][c] = store.pos[j][d];
      out.h[c] = store.h[j];
      out.m[c] = store.mass[j];
      out.index[c] = j;
      c += pass(j);
    }
    out.set_size(c);
  }
};

//! The tree walk of collect_candidates, specialised on boundary and mode.
template <int Dim, bool Periodic, bool Sym, class Sink>
void collect_impl(const Octree<Dim>& tree, const ParticleStore<Dim>& store, const Vec<Dim>& L,
                  const Vec<Dim>& qc, const Vec<Dim>& qw, double r2, double scale, Sink&& sink) {
  using V = Vec<Dim>;
  const auto& pos = store.pos;
  const auto& type = store.type;
  const auto& h = store.h;
  const V zero = V::Zero();
  traverse(
      tree,
      [&](std::int32_t n) {
        const V c = 0.5 * (tree.bbox_lo[n] + tree.bbox_hi[n]);
        const V w = 0.5 * (tree.bbox_hi[n] - tree.bbox_lo[n]);
        const double g2 = box_gap2<Dim, Periodic>(L, c, w, qc, qw);
        if (g2 <= r2) return true;
        if constexpr (Sym) {
          const double rh = tree.h_max[n] + margin(tree.h_max[n], scale);
          return g2 <= rh * rh;
        }
        return false;
      },
      [&](std::int32_t n) {
        sink.leaf(tree.begin[n], tree.end[n], [&](std::uint32_t j) {
          const double g2 = box_gap2<Dim, Periodic>(L, pos[j], zero, qc, qw);
          bool take = g2 <= r2;
          if constexpr (Sym) {
            const double rh = h[j] + margin(h[j], scale);
            take = take | (g2 <= rh * rh);
          }
          return take & (type[j] == ParticleType::Gas);
        });
      });
}

//! collect_impl for the box [lo, hi] and radius, specialised on boundary and mode.
template <int Dim, class Sink>
void collect_into(const Octree<Dim>& tree, const ParticleStore<Dim>& store, const Box<Dim>& box,
                  const Vec<Dim>& lo, const Vec<Dim>& hi, double radius, NeighbourMode mode,
                  Sink&& sink) {
  check_radius(box, radius, "tree::collect_candidates");
  if (!store.has_gas_fields() || tree.size() == 0 || tree.count(0) == 0) return;
  const BoxQuery<Dim> q = box_query(tree, lo, hi, radius);
  with_modes(box.periodic, mode, [&](auto periodic, auto sym) {
    collect_impl<Dim, decltype(periodic)::value, decltype(sym)::value>(tree, store, box.size, q.qc,
                                                                       q.qw, q.r2, q.scale, sink);
  });
}

//! Bounding box and max h of the gas particles in [b, e); false if there are none.
template <int Dim>
bool gas_bbox(const ParticleStore<Dim>& s, std::uint32_t b, std::uint32_t e, Vec<Dim>& lo,
              Vec<Dim>& hi, double& hmax) {
  bool any = false;
  hmax = 0.0;
  for (std::uint32_t i = b; i < e; ++i) {
    if (s.type[i] != ParticleType::Gas) continue;
    if (!any) {
      lo = hi = s.pos[i];
      any = true;
    }
    lo = lo.cwiseMin(s.pos[i]);
    hi = hi.cwiseMax(s.pos[i]);
    hmax = std::max(hmax, s.h[i]);
  }
  return any;
}

template <int Dim, bool Periodic, bool Sym>
void filter_impl(const ParticleStore<Dim>& s, const Vec<Dim>& L,
                 const std::vector<std::uint32_t>& in, const Vec<Dim>& qc, const Vec<Dim>& qw,
                 double r2, double scale, std::vector<std::uint32_t>& out) {
  const Vec<Dim> zero = Vec<Dim>::Zero();
  const std::size_t base = out.size();
  out.resize(base + in.size());
  std::uint32_t* w = out.data() + base;
  std::size_t c = 0;
  for (const std::uint32_t j : in) {  // branch-free: the outcome is unpredictable
    const double g2 = box_gap2<Dim, Periodic>(L, s.pos[j], zero, qc, qw);
    bool take = g2 <= r2;
    if constexpr (Sym) {
      const double rh = s.h[j] + margin(s.h[j], scale);
      take = take | (g2 <= rh * rh);
    }
    w[c] = j;
    c += take;
  }
  out.resize(base + c);
}

//! The cut of filter_candidates on arrays: the tests in lanes over blocks of
//! candidates, then a branch-free compaction and the copy of those kept.
template <int Dim, bool Periodic, bool Sym>
void filter_set_impl(const Vec<Dim>& L, const CandidateSet<Dim>& in, const Vec<Dim>& qc,
                     const Vec<Dim>& qw, double r2, double scale, CandidateSet<Dim>& out) {
  constexpr std::size_t kBlock = 256;
  std::uint8_t pass[kBlock];
  std::uint32_t kept[kBlock];
  const std::size_t n = in.size();
  std::size_t c = out.size();
  out.reserve(c + n);
  std::array<const double*, Dim> xs;
  std::array<double*, Dim> xo;
  for (int d = 0; d < Dim; ++d) {
    xs[d] = in.x[d].data();
    xo[d] = out.x[d].data();
  }
  const double* __restrict hs = in.h.data();
  for (std::size_t b = 0; b < n; b += kBlock) {
    const std::size_t len = std::min(kBlock, n - b);
    for (std::size_t k = 0; k < len; ++k) {  // box_gap2 of a point, in lanes
      double g2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        double a = std::abs(xs[d][b + k] - qc[d]);
        if constexpr (Periodic) a = std::min(a, L[d] - a);
        const double x = a - qw[d];
        const double g = 0.5 * (x + std::abs(x));
        g2 += g * g;
      }
      bool take = g2 <= r2;
      if constexpr (Sym) {
        const double rh = hs[b + k] + margin(hs[b + k], scale);
        take = take | (g2 <= rh * rh);
      }
      pass[k] = take;
    }
    std::size_t kc = 0;
    for (std::size_t k = 0; k < len; ++k) {
      kept[kc] = static_cast<std::uint32_t>(b + k);
      kc += pass[k];
    }
    for (std::size_t e = 0; e < kc; ++e, ++c) {
      const std::uint32_t k = kept[e];
      for (int d = 0; d < Dim; ++d) xo[d][c] = xs[d][k];
      out.h[c] = hs[k];
      out.m[c] = in.m[k];
      out.index[c] = in.index[k];
    }
  }
  out.set_size(c);
}

//! Keeps the candidates of `in` that collect_candidates would return for the
//! box [lo, hi] and radius (same tests, on a list instead of the tree).
template <int Dim>
void filter_to_box(const ParticleStore<Dim>& s, const Box<Dim>& box,
                   const std::vector<std::uint32_t>& in, const Vec<Dim>& lo, const Vec<Dim>& hi,
                   double radius, NeighbourMode mode, double scale,
                   std::vector<std::uint32_t>& out) {
  const Vec<Dim> qc = 0.5 * (lo + hi), qw = 0.5 * (hi - lo);
  scale = std::max({scale, lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()});
  const double r = radius + margin(radius, scale);
  const double r2 = r * r;
  with_modes(box.periodic, mode, [&](auto periodic, auto sym) {
    filter_impl<Dim, decltype(periodic)::value, decltype(sym)::value>(s, box.size, in, qc, qw, r2,
                                                                      scale, out);
  });
}

}  // namespace

template <int Dim>
void filter_candidates(const Octree<Dim>& tree, const Box<Dim>& box, const CandidateSet<Dim>& in,
                       const Vec<Dim>& lo, const Vec<Dim>& hi, double radius, NeighbourMode mode,
                       CandidateSet<Dim>& out) {
  if (tree.size() == 0) return;
  const BoxQuery<Dim> q = box_query(tree, lo, hi, radius);
  with_modes(box.periodic, mode, [&](auto periodic, auto sym) {
    filter_set_impl<Dim, decltype(periodic)::value, decltype(sym)::value>(box.size, in, q.qc, q.qw,
                                                                          q.r2, q.scale, out);
  });
}

template <int Dim>
void collect_candidates(const Octree<Dim>& tree, const ParticleStore<Dim>& store,
                        const Box<Dim>& box, const Vec<Dim>& lo, const Vec<Dim>& hi, double radius,
                        NeighbourMode mode, std::vector<std::uint32_t>& out) {
  collect_into(tree, store, box, lo, hi, radius, mode, IndexSink{out});
}

template <int Dim>
void collect_candidates(const Octree<Dim>& tree, const ParticleStore<Dim>& store,
                        const Box<Dim>& box, const Vec<Dim>& lo, const Vec<Dim>& hi, double radius,
                        NeighbourMode mode, CandidateSet<Dim>& out) {
  collect_into(tree, store, box, lo, hi, radius, mode, SetSink<Dim>{store, out});
}

template <int Dim>
NeighbourLists find_neighbours(const Octree<Dim>& tree, const ParticleStore<Dim>& store,
                               const Box<Dim>& box, NeighbourMode mode) {
  using V = Vec<Dim>;
  const std::size_t n = store.size();
  NeighbourLists nl;
  nl.offset.assign(n + 1, 0);
  if (!store.has_gas_fields() || n == 0) return nl;
  if (tree.size() == 0 || tree.end[0] != n)
    throw std::invalid_argument("tree::find_neighbours: tree does not match the store");
  const auto& pos = store.pos;
  const auto& type = store.type;
  const auto& h = store.h;
  double h_all = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (type[i] == ParticleType::Gas) h_all = std::max(h_all, h[i]);
  check_radius(box, h_all, "tree::find_neighbours");

  // One walk per group gives its candidates; each of its leaves cuts them down
  // to its own bbox + radius (the leaf's interaction list), which its
  // particles then filter exactly. Groups come out in curve (= store) order.
  const WalkGroups<Dim> wg = walk_groups(tree);
  const std::vector<std::size_t>& group_leaf = wg.first_leaf;
  const auto& leaves = tree.leaves;
  const auto ngroups = static_cast<std::ptrdiff_t>(wg.size());
  const double scale =
      std::max(tree.bbox_lo[0].cwiseAbs().maxCoeff(), tree.bbox_hi[0].cwiseAbs().maxCoeff());

  struct Record {
    int thread = 0;
    std::size_t start = 0;
  };
  std::vector<Record> rec(wg.size());
  std::vector<std::vector<std::uint32_t>> buf(omp_get_max_threads());
  std::vector<std::size_t> counts(n, 0);

#pragma omp parallel if (ngroups > 8)
  {
    const int tid = omp_get_thread_num();
    auto& b = buf[tid];
    std::vector<std::uint32_t> gcand, lcand;
#pragma omp for schedule(dynamic, 4)
    for (std::ptrdiff_t g = 0; g < ngroups; ++g) {
      rec[g] = {tid, b.size()};
      V lo, hi;
      double hmax;
      if (!gas_bbox(store, wg.begin[g], wg.end[g], lo, hi, hmax)) continue;
      gcand.clear();
      collect_candidates(tree, store, box, lo, hi, hmax, mode, gcand);
      if (!std::is_sorted(gcand.begin(), gcand.end())) std::sort(gcand.begin(), gcand.end());
      const bool one_leaf = group_leaf[g + 1] - group_leaf[g] == 1;
      for (std::size_t li = group_leaf[g]; li < group_leaf[g + 1]; ++li) {
        const std::int32_t leaf = leaves[li];
        const std::vector<std::uint32_t>* cand = &gcand;
        if (!one_leaf) {
          if (!gas_bbox(store, tree.begin[leaf], tree.end[leaf], lo, hi, hmax)) continue;
          lcand.clear();
          filter_to_box(store, box, gcand, lo, hi, hmax, mode, scale, lcand);
          cand = &lcand;
        }
        for (std::uint32_t i = tree.begin[leaf]; i < tree.end[leaf]; ++i) {
          if (type[i] != ParticleType::Gas) continue;
          const V xi = pos[i];
          const double hi_ = h[i];
          const std::size_t base = b.size();
          b.resize(base + cand->size());
          std::uint32_t* w = b.data() + base;
          std::size_t c = 0;
          for (const std::uint32_t j : *cand) {  // branch-free append
            const double r2 = box.separation(xi, pos[j]).squaredNorm();
            w[c] = j;
            c += (j == i) | is_neighbour(r2, hi_, h[j], mode);
          }
          b.resize(base + c);
          counts[i] = c;
        }
      }
    }
  }

  for (std::size_t i = 0; i < n; ++i) nl.offset[i + 1] = nl.offset[i] + counts[i];
  nl.index.resize(nl.offset[n]);
#pragma omp parallel for schedule(static) if (ngroups > 256)
  for (std::ptrdiff_t g = 0; g < ngroups; ++g) {
    const std::size_t dst = nl.offset[wg.begin[g]];
    const std::size_t len = nl.offset[wg.end[g]] - dst;
    const auto& src = buf[rec[g].thread];
    std::copy_n(src.begin() + static_cast<std::ptrdiff_t>(rec[g].start), len,
                nl.index.begin() + static_cast<std::ptrdiff_t>(dst));
  }
  return nl;
}

template <int Dim>
NeighbourLists brute_force_neighbours(const ParticleStore<Dim>& store, const Box<Dim>& box,
                                      NeighbourMode mode) {
  const std::size_t n = store.size();
  NeighbourLists nl;
  nl.offset.assign(n + 1, 0);
  if (!store.has_gas_fields()) return nl;
  double h_all = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (store.type[i] == ParticleType::Gas) h_all = std::max(h_all, store.h[i]);
  check_radius(box, h_all, "tree::brute_force_neighbours");
  for (std::size_t i = 0; i < n; ++i) {
    if (store.type[i] == ParticleType::Gas) {
      for (std::size_t j = 0; j < n; ++j) {
        if (store.type[j] != ParticleType::Gas) continue;
        const double r2 = box.separation(store.pos[i], store.pos[j]).squaredNorm();
        if (j == i || is_neighbour(r2, store.h[i], store.h[j], mode))
          nl.index.push_back(static_cast<std::uint32_t>(j));
      }
    }
    nl.offset[i + 1] = nl.index.size();
  }
  return nl;
}

template <int Dim>
void update_h_max(Octree<Dim>& tree, const ParticleStore<Dim>& store) {
  const std::size_t nn = tree.size();
  tree.h_max.assign(nn, 0.0);
  if (!store.has_gas_fields() || nn == 0) return;
  // The leaves (every particle) on all threads; a max is exact, so the
  // result does not depend on the thread count.
  const auto nl = static_cast<std::ptrdiff_t>(tree.leaves.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t l = 0; l < nl; ++l) {
    const std::int32_t nd = tree.leaves[l];
    double hm = 0.0;
    for (std::uint32_t i = tree.begin[nd]; i < tree.end[nd]; ++i)
      if (store.type[i] == ParticleType::Gas) hm = std::max(hm, store.h[i]);
    tree.h_max[nd] = hm;
  }
  // Then the inner nodes, bottom-up: children have larger indices than
  // their parent (depth-first numbering).
  for (std::size_t k = nn; k-- > 0;) {
    const auto nd = static_cast<std::int32_t>(k);
    if (tree.is_leaf(nd)) continue;
    double hm = 0.0;
    for (int c = 0; c < Octree<Dim>::kChildren; ++c)
      hm = std::max(hm, tree.h_max[tree.first_child[nd] + c]);
    tree.h_max[nd] = hm;
  }
}

#define VIRIAL_INSTANTIATE(D)                                                                   \
  template void collect_candidates<D>(const Octree<D>&, const ParticleStore<D>&, const Box<D>&, \
                                      const Vec<D>&, const Vec<D>&, double, NeighbourMode,      \
                                      std::vector<std::uint32_t>&);                             \
  template NeighbourLists find_neighbours<D>(const Octree<D>&, const ParticleStore<D>&,         \
                                             const Box<D>&, NeighbourMode);                     \
  template NeighbourLists brute_force_neighbours<D>(const ParticleStore<D>&, const Box<D>&,     \
                                                    NeighbourMode);                             \
  template void update_h_max<D>(Octree<D>&, const ParticleStore<D>&);                           \
  template void collect_candidates<D>(const Octree<D>&, const ParticleStore<D>&, const Box<D>&, \
                                      const Vec<D>&, const Vec<D>&, double, NeighbourMode,      \
                                      CandidateSet<D>&);                                        \
  template void filter_candidates<D>(const Octree<D>&, const Box<D>&, const CandidateSet<D>&,   \
                                     const Vec<D>&, const Vec<D>&, double, NeighbourMode,       \
                                     CandidateSet<D>&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::tree
