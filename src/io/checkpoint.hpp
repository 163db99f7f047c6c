#pragma once
//! Restart checkpoints: DIR/restart/checkpoint.h5 holds EVERY store field
//! bit-exactly (all for_each_field members, by member name), the box and the
//! integrator state. Written atomically: the new file is written as
//! checkpoint.h5.tmp and fsync'ed, the previous checkpoint is kept as
//! checkpoint.prev.h5, then the new one is renamed over checkpoint.h5, so a
//! crash at any moment leaves a complete checkpoint.h5.
#include <cstdint>
#include <optional>
#include <string>

#include "core/box.hpp"
#include "core/errors.hpp"
#include "core/particle_store.hpp"

namespace virial::io {

//! Integrator state beyond the particles.
struct CheckpointState {
  double time = 0;              //!< simulated time [T]
  std::uint64_t step = 0;       //!< global steps done
  int next_snapshot = 0;        //!< number of the next snapshot_NNNN.h5
  double next_output_time = 0;  //!< simulated time of the next snapshot [T]
  double dt = 0;                //!< current global step [T]
  double E_tot0 = 0;            //!< total energy at the start (for conservation reports)
  double t_begin = 0;           //!< start time of the run (origin of the output schedule) [T]
  std::string params_toml;      //!< the resolved parameters (driver::to_toml)
  // Individual time steps (integrate/time_bins.hpp): the segment in progress.
  bool segment_open = false;   //!< some particles are in mid-step
  double segment_begin = 0;    //!< simulated time of tick 0 [T]
  double segment_end = 0;      //!< simulated time of the segment's last tick [T]
  std::uint64_t tick_now = 0;  //!< the current tick
  //! TreePM's PM step on that timeline [pm_begin, pm_end] (GADGET-2).
  std::uint64_t pm_begin = 0, pm_end = 0;
  //! Sinks formed and gas particles accreted since the run began (src/sinks),
  //! so that the counts of a restarted run are those of the whole run.
  std::uint64_t sinks_formed = 0, sink_accretions = 0;
  //! Net energy radiated by cooling since the run began (statistics.txt's
  //! E_radiated) [code units].
  double E_radiated = 0;
  //! Energy stellar feedback gave the gas since the run began (statistics.txt's
  //! E_feedback) [code units].
  double E_feedback = 0;
};

//! Writes DIR/restart/checkpoint.h5 atomically (creates DIR/restart/ if needed).
//! Throws RuntimeFailure when the write fails; the previous checkpoint stays intact.
template <int Dim>
void write_checkpoint(const std::string& dir, const ParticleStore<Dim>& store, const Box<Dim>& box,
                      const CheckpointState& state);

//! The two files of DIR/restart/: the last checkpoint and the one before it.
enum class CheckpointFile { Main, Previous };
//! DIR/restart/checkpoint.h5 or DIR/restart/checkpoint.prev.h5.
std::string checkpoint_path(const std::string& dir, CheckpointFile which);

//! Reads one of the two files into store and box; throws InputError when it
//! is missing, damaged or its dimension is not Dim.
template <int Dim>
CheckpointState read_checkpoint_file(const std::string& dir, CheckpointFile which,
                                     ParticleStore<Dim>& store, Box<Dim>& box);

//! True when the InputError of read_checkpoint_file says the file is of
//! another dimension (readable, so no reason to fall back to the previous one).
bool is_dimension_mismatch(const InputError& e);

//! The Step of a checkpoint file, when its header can be read.
std::optional<std::uint64_t> checkpoint_step(const std::string& path);

//! The warning of a restart that falls back to the previous checkpoint: why
//! the main file was refused (`reason`), both files (`main`, `prev`: their
//! names as the message gives them) and their steps (the main's when its
//! header is readable), and that the steps between are run again.
std::string fallback_warning(const std::string& reason, const std::string& main,
                             std::optional<std::uint64_t> main_step, const std::string& prev,
                             std::uint64_t prev_step);

//! Reads DIR/restart/checkpoint.h5 or, if that is unreadable and
//! checkpoint.prev.h5 exists, the previous one; `warning` (when given) then
//! gets fallback_warning's text, and is empty otherwise. Throws InputError
//! when there is no readable checkpoint or its dimension is not Dim.
template <int Dim>
CheckpointState read_checkpoint(const std::string& dir, ParticleStore<Dim>& store, Box<Dim>& box,
                                std::string* warning = nullptr);

//! The dimension (1, 2 or 3) of the checkpoint in DIR/restart/; InputError if none is readable.
int checkpoint_dimension(const std::string& dir);

}  // namespace virial::io
