//! The rows of [feedback] (feedback/feedback_params.hpp).
#include "feedback/feedback_params.hpp"

#include <array>

#include "feedback/feedback_model.hpp"

namespace virial::feedback {
namespace {

using P = FeedbackParams;
constexpr auto kModelNames = FeedbackModels::names;

// clang-format off
const std::array kRows{
  param_row<&P::enabled>("enabled", any_value(),
      "return the supernova energy of star particles to the gas (docs/physics.md §29); needs "
      "physical units, a 3D run with hydro, and with the time bins time.limiter = true; not with "
      "star_formation.model = \"springel-hernquist\", whose effective model holds that energy"),
  param_row<&P::model>("model", any_value(),
      "the feedback model: thermal-stochastic (Dalla Vecchia & Schaye 2012: each of a star's "
      "n_ngb nearest gas particles is heated by heating_temperature with the probability that "
      "makes the expected energy the supernovae's)", kModelNames),
  param_row<&P::heating_temperature>("heating_temperature", greater_than(0),
      "thermal-stochastic: Delta T [K] of a heated particle, as fully ionised gas (Dalla Vecchia "
      "& Schaye 2012's and EAGLE's 10^7.5)"),
  param_row<&P::delay_myr>("delay_myr", greater_than(0),
      "a star's age [Myr] when its supernovae go off, all at once (Dalla Vecchia & Schaye 2012: "
      "30, the lifetime of the least massive progenitors)"),
  param_row<&P::supernovae_per_solar_mass>("supernovae_per_solar_mass", greater_than(0),
      "core-collapse supernovae per solar mass of stars formed (a Chabrier 2003 IMF over "
      "0.1-100 Msun with progenitors of 6-100 Msun: 1.736e-2)"),
  param_row<&P::supernova_energy_erg>("supernova_energy_erg", greater_than(0),
      "the energy of one supernova [erg]"),
  param_row<&P::energy_fraction>("energy_fraction", open_closed(0, 1),
      "f_th: the fraction of the supernova energy given to the gas"),
  param_row<&P::n_ngb>("n_ngb", closed(1, 1000),
      "the nearest gas particles of a star that share its energy (Dalla Vecchia & Schaye "
      "2012: 48)"),
};
// clang-format on

}  // namespace

std::span<const ParamRow<FeedbackParams>> FeedbackParams::rows() {
  return kRows;
}

void FeedbackParams::validate() const {
  check_rows(*this);
}

}  // namespace virial::feedback
