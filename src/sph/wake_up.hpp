#pragma once
//! The wake-up pass of the time-step limiter (Saitoh & Makino 2009, ApJ 697,
//! L99, sec. 3; Durier & Dalla Vecchia 2012, MNRAS 419, 465; docs/physics.md
//! §18): run once the new steps of the particles whose step just ended are
//! chosen, so that each wakes its neighbours with the step it takes now, as
//! SWIFT's limiter loop does after its time-step task.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "sph/candidate_arrays.hpp"
#include "tree/neighbours.hpp"
#include "tree/octree.hpp"
#include "tree/walk_groups.hpp"

namespace virial::sph {

//! For every gas particle i with wakers[i] != 0, every gas neighbour j != i
//! of the force pass's pairs (0 < r_ij < max(h_i, h_j)) gets wake[j] =
//! min(wake[j], cap[i]): no step around i may be longer than cap[i] [T]. The
//! minimum over all wakers, so the result does not depend on the order or
//! the thread count. Needs the tree's h_max of the current h. Returns the
//! number of wakers.
//!
//! The wakers of a walk group collect their candidates together, cut to each
//! leaf (tree::for_each_leaf_candidates), as the force pass does: a walk per
//! waker cost several times more.
template <int Dim>
std::uint64_t wake_neighbours(const ParticleStore<Dim>& s, const tree::Octree<Dim>& t,
                              const Box<Dim>& box, std::span<const std::uint8_t> wakers,
                              std::span<const double> cap, std::span<double> wake) {
  auto is_waker = [&](std::uint32_t i) { return wakers[i] && s.type[i] == ParticleType::Gas; };
  std::uint64_t count = 0;
  for (std::size_t i = 0; i < wakers.size(); ++i) count += is_waker(static_cast<std::uint32_t>(i));
  if (count == 0) return 0;
  auto h_max_of = [&](std::uint32_t b, std::uint32_t e) {  // largest waker h in [b, e)
    double hmax = 0.0;
    for (std::uint32_t i = b; i < e; ++i)
      if (is_waker(i)) hmax = std::max(hmax, s.h[i]);
    return hmax;
  };
  const tree::WalkGroups<Dim> groups = tree::walk_groups(t);
  const auto ng = static_cast<std::ptrdiff_t>(groups.size());
#pragma omp parallel
  {
    tree::CandidateSet<Dim> group_cand, run_cand;
    CandidateArrays<Dim> cands;
#pragma omp for schedule(dynamic, 2)
    for (std::ptrdiff_t g = 0; g < ng; ++g) {
      const double hmax_group = h_max_of(groups.begin[g], groups.end[g]);
      if (hmax_group <= 0) continue;
      Vec<Dim> lo, hi;
      tree::target_box(s, groups.begin[g], groups.end[g], is_waker, lo, hi);
      group_cand.clear();
      tree::collect_candidates(t, s, box, lo, hi, hmax_group, tree::NeighbourMode::Symmetric,
                               group_cand);
      tree::for_each_leaf_candidates(
          t, box, group_cand, groups.first_leaf[g], groups.first_leaf[g + 1],
          [&](std::size_t l) { return h_max_of(t.begin[t.leaves[l]], t.end[t.leaves[l]]); },
          tree::NeighbourMode::Symmetric, run_cand, cands.set,
          [&](std::size_t l, const tree::CandidateSet<Dim>&) {
            cands.prepare();
            const std::int32_t node = t.leaves[l];
            for (std::uint32_t i = t.begin[node]; i < t.end[node]; ++i) {
              if (!is_waker(i)) continue;
              // The force pass's pairs (sph/force_pass.hpp), by the same test.
              cands.distances(box, s.pos[i]);
              const double* r2 = cands.r2.data();
              const double* h_j = cands.set.h.data();
              const std::uint32_t* j_of = cands.set.index.data();
              const double h_i = s.h[i];
              const std::size_t np = cands.keep([=](std::size_t k) {
                const double hij = std::max(h_i, h_j[k]);
                return (r2[k] < hij * hij) & (r2[k] > 0.0) & (j_of[k] != i);
              });
              for (std::size_t k = 0; k < np; ++k) {
                std::atomic_ref<double> slot(wake[j_of[cands.kept[k]]]);
                double cur = slot.load(std::memory_order_relaxed);
                while (cap[i] < cur &&
                       !slot.compare_exchange_weak(cur, cap[i], std::memory_order_relaxed)) {
                }
              }
            }
          });
    }
  }
  return count;
}

}  // namespace virial::sph
