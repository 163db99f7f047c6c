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
