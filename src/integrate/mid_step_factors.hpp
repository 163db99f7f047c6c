#pragma once
//! The comoving kick factors from the middle of a particle's step to a tick
//! `to`, for the predictions and closing kicks of comoving runs
//! (docs/physics.md §22). Particles in one bin share the middle of their
//! step, so the factors are computed once per distinct middle and cached.
//! One cache per thread: the factors are pure functions of the middle, so
//! the values do not depend on which thread computes them.
#include <unordered_map>

#include "integrate/time_bins.hpp"
#include "integrate/time_coordinate.hpp"

namespace virial::integrate {

class MidStepFactors {
 public:
  MidStepFactors(const TimeCoordinate& coord, const TimeLine& line, Tick to)
      : coord_(coord), line_(line), t_to_(line.time(to)) {}

  //! The factors of [middle of the step [ti_begin, ti_end], to].
  const StepFactors& operator()(Tick ti_begin, Tick ti_end) {
    const Tick key = ti_begin + ti_end;  // twice the middle tick
    auto it = seen_.find(key);
    if (it == seen_.end()) {
      const double mid = line_.t_begin + static_cast<double>(key) * (0.5 * line_.tick());
      it = seen_.emplace(key, coord_.factors(mid, t_to_)).first;
    }
    return it->second;
  }

 private:
  const TimeCoordinate& coord_;
  const TimeLine& line_;
  double t_to_;
  std::unordered_map<Tick, StepFactors> seen_;
};

}  // namespace virial::integrate
