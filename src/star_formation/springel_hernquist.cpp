//! The effective multiphase model of Springel & Hernquist (2003)
//! (star_formation/springel_hernquist.hpp).
#include "star_formation/springel_hernquist.hpp"

#include <cmath>

#include "core/primordial_gas.hpp"
#include "star_formation/units.hpp"

namespace virial::star_formation {

SpringelHernquist::SpringelHernquist(const StarFormationParams& p, double gamma,
                                     const GasRates& no_uv)
    : gamma_(gamma),
      beta_(p.beta),
      a0_(p.evaporation_a0),
      t0_(p.t_star_gyr * kSecondsPerGyr),
      u_sn_(energy_of_temperature(p.supernova_temperature, gamma,
                                  mean_molecular_weight(Ionisation::FullyIonised))),
      u_c_(energy_of_temperature(p.cloud_temperature, gamma,
                                 mean_molecular_weight(Ionisation::Neutral))),
      u_4_(energy_of_temperature(1e4, gamma, mean_molecular_weight(Ionisation::FullyIonised))) {
  if (p.density_threshold > 0) {
    rho_th_ = density_of_hydrogen_number(p.density_threshold);
    return;
  }
  // Eq. 23: Lambda / rho^2 of the hot phase at threshold, at a density
  // where only collisional processes count (n_H = 1 cm^-3).
  const double rho_ref = density_of_hydrogen_number(1.0);
  const double u_h = u_sn_ / (1 + a0_) + u_c_;
  const double lambda0 = -no_uv.net_heating(rho_ref, u_h) / rho_ref;
  const double x_th = 1 + (a0_ + 1) * (u_c_ - u_4_) / u_sn_;
  rho_th_ =
      x_th / ((1 - x_th) * (1 - x_th)) * (beta_ * u_sn_ - (1 - beta_) * u_c_) / (t0_ * lambda0);
}

double SpringelHernquist::hot_energy(double rho) const {
  const double A = a0_ * std::pow(rho / rho_th_, -0.8);
  return u_sn_ / (1 + A) + u_c_;
}

double SpringelHernquist::cold_fraction(double rho, double cooling) const {
  if (!(cooling > 0)) return 0;  // a hot phase that does not cool forms no clouds
  const double t_star = t0_ * std::sqrt(rho_th_ / rho);
  const double y = t_star * cooling / (beta_ * u_sn_ - (1 - beta_) * u_c_);
  // x = 1 + 1/(2y) - sqrt(1/y + 1/(4y^2)) loses its digits for small y
  // (its terms cancel); this is the same root of y (1 - x)^2 = x without a
  // difference.
  const double s = 1 + std::sqrt(1 + 4 * y);
  return 4 * y / (s * s);
}

double SpringelHernquist::effective_pressure(double rho, const GasRates& rates) const {
  if (rho < rho_th_) return 0;
  const double u_h = hot_energy(rho);
  const double x = cold_fraction(rho, -rates.net_heating(rho, u_h));
  return (gamma_ - 1) * rho * ((1 - x) * u_h + x * u_c_);
}

StarFormingGas SpringelHernquist::evaluate(double rho, double u, const GasRates& rates) const {
  StarFormingGas g;
  if (rho < rho_th_) return g;
  const double A = a0_ * std::pow(rho / rho_th_, -0.8);
  const double u_h = u_sn_ / (1 + A) + u_c_;
  const double t_star = t0_ * std::sqrt(rho_th_ / rho);
  const double x = cold_fraction(rho, -rates.net_heating(rho, u_h));
  if (x == 0) return g;  // a hot phase that does not cool: one phase, cooled as usual
  g.multiphase = true;
  g.cold_fraction = x;
  g.u_eff = (1 - x) * u_h + x * u_c_;
  g.specific_rate = (1 - beta_) * x / t_star;
  // The hot phase reaches u_h on the time scale of its supernova heating,
  // t_* (1 - x) / (x beta (1 + A)) (GADGET's trelax), and gas hotter than
  // u_eff no slower than it cools.
  g.relax_time = t_star * (1 - x) / (x * beta_ * (1 + A));
  if (u > g.u_eff) {
    const double q = -rates.net_heating(rho, u);
    const double t_cool = q > 0 ? u / q : 0;
    if (t_cool > 0 && t_cool < g.relax_time) g.relax_time = t_cool;
  }
  return g;
}

}  // namespace virial::star_formation
