#pragma once
//! What the run does with sinks at a synchronisation point, after the forces
//! and the closing kicks (docs/physics.md §24): sinks form, then accrete, then
//! the absorbed gas leaves the store; and the sinks' own time-step criterion.
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "sinks/creation.hpp"
#include "sinks/sink_params.hpp"
#include "tree/octree.hpp"

namespace virial::sinks {

//! What one pass did.
struct SinkPass {
  std::size_t formed = 0;    //!< new sinks
  std::size_t accreted = 0;  //!< gas particles absorbed by existing sinks
  std::size_t removed = 0;   //!< particles taken out of the store (the tree must be rebuilt)
};

//! Creation and accretion for the particles with active[i] != 0 (all when
//! empty); the store shrinks by SinkPass::removed particles.
SinkPass form_and_accrete(ParticleStore<3>& s, const tree::Octree<3>& tree, const Box<3>& box,
                          const SinkParams& p, const Physics& g,
                          std::span<const std::uint8_t> active);

//! form_and_accrete with the creation's gas neighbours from `near` (sinks/creation.hpp).
SinkPass form_and_accrete(ParticleStore<3>& s, const NeighbourSearch& near, const Box<3>& box,
                          const SinkParams& p, const Physics& g,
                          std::span<const std::uint8_t> active);

//! A sink as its orbital time step needs it (plain data, so that every
//! process's sinks can be gathered: integrate/distributed_sinks.cpp).
struct SinkPoint {
  double x[3];
  double m;
  std::uint64_t id;
};

//! The sinks of the store, in store order.
std::vector<SinkPoint> sink_points(const ParticleStore<3>& s);

//! Lowers dt[i] of every sink of the store to a fraction (kOrbitFraction) of
//! the shortest two-body orbital time 2 pi sqrt(r^3 / (G (m_a + m_b))) to
//! another sink of `sinks` (told apart by ID), r the minimum-image separation
//! in a periodic box and no less than the softening's spline radius (the
//! sinks' orbits in the time bins). One process: `sinks` are the store's own
//! (sink_points); several: every process's.
void sink_timesteps(const ParticleStore<3>& s, std::span<const SinkPoint> sinks, const Box<3>& box,
                    const Physics& g, std::span<double> dt);

//! Steps per two-body orbit of the closest sink pair: 1 / 50.
inline constexpr double kOrbitFraction = 0.02;

}  // namespace virial::sinks
