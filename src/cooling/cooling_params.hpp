#pragma once
//! [cooling]: radiative cooling and heating of the gas (docs/physics.md §26-27),
//! with its rows (core/param_rows.hpp).
#include <span>
#include <string>
#include <string_view>

#include "core/param_rows.hpp"

namespace virial::cooling {

struct CoolingParams {
  static constexpr std::string_view section = "cooling";
  bool enabled = false;
  //! The cooling function (cooling_function.hpp: CoolingFunctions' names).
  std::string function = "primordial";
  //! Primordial gas: photo-ionisation and photo-heating by the UV background.
  bool uv_background = true;
  double temperature_floor = 10;  //!< [K]; cooling stops there
  double metallicity = 0;         //!< absolute metal mass fraction Z (primordial: metal lines)
  //! Steps no longer than this fraction of the net cooling time u / |du/dt|
  //! (0: no such limit).
  double timestep_fraction = 0.1;

  //! The rows of [cooling].
  static std::span<const ParamRow<CoolingParams>> rows();
  //! Checks every key against its row and the function's own rules
  //! (InputError naming the key).
  void validate() const;
};

}  // namespace virial::cooling
