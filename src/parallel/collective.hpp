#pragma once
//! Errors in collective operations: when one process fails, every process
//! throws the same error, so that none is left waiting in a later call.
#include <functional>

#include "parallel/communicator.hpp"

namespace virial::parallel {

//! Runs `work` on every process, then agrees on the outcome (one reduction,
//! plus a broadcast when something failed): if it threw on any process, every
//! process throws the error of the lowest failing rank, as InputError (when
//! that was one) or RuntimeFailure, its message prefixed by "process r: ".
//! With one process the error is rethrown unchanged. Collective.
void run_collectively(const Communicator& comm, const std::function<void()>& work);

}  // namespace virial::parallel
