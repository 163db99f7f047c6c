#pragma once
//! [cosmology]: the background of a comoving run (docs/interface.md
//! "Cosmology"; docs/physics.md §22), with its rows (core/param_rows.hpp).
#include <span>
#include <string_view>

#include "core/param_rows.hpp"

namespace virial::cosmology {

struct CosmologyParams {
  static constexpr std::string_view section = "cosmology";
  bool enabled = false;       //!< comoving integration with the scale factor as time
  double omega_m = 0.3;       //!< matter density parameter today (dark matter + baryons)
  double omega_lambda = 0.7;  //!< cosmological constant's density parameter today
  double omega_b = 0.0;       //!< baryon density parameter today (part of omega_m)
  double h = 0.7;             //!< H0 / (100 km/s/Mpc)

  //! Curvature density parameter Omega_k = 1 - Omega_m - Omega_Lambda.
  double omega_k() const { return 1.0 - omega_m - omega_lambda; }
  //! The rows of [cosmology].
  static std::span<const ParamRow<CosmologyParams>> rows();
  //! Checks every key and omega_b <= omega_m (InputError naming the keys).
  void validate() const;
};

}  // namespace virial::cosmology
