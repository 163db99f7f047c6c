#pragma once
//! [time]: when a run stops and how its steps are bounded, with the rows
//! (core/param_rows.hpp).
#include <span>
#include <string_view>

#include "core/param_rows.hpp"

namespace virial::integrate {

struct TimeParams {
  static constexpr std::string_view section = "time";
  double t_end = 3.0;     //!< simulated time to stop at
  double z_end = 0.0;     //!< cosmological runs end at this redshift (t_end is then not allowed)
  double dt_max = 0.0;    //!< upper limit on the step; 0 = no limit beyond the output interval
  double dt_min = 1e-12;  //!< a step below this aborts the run (something has gone wrong)
  //! Power-of-two individual time bins (GADGET-2/4, SWIFT); false: one global step.
  bool block_steps = true;
  //! Saitoh & Makino (2009) neighbour limiter with wake-up (block steps only).
  bool limiter = true;
  //! The limiter's factor: no step longer than this times any neighbour's.
  //! Saitoh & Makino (2009) and SWIFT use 4; 2 (one bin) keeps the Evrard
  //! collapse's energy 12-26 % better for 2-3 % more force evaluations
  //! (docs/physics.md §18, docs/validation.md).
  double limiter_factor = 2;
  //! Before the active particles' density and force passes, recompute the
  //! density (h, grad-h, div v) of their inactive gas neighbours instead of
  //! using the values predicted from div v (block steps only; docs/physics.md
  //! §18): the Evrard collapse's energy error drops by 18-23 % for 20-30 %
  //! more density evaluations (docs/validation.md).
  bool refresh_neighbours = true;

  //! The rows of [time].
  static std::span<const ParamRow<TimeParams>> rows();
  //! Checks every key and that dt_min <= dt_max.
  void validate() const;
};

}  // namespace virial::integrate
