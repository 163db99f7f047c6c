//! Sinks on several processes (integrate/distributed_sinks.hpp).
//!
//! Sinks and creation candidates are few, so the scheme is the simplest
//! correct one: every process receives a copy of every particle the pass can
//! read or change (all sinks; the gas within 2 r_acc of every candidate and
//! within r_acc of every active sink), in rank order and within a rank in
//! store order, which is the one-process store's order (the processes hold
//! contiguous pieces of the curve: docs/notes/parallel.md). Every process
//! then runs the one-process creation and accretion (docs/physics.md §24) on
//! that copy, so all decide alike, with the one-process order of operations:
//! candidates by density and ID, a group's members in store order
//! (sinks/creation.cpp), accretion in store order, conflicts (a gas particle
//! within r_acc of several sinks, or in the groups of several candidates)
//! resolved by the same rules. Each process then takes back its own
//! particles' outcome: new and grown sinks overwrite their rows, absorbed
//! particles are removed by their owner. Why 2 r_acc: a new sink sits at the
//! centre of mass of its group, within r_acc of its candidate, and accretes
//! in the same pass the gas within r_acc of that point.
#include "integrate/distributed_sinks.hpp"

#include <algorithm>
#include <vector>

#include "parallel/exchange.hpp"
#include "parallel/store_ops.hpp"
#include "sinks/accretion.hpp"
#include "sinks/merge.hpp"
#include "tree/neighbours.hpp"

namespace virial::integrate {
namespace {

//! A ball around a candidate or an active sink: the gas inside is gathered.
struct Ball {
  double x[3];
  double r;
};

//! Where a gathered particle came from, and whether its step ends now.
struct Origin {
  std::int32_t rank;
  std::uint32_t index;
  std::uint8_t active;
};

//! Every process's `mine`, concatenated in rank order, on every process.
template <class T>
std::vector<T> to_all(const parallel::Communicator& comm, const std::vector<T>& mine) {
  std::vector<T> send;
  std::vector<int> dest;
  send.reserve(mine.size() * comm.size());
  for (int r = 0; r < comm.size(); ++r)
    for (const T& v : mine) {
      send.push_back(v);
      dest.push_back(r);
    }
  return parallel::exchange_values<T>(comm, std::span<const T>(send), dest);
}

}  // namespace

sinks::SinkPass distributed_sink_pass(const parallel::Communicator& comm, ParticleStore<3>& s,
                                      const tree::Octree<3>& tree, const Box<3>& box,
                                      const sinks::SinkParams& p, const sinks::Physics& g,
                                      std::span<const std::uint8_t> active) {
  sinks::SinkPass r;
  if (!p.enabled) return r;
  const std::size_t n = s.size();
  auto is_active = [&](std::size_t i) { return active.empty() || active[i] != 0; };
  // The balls: candidates (as form_sinks picks them) and active sinks.
  std::vector<Ball> mine;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_active(i)) continue;
    const bool candidate = s.type[i] == ParticleType::Gas && s.rho[i] > p.density_threshold;
    const bool sink = s.type[i] == ParticleType::Sink;
    if (candidate || sink)
      mine.push_back({{s.pos[i][0], s.pos[i][1], s.pos[i][2]},
                      candidate ? 2 * p.accretion_radius : s.accretion_radius[i]});
  }
  const std::vector<Ball> balls = to_all(comm, mine);
  if (balls.empty()) return r;  // alike on every process: nothing can form or accrete
  // This process's share of the copy: every sink (the creation test looks
  // at all of them) and the gas inside a ball.
  std::vector<std::uint8_t> take(n, 0);
  for (std::size_t i = 0; i < n; ++i) take[i] = s.type[i] == ParticleType::Sink;
  std::vector<std::uint32_t> cand;
  for (const Ball& b : balls) {
    const Vec<3> x(b.x[0], b.x[1], b.x[2]);
    cand.clear();
    if (box.periodic && !(2 * b.r < box.size.minCoeff())) {
      // The tree search refuses a ball this large against the box (2 r_acc
      // may be, where the one-process pass's r_acc is not): every particle.
      for (std::size_t j = 0; j < n; ++j) cand.push_back(static_cast<std::uint32_t>(j));
    } else {
      tree::collect_candidates(tree, s, box, x, x, b.r, tree::NeighbourMode::Gather, cand);
    }
    for (const auto j : cand)
      if (s.type[j] == ParticleType::Gas && box.separation(s.pos[j], x).squaredNorm() < b.r * b.r)
        take[j] = 1;
  }
  std::vector<std::uint32_t> idx;
  std::vector<int> dest;
  std::vector<Origin> origin;
  for (int q = 0; q < comm.size(); ++q)
    for (std::size_t i = 0; i < n; ++i)
      if (take[i]) {
        idx.push_back(static_cast<std::uint32_t>(i));
        dest.push_back(q);
        origin.push_back(
            {comm.rank(), static_cast<std::uint32_t>(i), static_cast<std::uint8_t>(is_active(i))});
      }
  // Received by source rank, then in store order: the one-process order.
  ParticleStore<3> all = parallel::send_copies(comm, s, idx, dest);
  const std::vector<Origin> from =
      parallel::exchange_values<Origin>(comm, std::span<const Origin>(origin), dest);
  std::vector<std::uint8_t> all_active(all.size());
  for (std::size_t k = 0; k < all.size(); ++k) all_active[k] = from[k].active;
  // The copy is small (a few neighbourhoods): every gas particle is a
  // neighbour candidate, form_sinks filters by distance and sorts.
  const sinks::NeighbourSearch near = [&](const Vec<3>&, double, std::vector<std::uint32_t>& out) {
    for (std::size_t k = 0; k < all.size(); ++k)
      if (all.type[k] == ParticleType::Gas) out.push_back(static_cast<std::uint32_t>(k));
  };
  std::vector<std::uint8_t> removed(all.size(), 0);
  r.formed = sinks::form_sinks(all, near, box, p, g, all_active, removed);
  r.accreted = sinks::accrete(all, box, g, all_active, removed);
  for (const auto d : removed) r.removed += d != 0;
  // This process's outcome: its surviving rows back (sinks new or grown;
  // the rest unchanged, bit for bit), its absorbed particles out.
  std::vector<std::uint32_t> rows, back;
  std::vector<std::uint8_t> gone(n, 0);
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (from[k].rank != comm.rank()) continue;
    if (removed[k])
      gone[from[k].index] = 1;
    else {
      rows.push_back(from[k].index);
      back.push_back(static_cast<std::uint32_t>(k));
    }
  }
  parallel::copy_rows(s, rows, parallel::select_rows(all, back));
  sinks::remove_particles(s, gone);
  return r;
}

void distributed_sink_timesteps(const parallel::Communicator& comm, const ParticleStore<3>& s,
                                const Box<3>& box, const sinks::Physics& g, std::span<double> dt) {
  const std::vector<sinks::SinkPoint> all = to_all(comm, sinks::sink_points(s));
  sinks::sink_timesteps(s, all, box, g, dt);
}

}  // namespace virial::integrate
