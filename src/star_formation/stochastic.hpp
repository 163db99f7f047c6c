#pragma once
//! The stochastic conversion of gas into star particles (Springel &
//! Hernquist 2003, sec. 5; docs/physics.md §28.3): over a step dt, gas of
//! mass m that forms stars at the specific rate s = rho_dot_* / rho turns
//! into one star of mass m_* with probability
//!   p = (m / m_*) [1 - exp(-s dt)],
//! so that the expected mass in stars is m [1 - exp(-s dt)], the mass the
//! rate moves in dt at fixed s. The random numbers are a hash of the
//! particle's ID and the time of the step's end, so a run draws the same
//! numbers on any number of threads or processes and after a restart.
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/hash.hpp"

namespace virial::star_formation {

//! The probability that gas of mass m forms a star of mass m_star over dt
//! at the specific rate s (capped at 1).
inline double conversion_probability(double m, double m_star, double s, double dt) {
  const double p = m / m_star * -std::expm1(-s * dt);
  return p < 1 ? p : 1.0;
}

//! A uniform number in [0, 1) for particle `id` at the step ending at `time`
//! (the integration variable, as its bits).
inline double uniform_draw(std::uint64_t id, double time) {
  const std::uint64_t h = mix64(mix64(id) ^ std::bit_cast<std::uint64_t>(time));
  return unit_interval(h);
}

//! Star IDs: a star that a gas particle spawns while it keeps some of its
//! mass takes the gas's ID plus its generation k = 1, 2, ... in the top 8
//! bits; the gas particle's last star takes the gas's own ID. Unique as
//! long as the ICs' IDs are below 2^56 (checked when a run starts), on any
//! number of processes without communication.
inline constexpr int kGenerationShift = 56;
inline constexpr std::uint64_t kLargestGasId = (std::uint64_t{1} << kGenerationShift) - 1;
constexpr std::uint64_t spawned_star_id(std::uint64_t gas_id, std::uint64_t generation) {
  return gas_id + (generation << kGenerationShift);
}

}  // namespace virial::star_formation
