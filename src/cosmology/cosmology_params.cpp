//! The rows of [cosmology] (cosmology/cosmology_params.hpp).
#include "cosmology/cosmology_params.hpp"

#include <array>

#include "core/errors.hpp"

namespace virial::cosmology {
namespace {

using P = CosmologyParams;
// clang-format off
const std::array kRows{
  param_row<&P::enabled>("enabled", any_value(),
      "comoving integration (GADGET-2): time is the scale factor a, coordinates comoving; needs "
      "a periodic box, [units] (or physical /Units in the IC file), time.z_end, output.redshifts"),
  param_row<&P::omega_m>("omega_m", open_closed(0, 10), "matter density parameter today (dark matter + baryons)"),
  param_row<&P::omega_lambda>("omega_lambda", closed(-10, 10), "cosmological constant's density parameter today"),
  param_row<&P::omega_b>("omega_b", closed(0, 10), "baryon density parameter today (part of omega_m)"),
  param_row<&P::h>("h", greater_than(0), "H0 / (100 km/s/Mpc); lengths and masses are in units of L/h and M/h"),
};
// clang-format on

}  // namespace

std::span<const ParamRow<CosmologyParams>> CosmologyParams::rows() {
  return kRows;
}

void CosmologyParams::validate() const {
  check_rows(*this);
  if (omega_b > omega_m)
    throw InputError("cosmology.omega_b = " + format_double(omega_b) +
                     " exceeds cosmology.omega_m = " + format_double(omega_m) +
                     " (omega_m counts dark matter and baryons)");
}

}  // namespace virial::cosmology
