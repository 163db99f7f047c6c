#pragma once
//! [sinks]: sink particles (Bate, Bonnell & Price 1995; docs/physics.md §24),
//! with their rows (core/param_rows.hpp) and the checks that need the rest of
//! the run (the softening, the initial densities).
#include <span>
#include <string_view>

#include "core/param_rows.hpp"

namespace virial::sinks {

struct SinkParams {
  static constexpr std::string_view section = "sinks";
  bool enabled = false;
  double density_threshold = 0;  //!< creation density [M/L^3, code units]; > 0 when enabled
  double accretion_radius = 0;   //!< accretion radius [L]; >= gravity.softening when enabled
  //! BBP95's creation test div a < 0 too (off: Phantom's set of tests;
  //! docs/physics.md §24.2 says why that is the default).
  bool acceleration_test = false;

  //! The rows of [sinks].
  static std::span<const ParamRow<SinkParams>> rows();
  //! Checks every key against its row and, when enabled, that both are set
  //! (InputError naming the key).
  void validate() const;
  //! With sinks enabled: InputError naming sinks.accretion_radius when it is
  //! below the gravitational softening `softening` (gravity.softening), or
  //! when gravity or hydro is off.
  void check_run(double softening, bool gravity_on, bool hydro_on) const;
  //! With sinks enabled: InputError naming sinks.density_threshold when it
  //! does not exceed the largest initial gas density `max_rho` (every dense
  //! particle would become a sink at once).
  void check_initial_density(double max_rho) const;
};

}  // namespace virial::sinks
