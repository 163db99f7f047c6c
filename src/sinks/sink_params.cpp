//! The rows of [sinks] (sinks/sink_params.hpp).
#include "sinks/sink_params.hpp"

#include <array>
#include <string>

#include "core/errors.hpp"

namespace virial::sinks {
namespace {

using P = SinkParams;

// clang-format off
const std::array kRows{
  param_row<&P::enabled>("enabled", any_value(),
      "sink particles (Bate, Bonnell & Price 1995): creation and accretion"),
  param_row<&P::density_threshold>("density_threshold", at_least(0),
      "creation density in code units M/L^3 (from g/cm^3: times length_in_cm^3 / mass_in_g of "
      "[units] or of the IC file's /Units): a gas particle denser than this may become a sink "
      "(> 0 and above the initial maximum density when enabled)"),
  param_row<&P::accretion_radius>("accretion_radius", at_least(0),
      "accretion radius of new sinks (>= gravity.softening when enabled)"),
  param_row<&P::acceleration_test>("acceleration_test", any_value(),
      "also require div a < 0 to create a sink (Bate, Bonnell & Price 1995); off: Phantom's "
      "tests, under which the Boss-Bodenheimer binary forms (docs/physics.md §24.2)"),
};
// clang-format on

}  // namespace

std::span<const ParamRow<SinkParams>> SinkParams::rows() {
  return kRows;
}

void SinkParams::validate() const {
  check_rows(*this);
  if (!enabled) return;
  if (!(density_threshold > 0))
    throw InputError(
        "sinks.density_threshold must be > 0 with sinks.enabled = true: the density above which "
        "gas forms sinks, in code units M/L^3 (the mass and length units of [units], or of the "
        "IC file's /Units); a density in g/cm^3 times length_in_cm^3 / mass_in_g is the code "
        "value (1e-12 g/cm^3 is 503 in the Boss-Bodenheimer ICs' units)");
  if (!(accretion_radius > 0))
    throw InputError("sinks.accretion_radius must be > 0 with sinks.enabled = true");
}

void SinkParams::check_run(double softening, bool gravity_on, bool hydro_on) const {
  if (!enabled) return;
  if (!gravity_on || !hydro_on)
    throw InputError(
        "sinks.enabled = true needs gravity and hydro (gravity.enabled, hydro.enabled and gas "
        "in the IC file)");
  if (accretion_radius < softening)
    throw InputError("sinks.accretion_radius = " + format_double(accretion_radius) +
                     " is below gravity.softening = " + format_double(softening) +
                     ": the sink's pull is softened over its accretion radius, so bound gas "
                     "cannot be told apart; raise sinks.accretion_radius or lower the softening");
}

void SinkParams::check_initial_density(double max_rho) const {
  if (!enabled) return;
  if (!(density_threshold > max_rho))
    throw InputError("sinks.density_threshold = " + format_double(density_threshold) +
                     " is not above the largest initial gas density " + format_double(max_rho) +
                     " (both in code units M/L^3): sinks would form at once in the initial "
                     "conditions; raise sinks.density_threshold");
}

}  // namespace virial::sinks
