#pragma once
//! Checking that particle IDs are unique over all processes.
#include <cstdint>
#include <span>
#include <string>

#include "parallel/communicator.hpp"

namespace virial::parallel {

//! Throws InputError on every process when an ID occurs more than once over
//! all processes ("<what>: ParticleIDs are not unique: ID k is used twice ...;
//! renumber the particles"). Each ID goes to one process chosen by a hash of
//! it, which sorts what it receives (8 bytes per particle, one all-to-all).
//! Collective.
void check_unique_ids(const Communicator& comm, std::span<const std::uint64_t> ids,
                      const std::string& what);

}  // namespace virial::parallel
