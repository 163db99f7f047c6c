//! The rows of [units] (core/units_params.hpp).
#include "core/units_params.hpp"

#include <array>
#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace virial {
namespace {

using P = UnitsParams;
// clang-format off
const std::array kRows{
  param_row<&P::length_in_cm>("length_in_cm", at_least(0),
      "length unit in cm (e.g. 3.085678e21 for kpc; kpc/h in cosmological runs); 0 = no [units]: "
      "code units, or the IC file's /Units"),
  param_row<&P::mass_in_g>("mass_in_g", at_least(0),
      "mass unit in g (e.g. 1.989e43 for 1e10 Msun; 1e10 Msun/h in cosmological runs); 0 = not set"),
  param_row<&P::velocity_in_cm_per_s>("velocity_in_cm_per_s", at_least(0),
      "velocity unit in cm/s (e.g. 1e5 for km/s); 0 = not set. With [units], G is Newton's "
      "constant 6.6743e-8 cgs in these units"),
};
// clang-format on

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b));
}

}  // namespace

std::span<const ParamRow<UnitsParams>> UnitsParams::rows() {
  return kRows;
}

void UnitsParams::validate() const {
  check_rows(*this);
  const int n = (length_in_cm > 0) + (mass_in_g > 0) + (velocity_in_cm_per_s > 0);
  if (n != 0 && n != 3)
    throw InputError(
        "[units] needs all three of units.length_in_cm, units.mass_in_g and "
        "units.velocity_in_cm_per_s (given: " +
        format_double(length_in_cm) + ", " + format_double(mass_in_g) + ", " +
        format_double(velocity_in_cm_per_s) + "); give all three or none");
}

void check_units_agree(const UnitsParams& given, const UnitSystem& file, const std::string& what) {
  if (close(given.length_in_cm, file.length_in_cm) && close(given.mass_in_g, file.mass_in_g) &&
      close(given.velocity_in_cm_per_s, file.velocity_in_cm_per_s))
    return;
  throw InputError(
      what + " has /Units (length " + format_double(file.length_in_cm) + " cm, mass " +
      format_double(file.mass_in_g) + " g, velocity " + format_double(file.velocity_in_cm_per_s) +
      " cm/s) that differ from [units] (units.length_in_cm = " + format_double(given.length_in_cm) +
      ", units.mass_in_g = " + format_double(given.mass_in_g) +
      ", units.velocity_in_cm_per_s = " + format_double(given.velocity_in_cm_per_s) +
      "); give the file's units in [units] or remove the section to adopt them");
}

}  // namespace virial
