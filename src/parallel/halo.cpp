//! Ghost particles for the SPH passes (parallel/halo.hpp).
#include "parallel/halo.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/dims.hpp"
#include "tree/box_distance.hpp"

namespace virial::parallel {

namespace {

// Squared distance from x to the box (0 inside), minimum image when periodic.
template <int Dim>
double gap2(const Vec<Dim>& x, const GasBox<Dim>& b, const Box<Dim>& box) {
  double d2 = 0;
  for (int d = 0; d < Dim; ++d) {
    const double c = 0.5 * (b.lo[d] + b.hi[d]), w = 0.5 * (b.hi[d] - b.lo[d]);
    double dx = std::abs(x[d] - c);
    if (box.periodic && dx > 0.5 * box.size[d]) dx = box.size[d] - dx;
    const double g = dx - w;
    if (g > 0) d2 += g * g;
  }
  return d2;
}

}  // namespace

template <int Dim>
TargetHalo target_halo(const Communicator& comm, const ParticleStore<Dim>& store,
                       const tree::Octree<Dim>& tree, const Box<Dim>& box,
                       std::span<const std::uint8_t> targets, double margin, std::size_t per_box) {
  if (per_box == 0) throw std::invalid_argument("target_halo: per_box must be > 0");
  const auto P = static_cast<std::size_t>(comm.size());
  const std::size_t n = store.size();
  const bool gas = store.has_gas_fields() && store.h.size() == n;
  if (!targets.empty() && targets.size() != n)
    throw std::invalid_argument("target_halo: one target flag per particle needed");
  // The targets' boxes, in store order (curve order: compact runs).
  std::vector<GasBox<Dim>> mine;
  std::size_t n_gas = 0, n_targets = 0, in_box = 0;
  for (std::size_t i = 0; i < n && gas; ++i) {
    if (store.type[i] != ParticleType::Gas) continue;
    ++n_gas;
    if (!targets.empty() && !targets[i]) continue;
    ++n_targets;
    const auto& x = store.pos[i];
    if (in_box == 0) {
      mine.emplace_back();
      for (int d = 0; d < Dim; ++d) mine.back().lo[d] = mine.back().hi[d] = x[d];
    }
    auto& b = mine.back();
    for (int d = 0; d < Dim; ++d) {
      b.lo[d] = std::min(b.lo[d], x[d]);
      b.hi[d] = std::max(b.hi[d], x[d]);
    }
    b.h_max = std::max(b.h_max, store.h[i]);
    if (++in_box == per_box) in_box = 0;
  }
  std::vector<GasBox<Dim>> send;
  std::vector<std::size_t> counts(P, mine.size()), got;
  for (std::size_t r = 0; r < P; ++r) send.insert(send.end(), mine.begin(), mine.end());
  const auto boxes = comm.alltoallv<GasBox<Dim>>(send, counts, &got);

  TargetHalo out;
  const double f2 = (1 + margin) * (1 + margin);
  const Vec<Dim> L = box.size;
  std::vector<int> seen(n, -1);  // the last destination particle i was taken for
  std::vector<std::uint32_t> take;
  std::size_t first = 0;
  for (std::size_t r = 0; r < P; ++r) {
    const std::size_t last = first + got[r];
    const bool self = static_cast<int>(r) == comm.rank();
    take.clear();
    if (self && 2 * n_targets >= n_gas) {
      for (std::size_t i = 0; i < n && gas; ++i)
        if (store.type[i] == ParticleType::Gas) take.push_back(static_cast<std::uint32_t>(i));
    } else if (gas && tree.size() > 0) {
      for (std::size_t bi = first; bi < last; ++bi) {
        const GasBox<Dim>& b = boxes[bi];
        Vec<Dim> bc, bw;
        for (int d = 0; d < Dim; ++d) {
          bc[d] = 0.5 * (b.lo[d] + b.hi[d]);
          bw[d] = 0.5 * (b.hi[d] - b.lo[d]);
        }
        // A node is opened while some particle inside may reach the box:
        // its tight box within (1 + margin) max(h_max(node), h_max(b)).
        auto near = [&](std::int32_t node) {
          const double reach = std::max(tree.h_max[node], b.h_max);
          const Vec<Dim> nc = 0.5 * (tree.bbox_lo[node] + tree.bbox_hi[node]);
          const Vec<Dim> nw = 0.5 * (tree.bbox_hi[node] - tree.bbox_lo[node]);
          const double g2 = box.periodic ? tree::box_gap2<Dim, true>(L, nc, nw, bc, bw)
                                         : tree::box_gap2<Dim, false>(L, nc, nw, bc, bw);
          return g2 < f2 * reach * reach;
        };
        tree::traverse(tree, near, [&](std::int32_t leaf) {
          for (std::uint32_t i = tree.begin[leaf]; i < tree.end[leaf]; ++i) {
            if (store.type[i] != ParticleType::Gas || seen[i] == static_cast<int>(r)) continue;
            const double reach = std::max(store.h[i], b.h_max);
            if (!(gap2(store.pos[i], b, box) < f2 * reach * reach)) continue;
            seen[i] = static_cast<int>(r);
            take.push_back(i);
          }
        });
      }
      std::sort(take.begin(), take.end());
    }
    if (self) {
      out.local = take;
    } else {
      out.routes.idx.insert(out.routes.idx.end(), take.begin(), take.end());
      out.routes.dest.insert(out.routes.dest.end(), take.size(), static_cast<int>(r));
    }
    first = last;
  }
  return out;
}

#define VIRIAL_INSTANTIATE(D)                                                      \
  template struct GasBox<D>;                                                       \
  template TargetHalo target_halo<D>(const Communicator&, const ParticleStore<D>&, \
                                     const tree::Octree<D>&, const Box<D>&,        \
                                     std::span<const std::uint8_t>, double, std::size_t);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::parallel
