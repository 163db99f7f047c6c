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

//! Boxes around this process's gas: runs of `per_box` consecutive gas
//! particles in store order (curve order after redistribute, so each run is
//! compact). Empty without gas.
template <int Dim>
std::vector<GasBox<Dim>> gas_boxes(const ParticleStore<Dim>& store, std::size_t per_box = 64);

//! The ghosts of this process: every gas particle j of another process whose
//! distance to one of this process's gas boxes b (minimum image when periodic)
//! is below (1 + margin) max(h_j, b.h_max), i.e. every particle that can lie
//! within h_i of a local gas particle i (gather) or have i within its own h_j
//! (scatter, the forces' symmetric pairs), for h up to (1 + margin) times the
//! current ones. All fields, by source rank, then source order. Boxes go to
//! every process (P copies; a top tree would trim this). Collective.
//! Which of this process's gas particles exchange_halo sends where
//! (particle idx[k] to process dest[k]): sending the same particles again
//! later (send_copies) updates the ghosts they became. Collective.
struct HaloRoutes {
  std::vector<std::uint32_t> idx;
  std::vector<int> dest;
};
template <int Dim>
HaloRoutes halo_routes(const Communicator& comm, const ParticleStore<Dim>& store,
                       const Box<Dim>& box, double margin = 0.0, std::size_t per_box = 64);

template <int Dim>
ParticleStore<Dim> exchange_halo(const Communicator& comm, const ParticleStore<Dim>& store,
                                 const Box<Dim>& box, double margin = 0.0,
                                 std::size_t per_box = 64);

//! The SPH halo of the target particles only (time bins: the active ones;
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

//! What the SPH passes read of a gas particle of another process (the
//! density pass: pos, vel, mass, h; the force pass also rho, grad-h f, div v,
//! |curl v| and A, whose pressure the receiver computes with the same EOS;
//! the limiter the step length), as it travels: 128 B in 3D against the ~321 B
//! of a whole record.
template <int Dim>
struct GhostRecord {
  double pos[Dim], vel[Dim];
  double mass, h, rho, entropy, grad_h, div_v, curl_v;
  double step;  //!< the particle's step length [T] (the limiter's)
  std::uint64_t id;
  std::uint8_t target;  //!< a target of its owner's density pass (gets a GhostUpdate)
};

//! The density pass's results of a target ghost, sent between the density
//! and the force pass (and A, which the first pass derives from u).
struct GhostUpdate {
  double h, rho, grad_h, div_v, curl_v, entropy;
};

}  // namespace virial::parallel
