#pragma once
//! Barnes-Hut tree gravity over the shared octree: monopole + quadrupole,
//! GADGET-2 spline softening, geometric (Barnes & Hut 1986) or GADGET relative
//! opening (Springel 2005, MNRAS 364, 1105, eq. 18). One walk per leaf, with
//! an interaction list shared by the leaf's particles.
#include <cstdint>

#include "core/params.hpp"
#include "core/particle_store.hpp"
#include "tree/octree.hpp"

namespace virial::gravity {

//! Interaction counts of one force computation (target-source pairs).
struct GravityStats {
  std::uint64_t particle_interactions = 0;  //!< particle-particle evaluations
  std::uint64_t node_interactions = 0;      //!< particle-node (multipole) evaluations
};

//! Sets store.acc_grav [L/T^2] and store.potential [L^2/T^2] of every particle
//! from the tree (built or refitted over the current positions of `store`).
//! Opening: l / d < params.theta with d the distance from the node's centre of
//! mass to the target leaf's bounding box, l the cell side; or, when
//! use_relative_opening, G M l^2 / d^4 <= params.relative_tolerance * |a_old|
//! with a_old = store.acc_grav on entry (minimum over the leaf). A node whose
//! box (cell enlarged by 20 %, and its particles' bounding box) overlaps the
//! leaf's box is always opened. Accepted nodes farther than h_s = 2.8 eps from
//! the whole leaf use monopole (+ quadrupole when params.quadrupole); nearer
//! ones use the softened monopole for targets inside h_s. Own term excluded.
//! OpenMP over leaves; results independent of the thread count.
GravityStats tree_gravity(ParticleStore<3>& store, const tree::Octree<3>& tree,
                          const GravityParams& params, bool use_relative_opening);

//! Gravitational potential energy 1/2 sum_i m_i phi_i [M L^2/T^2] from store.potential.
double potential_energy(const ParticleStore<3>& store);

}  // namespace virial::gravity
