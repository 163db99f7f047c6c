#pragma once
//! The gravity physics of a run with its variants resolved: one object, made
//! once from [gravity] when the run is set up (the opening criterion as a type
//! the tree walk is compiled for; periodic solvers slot in here too). The
//! integrator calls it once per force computation.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "gravity/gravity_params.hpp"
#include "gravity/tree_gravity.hpp"
#include "tree/octree.hpp"

namespace virial::gravity {

class MeshProcesses;  // gravity/periodic/mesh_processes.hpp

class GravitySolver {
 public:
  virtual ~GravitySolver() = default;
  //! The parameters the solver was made from (with the softening of set_softening).
  virtual const GravityParams& params() const = 0;
  //! A new softening length eps > 0 [L] for the next force computations, the
  //! solver's tables and mesh kept (they do not depend on it): comoving runs
  //! cap the comoving softening at eps_max_phys / a as a grows.
  virtual void set_softening(double eps) = 0;
  //! How many times the solver has tabulated its periodic correction or made
  //! its mesh (Ewald table, TreePM mesh; 0 for open boundaries): once per
  //! run unless the particle count changes.
  virtual std::uint64_t tables_built() const { return 0; }
  //! Sets store.acc_grav and store.potential of every particle from the tree
  //! (built or refitted over the current positions). `first`: no previous
  //! accelerations exist (a criterion that needs them falls back to geometric).
  //! With a non-empty `active`, only the particles with active[i] != 0 get
  //! new values (individual time steps; all particles are sources).
  virtual GravityStats accelerations(ParticleStore<3>& store, const tree::Octree<3>& tree,
                                     bool first, std::span<const std::uint8_t> active) const = 0;
  //! accelerations() of every particle.
  GravityStats accelerations(ParticleStore<3>& store, const tree::Octree<3>& tree,
                             bool first) const {
    return accelerations(store, tree, first, {});
  }
  //! True when the solver splits into a short-range part (tree) and a
  //! long-range part (mesh, TreePM) that individual time steps update on a
  //! step of its own (GADGET-2's PM step; docs/physics.md §18).
  virtual bool splits_long_range() const { return false; }
  //! The short-range part alone into store.acc_grav and store.potential (as
  //! accelerations(), which for a solver that does not split is all of it).
  virtual GravityStats short_range(ParticleStore<3>& store, const tree::Octree<3>& tree, bool first,
                                   std::span<const std::uint8_t> active) const {
    return accelerations(store, tree, first, active);
  }
  //! The long-range part of every particle into store.acc_long and
  //! store.potential_long (nothing for a solver that does not split).
  virtual void long_range(ParticleStore<3>& /*store*/) const {}
  //! The scale r_s [L] of the short/long-range split for `n` particles (0
  //! when the solver does not split): the PM step keeps displacements below
  //! a fraction of it.
  virtual double split_scale(std::size_t /*n*/) const { return 0; }
  //! Several processes (docs/notes/parallel.md): a solver with a mesh
  //! (TreePM) sizes it for n_total, the particle count over all processes,
  //! and puts it on the processes' slabs; its long_range() then takes this
  //! process's particles and is collective. Nothing for the others.
  virtual void share_mesh(std::shared_ptr<const MeshProcesses> /*processes*/,
                          std::size_t /*n_total*/) {}
  //! The smallest gravity step sqrt(2 eta eps / |a_i|) over the particles
  //! (docs/physics.md §7; Springel 2005 eq. 34); +infinity if no particle accelerates.
  double timestep(const ParticleStore<3>& store) const;
};

//! eps when it is a softening length (> 0, finite); std::invalid_argument
//! otherwise (the check of every set_softening).
double checked_softening(double eps);

//! The solver for `params` in `box`: checks what a run needs beyond the rows
//! (softening > 0, since the gravity step is proportional to sqrt(eps)),
//! throwing InputError naming the key. A periodic box gets the solver of
//! gravity.periodic_method (gravity/periodic/periodic_solvers.hpp).
std::unique_ptr<GravitySolver> make_gravity_solver(const GravityParams& params, const Box<3>& box);

}  // namespace virial::gravity
