//! The locally essential tree of parallel/let_gravity.hpp: its stages in
//! order (parallel/let_detail.hpp: the top tree from every process's domain
//! cells, the requester boxes, the owners' export of the nodes a requester
//! may open, the assembled tree) and the one walk over the assembled tree.
#include "parallel/let_gravity.hpp"

#include <chrono>
#include <cstdint>
#include <vector>

#include "core/errors.hpp"
#include "gravity/opening.hpp"
#include "parallel/let_detail.hpp"
#include "tree/walk_groups.hpp"

namespace virial::parallel {
namespace {

using namespace let_detail;  // the stages (parallel/let_detail.hpp)
using Clock = std::chrono::steady_clock;

// 9. The walk: the targets are this process's (active) particles and, in
// groups shared with other processes, the group's other active particles
// (so that the walk is for the one-process box; their results are dropped).
std::vector<std::uint8_t> walk_targets(const Assembled& at, std::size_t nl,
                                       std::span<const std::uint8_t> active, std::uint64_t ti_now) {
  const std::vector<std::uint32_t>& pick = at.pick;
  auto is_active = [&](std::size_t k) {
    if (pick[k] < nl) return active.empty() || active[pick[k]] != 0;
    if (pick[k] >= at.stand_ins) return false;  // a pseudo node's stand-in
    return active.empty() || at.ti_end[pick[k]] == ti_now;
  };
  std::vector<std::uint8_t> act(at.store.size(), 0);
  const tree::WalkGroups<3> groups = tree::walk_groups(at.tree);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    bool mine_active = false;
    for (std::uint32_t k = groups.begin[g]; k < groups.end[g] && !mine_active; ++k)
      mine_active = pick[k] < nl && is_active(k);
    if (!mine_active) continue;
    for (std::uint32_t k = groups.begin[g]; k < groups.end[g]; ++k) act[k] = is_active(k);
  }
  return act;
}

template <class O>
gravity::GravityStats let_walk(const O& opening, const Communicator& comm, const Domain<3>& domain,
                               ParticleStore<3>& store, const Tree& tree, int leaf_size,
                               const gravity::GravityParams& params,
                               std::span<const std::uint8_t> active, std::uint64_t ti_now,
                               double periodic, const LetWalk& walk, double open_above,
                               LetStats* stats) {
  const int me = comm.rank(), P = comm.size();
  const std::size_t nl = store.size();
  const auto ls = static_cast<std::uint32_t>(leaf_size);
  if (leaf_size < 2) throw InputError("tree.leaf_size must be >= 2 on several processes");
  if (tree.size() == 0 || tree.count(0) != nl)
    throw RuntimeFailure("let_gravity: the tree does not cover the particle store");
  if (store.acc_grav.size() != nl) store.acc_grav.assign(nl, V::Zero());

  const TopTree top = top_tree(comm, domain, store, tree, ls, active);
  const std::vector<Request> req = requests(top, P);
  const ExportTest test{
      .G = params.G, .root_size = domain.root.size, .periodic = periodic, .open_above = open_above};
  const Import imp =
      exchange_export(comm, store, export_nodes(opening, test, tree, top, req, me), top.all.size());
  Assembled at = assemble(domain.root, store, tree, ls, me, top, imp);
  const std::vector<std::uint8_t> act = walk_targets(at, nl, active, ti_now);

  ParticleStore<3>& cs = at.store;
  const auto walk_start = Clock::now();
  const gravity::GravityStats gs =
      walk ? walk(cs, at.tree, act)
           : gravity::tree_gravity(cs, at.tree, params, opening, gravity::FarField::Single,
                                   gravity::OpenLaw{}, act);
  const auto walk_end = Clock::now();
  store.potential.resize(nl, 0.0);
  store.force_cost.resize(nl, 0.0);
  for (std::size_t k = 0; k < cs.size(); ++k) {
    if (at.pick[k] >= nl || !act[k]) continue;
    store.acc_grav[at.pick[k]] = cs.acc_grav[k];
    store.potential[at.pick[k]] = cs.potential[k];
    store.force_cost[at.pick[k]] += cs.force_cost[k];  // the walk's interactions (work weights)
  }
  if (stats) {
    stats->top_cells = top.all.size();
    stats->imported_nodes = imp.recs.size();
    stats->imported_particles = top.gathered.size() + imp.particles.size();
    stats->tree_nodes = at.tree.size();
    stats->walk_seconds = std::chrono::duration<double>(walk_end - walk_start).count();
  }
  return gs;
}

}  // namespace

gravity::GravityStats let_gravity(const Communicator& comm, const Domain<3>& domain,
                                  ParticleStore<3>& store, const tree::Octree<3>& tree,
                                  int leaf_size, const gravity::GravityParams& params, bool first,
                                  std::span<const std::uint8_t> active, std::uint64_t ti_now,
                                  double periodic, const LetWalk& walk, double open_above,
                                  LetStats* stats) {
  const auto start = Clock::now();
  const gravity::GravityStats gs =
      gravity::OpeningCriteria::select(params.opening, "gravity.opening", [&](auto o) {
        using O = typename decltype(o)::type;
        return gravity::with_usable_opening(
            O::from(params), params, first, store, [&](const auto& opening) {
              return let_walk(opening, comm, domain, store, tree, leaf_size, params, active, ti_now,
                              periodic, walk, open_above, stats);
            });
      });
  if (stats) stats->seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return gs;
}

}  // namespace virial::parallel
