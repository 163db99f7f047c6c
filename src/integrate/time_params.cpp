//! The rows of [time] (integrate/time_params.hpp).
#include "integrate/time_params.hpp"

#include <array>

#include "core/errors.hpp"

namespace virial::integrate {
namespace {

using P = TimeParams;
const std::array kRows{
    param_row<&P::t_end>("t_end", at_least(0), "simulated time to stop at"),
    param_row<&P::z_end>("z_end", at_least(0),
                         "cosmological runs end at this redshift (t_end is then not allowed)"),
    param_row<&P::dt_max>("dt_max", at_least(0),
                          "upper limit on the time step (cosmological runs: in ln a); 0 = no limit "
                          "beyond the output interval (cosmological runs: 0.025 in ln a)"),
    param_row<&P::dt_min>("dt_min", greater_than(0),
                          "a step below this aborts the run (something has gone wrong)"),
    param_row<&P::block_steps>("block_steps", any_value(),
                               "power-of-two individual time bins (GADGET-2/4, SWIFT); false: one "
                               "global step"),
    param_row<&P::limiter>(
        "limiter", any_value(),
        "Saitoh & Makino (2009) neighbour limiter with wake-up (factor: limiter_factor)"),
    param_row<&P::limiter_factor>("limiter_factor", closed(2, 64),
                                  "the limiter's factor: no step longer than this times a "
                                  "neighbour's; a particle in mid-step whose step is longer is "
                                  "woken up (2: one bin apart)"),
    param_row<&P::refresh_neighbours>(
        "refresh_neighbours", any_value(),
        "recompute the density of the active particles' inactive gas neighbours before their "
        "forces, instead of predicting it from div v (block steps only)"),
};

}  // namespace

std::span<const ParamRow<TimeParams>> TimeParams::rows() {
  return kRows;
}

void TimeParams::validate() const {
  check_rows(*this);
  if (dt_max > 0 && dt_min > dt_max)
    throw InputError("parameters time.dt_min = " + format_double(dt_min) + " and time.dt_max = " +
                     format_double(dt_max) + " are inconsistent: dt_min must not exceed dt_max");
}

}  // namespace virial::integrate
