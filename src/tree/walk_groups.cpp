//! The group builder of tree/walk_groups.hpp.
#include "tree/walk_groups.hpp"

#include <algorithm>
#include <utility>

#include "core/dims.hpp"

namespace virial::tree {

template <int Dim>
WalkGroups<Dim> walk_groups(const Octree<Dim>& t, std::uint32_t max_particles) {
  WalkGroups<Dim> g;
  if (t.size() == 0 || t.count(0) == 0) {
    g.first_leaf.assign(1, 0);
    return g;
  }
  auto start_group = [&](std::int32_t n) {
    g.begin.push_back(t.begin[n]);
    g.end.push_back(t.end[n]);
    g.lo.push_back(t.bbox_lo[n]);
    g.hi.push_back(t.bbox_hi[n]);
  };
  if (t.count(0) <= max_particles || t.is_leaf(0)) {
    start_group(0);
  } else {
    traverse(
        t,
        [&](std::int32_t n) {
          if (t.count(n) <= max_particles) return false;  // taken by its parent's run
          if (t.is_leaf(n)) return true;
          bool open = false;  // is the last group a run still open for merging?
          const std::int32_t c0 = t.first_child[n];
          for (int k = 0; k < Octree<Dim>::kChildren; ++k) {
            const std::int32_t c = c0 + k;
            const std::uint32_t cnt = t.count(c);
            if (cnt == 0) continue;
            if (cnt > max_particles) {
              open = false;
              continue;
            }
            if (open && g.end.back() == t.begin[c] &&
                g.end.back() - g.begin.back() + cnt <= max_particles) {
              g.end.back() = t.end[c];
              g.lo.back() = g.lo.back().cwiseMin(t.bbox_lo[c]);
              g.hi.back() = g.hi.back().cwiseMax(t.bbox_hi[c]);
            } else {
              start_group(c);
              open = true;
            }
          }
          return true;
        },
        start_group);  // fat leaves at maximum depth
  }
  // A node's small children are grouped when the node is visited, before the
  // walk descends into its large ones: put the groups into curve order.
  std::vector<std::size_t> order(g.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return g.begin[a] < g.begin[b]; });
  WalkGroups<Dim> sorted;
  for (const std::size_t k : order) {
    sorted.begin.push_back(g.begin[k]);
    sorted.end.push_back(g.end[k]);
    sorted.lo.push_back(g.lo[k]);
    sorted.hi.push_back(g.hi[k]);
  }
  g = std::move(sorted);
  // Leaves and groups are both in curve order: each group owns the leaves
  // whose particles start before its end.
  const auto& leaves = t.leaves;
  g.first_leaf.assign(g.size() + 1, 0);
  std::size_t li = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    g.first_leaf[k] = li;
    while (li < leaves.size() && t.begin[leaves[li]] < g.end[k]) ++li;
  }
  g.first_leaf[g.size()] = li;
  return g;
}

#define VIRIAL_INSTANTIATE(Dim) \
  template WalkGroups<Dim> walk_groups<Dim>(const Octree<Dim>&, std::uint32_t);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::tree
