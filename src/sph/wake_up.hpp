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
#include "tree/neighbours.hpp"
#include "tree/octree.hpp"

namespace virial::sph {

//! For every gas particle i with wakers[i] != 0, every gas neighbour j != i
//! of the force pass's pairs (0 < r_ij < max(h_i, h_j)) gets wake[j] =
//! min(wake[j], cap[i]): no step around i may be longer than cap[i] [T]. The
//! minimum over all wakers, so the result does not depend on the order or
//! the thread count. Needs the tree's h_max of the current h. Returns the
//! number of wakers.
template <int Dim>
std::uint64_t wake_neighbours(const ParticleStore<Dim>& s, const tree::Octree<Dim>& t,
                              const Box<Dim>& box, std::span<const std::uint8_t> wakers,
                              std::span<const double> cap, std::span<double> wake) {
  std::vector<std::uint32_t> list;
  for (std::size_t i = 0; i < wakers.size(); ++i)
    if (wakers[i] && s.type[i] == ParticleType::Gas) list.push_back(static_cast<std::uint32_t>(i));
  const auto n = static_cast<std::ptrdiff_t>(list.size());
#pragma omp parallel
  {
    std::vector<std::uint32_t> cand;
#pragma omp for schedule(dynamic, 16)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const std::uint32_t i = list[static_cast<std::size_t>(k)];
      const Vec<Dim> xi = s.pos[i];
      cand.clear();
      tree::collect_candidates(t, s, box, xi, xi, s.h[i], tree::NeighbourMode::Symmetric, cand);
      for (const std::uint32_t j : cand) {
        const double r2 = box.separation(xi, s.pos[j]).squaredNorm();
        // The force pass's pairs: coincident particles are not among them.
        if (j == i || !(r2 > 0) ||
            !tree::is_neighbour(r2, s.h[i], s.h[j], tree::NeighbourMode::Symmetric))
          continue;
        std::atomic_ref<double> slot(wake[j]);
        double cur = slot.load(std::memory_order_relaxed);
        while (cap[i] < cur &&
               !slot.compare_exchange_weak(cur, cap[i], std::memory_order_relaxed)) {
        }
      }
    }
  }
  return list.size();
}

}  // namespace virial::sph
