#pragma once
//! Tree gravity over many processes with a locally essential tree (LET;
//! Salmon & Warren 1994, Dubinski 1996; docs/notes/parallel.md "Global top
//! tree and gravity"). Every process builds the top of the global tree from
//! the moments of all processes' domain cells (its key cells, cover_key_range),
//! and receives from every other process the nodes of that process's subtrees
//! that some group of its own could open (decided by the owner against the
//! requester's bounding box and smallest old acceleration: conservative),
//! with the particles of the opened leaves. The walk then runs over that tree,
//! which is the one-process tree wherever this process's groups look, so the
//! forces are the one-process tree's forces up to the summation order.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>

#include "core/particle_store.hpp"
#include "gravity/gravity_params.hpp"
#include "gravity/tree_gravity.hpp"
#include "parallel/communicator.hpp"
#include "parallel/domain.hpp"
#include "tree/octree.hpp"

namespace virial::parallel {

//! What one distributed gravity pass moved and built (this process).
struct LetStats {
  std::size_t top_cells = 0;           //!< domain cells of all processes (the top tree's leaves)
  std::size_t imported_nodes = 0;      //!< nodes received from other processes
  std::size_t imported_particles = 0;  //!< particles received (opened leaves and small cells)
  std::size_t tree_nodes = 0;          //!< nodes of the tree walked here
  double seconds = 0;                  //!< wall time of the pass [s]
  double walk_seconds = 0;             //!< of which the walk over the assembled tree [s]
};

//! Sets store.acc_grav and store.potential of every particle of this process
//! (all are targets; every particle of every process is a source) for an open
//! box. `store` holds the particles whose keys lie in this process's range of
//! `domain` (after redistribute); `tree` is tree::build_in_cell of `store`
//! with `leaf_size` in domain.root over the current positions, on every
//! process with the same leaf_size (>= 2). `first` as in GravitySolver
//! (no old accelerations: the relative criterion falls back to geometric).
//! With a non-empty `active` (one entry per particle of `store`), only those
//! particles get new values (time bins); a particle of another process counts
//! as active when its ti_end is `ti_now` (it matters where a walk group holds
//! particles of several processes). `periodic` > 0: a periodic cube of that
//! side (the export test then takes nearest images and opens what reaches
//! half a box, as the periodic walks do). `walk` runs the walk over the
//! assembled store and tree with the given targets (the gravity solver's own,
//! e.g. with the Ewald law); empty: the open tree walk. Nodes whose particles
//! span more than `open_above` are always opened (TreePM's short-range walk
//! opens those above r_s). Collective.
using LetWalk = std::function<gravity::GravityStats(ParticleStore<3>&, const tree::Octree<3>&,
                                                    std::span<const std::uint8_t>)>;
gravity::GravityStats let_gravity(const Communicator& comm, const Domain<3>& domain,
                                  ParticleStore<3>& store, const tree::Octree<3>& tree,
                                  int leaf_size, const gravity::GravityParams& params, bool first,
                                  std::span<const std::uint8_t> active = {},
                                  std::uint64_t ti_now = 0, double periodic = 0,
                                  const LetWalk& walk = {},
                                  double open_above = std::numeric_limits<double>::infinity(),
                                  LetStats* stats = nullptr);

}  // namespace virial::parallel
