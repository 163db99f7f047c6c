#pragma once
//! sinks.txt, the per-sink log of a run with sinks (docs/interface.md), as
//! Phantom's .sink files: one row per sink at every step in which a sink
//! formed or a sink's mass changed, and at every snapshot time. Columns:
//! step time ID mass x y z vx vy vz dM/dt, the last the sink's mass change
//! since its previous row over the time between them (0 in its first row).
//! A restart continues the file from the checkpoint's step: later rows (of a
//! run killed past its last checkpoint) are dropped and each sink's last row
//! is read back, so the restarted run writes the rows the uninterrupted one
//! would have.
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/particle_store.hpp"
#include "core/units.hpp"
#include "integrate/simulation.hpp"
#include "parallel/communicator.hpp"

namespace virial::driver {

//! One sink as sinks.txt reports it (plain data: gathered from every process).
struct SinkState {
  std::uint64_t id;
  double mass;
  double x[3];
  double v[3];
};

//! Every process's sinks, sorted by ID, on process 0 (the others get none).
//! Collective when `comm` holds several processes.
std::vector<SinkState> gather_sinks(const ParticleStore<3>& store,
                                    const parallel::Communicator* comm);

class SinkLog {
 public:
  //! Opens DIR/sinks.txt: a new file with its header, or (`append`, a
  //! restart from the checkpoint of step `step`) the existing one, cut after
  //! `step` and read back. `units`: the run's physical units for the header
  //! (none: code units only). Throws RuntimeFailure naming the file.
  SinkLog(const std::string& path, bool append, std::uint64_t step,
          const std::optional<UnitSystem>& units);
  ~SinkLog();
  SinkLog(const SinkLog&) = delete;
  SinkLog& operator=(const SinkLog&) = delete;
  //! Writes one row per sink (sorted by ID) when a sink is new or its mass
  //! differs from its last row, or when `due`; flushed.
  void record(std::uint64_t step, double time, std::span<const SinkState> sinks, bool due);

 private:
  struct Last {
    double time;
    double mass;
  };
  void read_back(std::uint64_t step);
  std::FILE* file_ = nullptr;
  std::string path_;
  std::map<std::uint64_t, Last> last_;
};

//! The run loop's hook: with sinks enabled, gathers the sinks (every process
//! calls) and process 0 records them in `log` (empty elsewhere).
template <int Dim>
void log_sinks(std::optional<SinkLog>& log, const integrate::Simulation<Dim>& sim,
               const parallel::Communicator* comm, std::uint64_t step, bool due) {
  if constexpr (Dim == 3) {
    if (!sim.params().sinks.enabled) return;
    const std::vector<SinkState> all = gather_sinks(sim.store(), comm);
    if (log) log->record(step, sim.time(), all, due);
  } else {
    (void)log, (void)sim, (void)comm, (void)step, (void)due;
  }
}

}  // namespace virial::driver
