#pragma once
//! [cosmology]: the background of a comoving run (docs/interface.md
//! "Cosmology"; docs/physics.md §22), with its rows (core/param_rows.hpp).
#include <cmath>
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
  //! E(a)^2 = (H(a) / H0)^2 = Omega_m a^-3 + Omega_k a^-2 + Omega_Lambda (no
  //! radiation; docs/physics.md §22.1). The one definition of the Friedmann
  //! equation: the run's background, the ICs' growth and `virial fof` use it.
  double e2_of_a(double a) const {
    return omega_m / (a * a * a) + omega_k() / (a * a) + omega_lambda;
  }
  //! E(a) = H(a) / H0 (NaN where E^2 < 0).
  double e_of_a(double a) const { return std::sqrt(e2_of_a(a)); }
  //! Matter density parameter at a: Omega_m a^-3 / E(a)^2.
  double omega_m_at(double a) const { return omega_m / (a * a * a * e2_of_a(a)); }
  //! The rows of [cosmology].
  static std::span<const ParamRow<CosmologyParams>> rows();
  //! Checks every key and omega_b <= omega_m (InputError naming the keys).
  void validate() const;
};

}  // namespace virial::cosmology
