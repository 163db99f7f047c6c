//! The rows of [cooling] (cooling/cooling_params.hpp).
#include "cooling/cooling_params.hpp"

#include <array>
#include <string>

#include "cooling/cooling_function.hpp"
#include "cooling/metal_cooling.hpp"
#include "core/errors.hpp"

namespace virial::cooling {
namespace {

using P = CoolingParams;
constexpr auto kFunctionNames = CoolingFunctions::names;

// clang-format off
const std::array kRows{
  param_row<&P::enabled>("enabled", any_value(),
      "radiative cooling and heating of the gas (docs/physics.md §26); needs physical units "
      "([units] or the IC file's /Units), a 3D run and hydro.eos = \"adiabatic\""),
  param_row<&P::function>("function", any_value(),
      "the cooling function: primordial (H and He in ionisation equilibrium, Katz, Weinberg & "
      "Hernquist 1996, with the UV background and Compton cooling) or koyama-inutsuka (the atomic ISM of Koyama & Inutsuka 2002 as "
      "corrected by Vazquez-Semadeni et al. 2007, neutral gas mu = 1.22)", kFunctionNames),
  param_row<&P::uv_background>("uv_background", any_value(),
      "primordial gas: photo-ionisation and photo-heating by the UV background (not read by "
      "koyama-inutsuka, whose heating is its own)"),
  param_row<&P::temperature_floor>("temperature_floor", greater_than(0),
      "temperature [K] below which no gas cools (gas below it is raised to it at its next step)"),
  param_row<&P::metallicity>("metallicity", closed(0, 1),
      "absolute metal mass fraction Z for metal-line cooling of primordial gas (0 only: this "
      "build has no metal table, docs/physics.md §26.5; koyama-inutsuka's fit includes the "
      "ISM's metal lines)"),
  param_row<&P::timestep_fraction>("timestep_fraction", at_least(0),
      "time steps at most this fraction of the net cooling time u / |du/dt| of each gas "
      "particle (0: no cooling limit; the update within a step is sub-cycled either way)"),
};
// clang-format on

}  // namespace

std::span<const ParamRow<CoolingParams>> CoolingParams::rows() {
  return kRows;
}

void CoolingParams::validate() const {
  check_rows(*this);
  if (!enabled) return;
  if (metallicity > 0 && function == KoyamaInutsuka::name)
    throw InputError("cooling.metallicity = " + format_double(metallicity) +
                     " with cooling.function = \"koyama-inutsuka\": its fit already includes the "
                     "metal lines of the solar-metallicity ISM; set cooling.metallicity = 0");
  if (metallicity > 0 && !kMetalLineCoolingAvailable)
    throw InputError("cooling.metallicity = " + format_double(metallicity) +
                     ": this build has no metal-line cooling table (docs/physics.md §26.5); "
                     "only metal-free primordial gas is supported: set cooling.metallicity = 0");
}

}  // namespace virial::cooling
