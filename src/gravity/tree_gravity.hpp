#pragma once
//! Barnes-Hut tree gravity over the shared octree: monopole + quadrupole,
//! GADGET-2 spline softening, geometric (Barnes & Hut 1986) or GADGET relative
//! opening (Springel 2005, MNRAS 364, 1105, eq. 18). One walk per target group
//! (<= 64 particles), with an interaction list shared by the group (docs/physics.md §11).
#include <cstdint>
#include <span>

#include "core/particle_store.hpp"
#include "gravity/gravity_params.hpp"
#include "gravity/opening.hpp"
#include "gravity/periodic/pair_laws.hpp"
#include "tree/octree.hpp"

namespace virial::gravity {

//! Interaction counts of one force computation (target-source pairs).
struct GravityStats {
  std::uint64_t particle_interactions = 0;  //!< particle-particle evaluations
  std::uint64_t node_interactions = 0;      //!< particle-node (multipole) evaluations
};

//! Arithmetic of the walk's sums. Single: every list (far and near nodes and
//! particles, softened pairs and the group's own pairs) in float terms, offsets
//! from the group centre, in units of the root cell and total mass, accumulated
//! per list in float and added in double (GADGET-2's default precision; per
//! particle < 2e-5 in |a| and < 2e-6 in phi from Double). Only when h_s < 1e-5
//! root cells do entries that close go to an exact double path. Double: the
//! plain twin.
enum class FarField { Single, Double };

//! Sets store.acc_grav [L/T^2] and store.potential [L^2/T^2] of every particle
//! from the tree (built or refitted over the current positions of `store`).
//! One walk per target group (tree::walk_groups: <= 64 nearby particles,
//! contiguous in the store) with an interaction list shared by the group.
//! Opening by `opening` (gravity/opening.hpp), conservative for the whole
//! group: d is the distance from the node's centre of mass to the group's
//! bounding box and l the largest side of the node's particle bounding box;
//! a_old (relative opening) is store.acc_grav on entry, the minimum over the
//! group, and must be there (RuntimeFailure otherwise). A node whose box (cell enlarged by 20 %,
//! and its bbox) overlaps the group's box is always opened. Accepted nodes farther than h_s = 2.8
//! eps from the whole group use monopole (+ quadrupole when params.quadrupole); nearer ones use the
//! softened monopole for targets inside h_s (GADGET-2). Own term excluded. OpenMP over groups;
//! results independent of the thread count. Throws RuntimeFailure when the tree does not cover the
//! store. Instantiated for every gravity::OpeningCriteria type and pair law.
//! `law` (gravity/periodic/pair_laws.hpp) sets the boundaries: OpenLaw (open),
//! EwaldLaw (periodic cube: nearest images, nodes that could reach half a box
//! from a target opened, plus the Ewald table correction per interaction and
//! the particle's own images) or ShortRangeLaw (periodic cube: nearest
//! images, TreePM short-range factors, nodes beyond r_cut from the group not
//! opened; positions must lie in the box, as the tree's root covers it).
//! With a non-empty `active` (one entry per particle), only the particles
//! with active[i] != 0 are targets (individual time steps): the others keep
//! their acc_grav and potential; all particles are sources.
//! Each target's interactions in the walk (particle-particle plus
//! particle-node, the same for every member of its group) are added to
//! store.force_cost (sized to the store, new entries 0): the cost of its
//! force evaluation for the decomposition (integrate/distributed.cpp).
template <class Opening, class Law = OpenLaw>
GravityStats tree_gravity(ParticleStore<3>& store, const tree::Octree<3>& tree,
                          const GravityParams& params, const Opening& opening,
                          FarField precision = FarField::Single, const Law& law = {},
                          std::span<const std::uint8_t> active = {});

//! Gravitational potential energy 1/2 sum_i m_i phi_i [M L^2/T^2] from store.potential.
double potential_energy(const ParticleStore<3>& store);

}  // namespace virial::gravity
