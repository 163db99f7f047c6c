#pragma once
//! Wall-clock time spent per phase of a step, for the progress line and the
//! benchmark's time split (tree, density, hydro force, gravity, I/O).
#include <omp.h>

namespace virial::integrate {

struct PhaseTimes {
  double tree = 0, density = 0, hydro = 0, gravity = 0, integrate = 0, io = 0;
  //! Sum of all phases [s].
  double total() const { return tree + density + hydro + gravity + integrate + io; }
};

//! Several processes: the work one process does not do, each part also
//! counted in the phase named (the communication calls' own times are
//! parallel::Communicator::traffic()).
struct DistributedTimes {
  double decompose = 0;  //!< decomposition and redistribution (in tree) [s]
  //! SPH ghosts: routes, copies, the work store of locals + ghosts and its
  //! tree, the ghosts' update, the locals back (in density and hydro) [s]
  double halo = 0;
  //! The locally essential tree: summaries, export, assembly, without the
  //! walk (in gravity) [s]
  double let = 0;
  std::uint64_t decompositions = 0;  //!< decompositions (with the tree rebuilds, and rebalances)
  std::uint64_t rebalances = 0;      //!< of which between rebuilds, for imbalance
  std::uint64_t ghosts = 0;          //!< ghosts received, summed over the halos
  std::uint64_t imported = 0;        //!< LET particles and nodes received, summed over the passes
};

//! Adds the wall time of its scope to one PhaseTimes member.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& sink) : sink_(sink), start_(omp_get_wtime()) {}
  ~ScopedTimer() { sink_ += omp_get_wtime() - start_; }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& sink_;
  double start_;
};

}  // namespace virial::integrate
