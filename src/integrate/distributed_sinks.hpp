#pragma once
//! Sinks on several processes (docs/notes/parallel.md, "Sinks"): the
//! one-process creation and accretion (sinks/sink_step.hpp) run alike on every
//! process over a gathered copy of everything they can touch, and each
//! process applies the outcome to its own particles; the sinks' time steps
//! from every process's sinks.
#include <cstdint>
#include <span>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "parallel/communicator.hpp"
#include "sinks/sink_step.hpp"
#include "tree/octree.hpp"

namespace virial::integrate {

//! sinks::form_and_accrete for the particles of all processes: `store` and
//! `tree` are this process's (locals only, the tree current), `active` per
//! local particle (all when empty). The counts returned are over all
//! processes, the same on every one (so they decide alike on a rebuild);
//! the store loses the local particles that were absorbed. Collective.
sinks::SinkPass distributed_sink_pass(const parallel::Communicator& comm, ParticleStore<3>& store,
                                      const tree::Octree<3>& tree, const Box<3>& box,
                                      const sinks::SinkParams& p, const sinks::Physics& g,
                                      std::span<const std::uint8_t> active);

//! sinks::sink_timesteps for the local sinks against every process's sinks. Collective.
void distributed_sink_timesteps(const parallel::Communicator& comm, const ParticleStore<3>& store,
                                const Box<3>& box, const sinks::Physics& g, std::span<double> dt);

}  // namespace virial::integrate
