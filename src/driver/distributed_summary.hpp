#pragma once
//! The run summary of a run on several processes: per process, the work one
//! process does not do (decomposition, SPH halos, the locally essential
//! tree) and the time in communication calls, so that the communication
//! share of a step can be read off (docs/benchmarks.md "Several processes").
#include <cstddef>
#include <string>
#include <vector>

#include "integrate/timers.hpp"
#include "parallel/communicator.hpp"

namespace virial::driver {

//! One line per process (on process 0; empty on the others), from this
//! process's phase times, distributed parts, local particle count and the
//! run's wall time. Collective.
std::vector<std::string> distributed_summary(const parallel::Communicator& comm,
                                             const integrate::PhaseTimes& phases,
                                             const integrate::DistributedTimes& parts,
                                             std::size_t n_local, double wall);

}  // namespace virial::driver
