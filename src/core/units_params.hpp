#pragma once
//! [units]: the physical units of a run (docs/interface.md "Units"), with
//! their rows (core/param_rows.hpp). All three factors 0 (the default) means
//! no [units] section: code units with G = gravity.G, unless the IC file has
//! physical /Units, which the run then adopts.
#include <span>
#include <string>
#include <string_view>

#include "core/param_rows.hpp"
#include "core/units.hpp"

namespace virial {

struct UnitsParams {
  static constexpr std::string_view section = "units";
  double length_in_cm = 0;          //!< length unit [cm]; 0 = not set
  double mass_in_g = 0;             //!< mass unit [g]; 0 = not set
  double velocity_in_cm_per_s = 0;  //!< velocity unit [cm/s]; 0 = not set

  //! True when the three factors are given.
  bool given() const { return length_in_cm > 0 && mass_in_g > 0 && velocity_in_cm_per_s > 0; }
  //! The unit system (given() must hold).
  UnitSystem system() const { return {length_in_cm, mass_in_g, velocity_in_cm_per_s}; }
  //! The rows of [units].
  static std::span<const ParamRow<UnitsParams>> rows();
  //! Checks every key and that the three are given together (InputError naming them).
  void validate() const;
};

//! Checks that the IC file's /Units `file` agree with the given [units]
//! within 1e-6 relative; throws InputError naming both and `what` (the IC file).
void check_units_agree(const UnitsParams& given, const UnitSystem& file, const std::string& what);

}  // namespace virial
