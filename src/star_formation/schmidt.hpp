#pragma once
//! A Schmidt law (`star_formation.model = "schmidt"`; Katz 1992, Stinson et
//! al. 2006, MNRAS 373, 1074, eq. 1; docs/physics.md §28.2): gas denser than
//! n_H = density_threshold and no hotter than temperature_threshold forms
//! stars at
//!   rho_dot_* = eps_ff rho / t_ff,   t_ff = sqrt(3 pi / (32 G rho)),
//! the physical density's free-fall time; its thermal state is left to the
//! cooling.
#include <cmath>
#include <numbers>
#include <string_view>

#include "core/units.hpp"
#include "star_formation/star_formation_params.hpp"
#include "star_formation/star_forming_gas.hpp"
#include "star_formation/units.hpp"

namespace virial::star_formation {

class Schmidt {
 public:
  static constexpr std::string_view name = "schmidt";
  static constexpr bool needs_primordial_cooling = false;
  //! Its stars return no energy by themselves: that is feedback's (src/feedback).
  static constexpr bool holds_supernova_energy = false;

  Schmidt(const StarFormationParams& p, double /*gamma*/, const GasRates& /*no_uv*/)
      : efficiency_(p.efficiency),
        t_max_(p.temperature_threshold),
        rho_th_(density_of_hydrogen_number(p.density_threshold > 0 ? p.density_threshold
                                                                   : kSchmidtDefaultThreshold)) {}

  //! The physical threshold density [g/cm^3].
  double threshold_density() const { return rho_th_; }
  //! The law leaves the gas one phase.
  bool multiphase_at(double) const { return false; }
  //! The free-fall time of gas of density rho [s].
  static double free_fall_time(double rho) {
    return std::sqrt(3 * std::numbers::pi / (32 * kNewtonG_cgs * rho));
  }
  StarFormingGas evaluate(double rho, double u, const GasRates& rates) const {
    StarFormingGas g;
    if (rho < rho_th_ || rates.temperature(rho, u) > t_max_) return g;
    g.specific_rate = efficiency_ / free_fall_time(rho);
    return g;
  }

 private:
  double efficiency_, t_max_, rho_th_;
};

}  // namespace virial::star_formation
