#pragma once
//! SPH halos: copies ("ghosts") of the gas particles of other processes that
//! can be neighbours of this process's gas particles, found from the tight
//! boxes of each process's gas along the curve (GADGET-2 exports particles to
//! the domains their smoothing spheres reach: Springel 2005 §5; here the
//! boxes are exchanged instead of a top tree, see docs/notes/parallel.md).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "core/vec.hpp"
#include "parallel/communicator.hpp"
#include "tree/octree.hpp"

namespace virial::parallel {

//! A tight box around some gas particles of one process, with their largest h.
template <int Dim>
struct GasBox {
  std::array<double, Dim> lo{}, hi{};  //!< corners [L] (plain arrays: sent as bytes)
  double h_max = 0;                    //!< largest h inside [L]
};

//! Gas particles of this process to send as ghosts: particle idx[k] to
//! process dest[k]. Sending the same particles again later updates the
//! ghosts they became.
struct HaloRoutes {
  std::vector<std::uint32_t> idx;
  std::vector<int> dest;
};

//! The SPH halo of the target particles (time bins: the active ones;
//! docs/notes/parallel.md "SPH passes"): boxes of runs of `per_box`
//! consecutive targets go to every process, and each process finds with its
//! tree the gas particles j with gap(j, b) < (1 + margin) max(h_j, h_max(b))
//! for some box b: the gather and scatter neighbours of the targets, for h up
//! to (1 + margin) times the current. `tree` is tree::build_in_cell or
//! refit of `store` with its current positions and h. `targets`: one flag
//! per particle of `store` (empty: every gas particle). Collective.
struct TargetHalo {
  //! Ghosts to send: particle idx[k] to process dest[k]; dest ascending, and
  //! for each destination idx ascending (store order: curve order).
  HaloRoutes routes;
  //! This process's gas particles that its own targets can reach, ascending
  //! (all its gas when at least half of it are targets: the search would
  //! find nearly all).
  std::vector<std::uint32_t> local;
};
template <int Dim>
TargetHalo target_halo(const Communicator& comm, const ParticleStore<Dim>& store,
                       const tree::Octree<Dim>& tree, const Box<Dim>& box,
                       std::span<const std::uint8_t> targets, double margin,
                       std::size_t per_box = 64);

//! The scalar gas fields the SPH passes read of a gas particle of another
//! process besides pos and vel, each named once: the density pass reads
//! mass, h and the div v of the last viscosity update (the limiter's R,
//! sph/density_pass.hpp), the force pass also rho, grad-h f, div v, |curl v|,
//! A, whose pressure the receiver computes with the same EOS, alpha_visc, and
//! the conduction switch alpha_u (sph/conduction.hpp: its pair term takes the
//! mean of both). GhostRecord, the work store's rows, the density results
//! copied back and the ghosts' update between the passes walk this list: [0,
//! kGhostUpdatedFrom) travel once (mass, div_v_prev, alpha_u: no pass changes
//! them; alpha_u is set at the start of a step); [kGhostUpdatedFrom,
//! kGhostResultsEnd) are the density pass's results (h, rho, f, div v, |curl
//! v|), copied back to the owner's store; everything from kGhostUpdatedFrom
//! on (the results, A, which the first pass derives from u, and alpha_visc,
//! which the owner updates after the density pass) travels again as a
//! GhostUpdate.
inline constexpr std::size_t kGhostFieldCount = 10;
inline constexpr std::size_t kGhostUpdatedFrom = 3;
inline constexpr std::size_t kGhostResultsEnd = 8;
template <int Dim>
inline constexpr std::array<std::vector<double> ParticleStore<Dim>::*, kGhostFieldCount>
    kGhostFields = {&ParticleStore<Dim>::mass,       &ParticleStore<Dim>::div_v_prev,
                    &ParticleStore<Dim>::alpha_cond, &ParticleStore<Dim>::h,
                    &ParticleStore<Dim>::rho,        &ParticleStore<Dim>::grad_h,
                    &ParticleStore<Dim>::div_v,      &ParticleStore<Dim>::curl_v,
                    &ParticleStore<Dim>::entropy,    &ParticleStore<Dim>::alpha_visc};

//! A gas particle of another process as it travels: pos, vel, the
//! kGhostFields in their order, the limiter's step length; 152 B in 3D
//! against the 377 B of a whole gas record (docs/notes/memory.md).
template <int Dim>
struct GhostRecord {
  double pos[Dim], vel[Dim];
  double field[kGhostFieldCount];  //!< kGhostFields<Dim>[f] of the particle
  double step;                     //!< the particle's step length [T] (the limiter's)
  std::uint64_t id;
  std::uint8_t target;  //!< a target of its owner's density pass (gets a GhostUpdate)
};

//! A target ghost's fields from kGhostFields[kGhostUpdatedFrom] on, sent
//! between the density and the force pass.
struct GhostUpdate {
  double field[kGhostFieldCount - kGhostUpdatedFrom];
};

static_assert(sizeof(GhostRecord<3>) == 152 && sizeof(GhostUpdate) == 56,
              "the message sizes docs/notes/parallel.md quotes");

}  // namespace virial::parallel
