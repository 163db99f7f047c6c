#pragma once
//! SIGTERM / SIGINT handling: the run finishes its step, writes a checkpoint
//! and exits with driver::kStoppedBySignal (queue systems send SIGTERM before
//! the kill). A second SIGINT (Ctrl-C again) ends the process at once, in the
//! middle of its step, without a checkpoint. A second SIGTERM only repeats
//! the request: batch systems and mpirun may deliver one SIGTERM twice.
namespace virial::driver {

//! The exit status after a second SIGINT: 128 + SIGINT, what a shell reports
//! for a process that SIGINT killed.
inline constexpr int kSecondInterruptStatus = 130;

//! Installs handlers for SIGTERM and SIGINT that only raise a flag (and end
//! the process on a second SIGINT).
void install_stop_handlers();
//! True once SIGTERM or SIGINT has arrived.
bool stop_requested();
//! Which signal asked to stop (0 if none).
int stop_signal();

}  // namespace virial::driver
