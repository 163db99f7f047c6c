#pragma once
//! Writes a galaxy IC file whose collisionless particles are spread over
//! GADGET's types 1, 2 and 3 (halo, disc, bulge): the snapshot writer puts
//! every collisionless particle in /PartType1, so the disc and bulge are
//! moved to /PartType2 and /PartType3 (without AccretionRadius, which the
//! reader takes as collisionless) and the header counts follow.
#include <array>
#include <cstddef>
#include <string>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "io/snapshot.hpp"

namespace virial::app {

//! `store` holds count[0] gas, then count[1], count[2], count[3] collisionless
//! particles of types 1, 2, 3, in that order. Written atomically: PATH.parts
//! is made complete and renamed to `path`; InputError / RuntimeFailure as
//! io::write_snapshot.
void write_galaxy_snapshot(const std::string& path, const ParticleStore<3>& store,
                           const std::array<std::size_t, 4>& count, const io::SnapshotMeta& meta);

}  // namespace virial::app
