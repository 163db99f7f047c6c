#pragma once
//! Conserved quantities of a run and the statistics.txt log (INTERFACE.md:
//! E_kin = sum 1/2 m v^2, E_int = sum m u, E_pot = 1/2 sum m Phi).
#include <cstdio>
#include <string>

#include "core/particle_store.hpp"

namespace virial::integrate {

//! Energies, total linear and angular momentum (3 components even in 1D/2D).
struct Conserved {
  double E_kin = 0, E_int = 0, E_pot = 0;
  double p[3] = {0, 0, 0};
  double L[3] = {0, 0, 0};
  //! E_kin + E_int + E_pot.
  double E_tot() const { return E_kin + E_int + E_pot; }
};

//! Sums the conserved quantities over all particles (deterministic order).
template <int Dim>
Conserved measure(const ParticleStore<Dim>& store);

//! Appends one row per step to DIR/statistics.txt, flushed every row so a
//! killed run keeps its log. Columns: step time dt E_kin E_int E_pot E_tot
//! p_x p_y p_z L_x L_y L_z wall.
class StatisticsLog {
 public:
  //! Opens (creating, or appending when `append`) the file; throws RuntimeFailure naming it.
  StatisticsLog(const std::string& path, bool append);
  ~StatisticsLog();
  StatisticsLog(const StatisticsLog&) = delete;
  StatisticsLog& operator=(const StatisticsLog&) = delete;
  //! Writes one row.
  void write(std::uint64_t step, double time, double dt, const Conserved& c, double wall);

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace virial::integrate
