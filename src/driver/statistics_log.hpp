#pragma once
//! The statistics.txt log of a run (docs/interface.md): one row per step.
#include <cstdint>
#include <cstdio>
#include <string>

#include "integrate/diagnostics.hpp"

namespace virial::driver {

using integrate::Conserved;

//! Appends one row per step to DIR/statistics.txt, flushed every row so a
//! killed run keeps its log. Columns: step time dt E_kin E_int E_pot E_tot
//! p_x p_y p_z L_x L_y L_z wall n_active, then a z in cosmological runs and
//! mass n_sinks in runs with sinks (docs/interface.md).
class StatisticsLog {
 public:
  //! Opens (creating, or appending when `append`) the file; throws RuntimeFailure naming it.
  //! `cosmological`: two more columns, a and z (docs/interface.md "Cosmology");
  //! `sinks`: two more, the total mass and the number of sinks ("Sinks").
  StatisticsLog(const std::string& path, bool append, bool cosmological = false,
                bool sinks = false);
  ~StatisticsLog();
  StatisticsLog(const StatisticsLog&) = delete;
  StatisticsLog& operator=(const StatisticsLog&) = delete;
  //! Writes one row (`a`: the scale factor, for the cosmological columns).
  void write(std::uint64_t step, double time, double dt, const Conserved& c, double wall,
             std::size_t n_active, double a = 1);

 private:
  bool cosmological_ = false;
  bool sinks_ = false;
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace virial::driver
