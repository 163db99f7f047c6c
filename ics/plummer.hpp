#pragma once
//! Plummer (1911) sphere sampled as in Aarseth, Henon & Wielen (1974, A&A 37,
//! 183): positions from the exact cumulative mass profile, isotropic
//! velocities from the exact distribution function by rejection.
#include <cstddef>
#include <cstdint>

#include "core/particle_store.hpp"

namespace virial::ics {

//! Returns n equal-mass (M / n) collisionless particles of a Plummer sphere of
//! total mass M [M] and scale radius a [L] with gravitational constant G,
//! truncated at r < r_max_over_a * a (the mass profile is sampled within the
//! truncation radius and the whole mass M is given to the sample; the velocity
//! distribution is that of the untruncated sphere). Centre of mass and bulk
//! velocity are removed; IDs 1..n; no gas fields. Deterministic for a seed
//! (std::mt19937_64 with its own uniform and direction conversions, so the
//! result is the same on every standard library). Throws InputError for
//! n = 0 or non-positive G, M, a, r_max_over_a.
ParticleStore<3> plummer(std::size_t n, std::uint64_t seed, double G = 1.0, double M = 1.0,
                         double a = 1.0, double r_max_over_a = 100.0);

}  // namespace virial::ics
