//! The rows of [star_formation] (star_formation/star_formation_params.hpp).
#include "star_formation/star_formation_params.hpp"

#include <array>

#include "star_formation/star_formation_model.hpp"

namespace virial::star_formation {
namespace {

using P = StarFormationParams;
constexpr auto kModelNames = StarFormationModels::names;

// clang-format off
const std::array kRows{
  param_row<&P::enabled>("enabled", any_value(),
      "turn dense gas into star particles (PartType4; docs/physics.md §28); needs physical units, "
      "a 3D run with hydro, and springel-hernquist needs cooling.enabled = true with "
      "cooling.function = \"primordial\""),
  param_row<&P::model>("model", any_value(),
      "the star-formation law: springel-hernquist (the effective multiphase model of Springel & "
      "Hernquist 2003: P_eff above the threshold, rate (1 - beta) x rho / t_*) or schmidt (rate "
      "efficiency rho / t_ff above density_threshold and below temperature_threshold, Stinson et "
      "al. 2006)", kModelNames),
  param_row<&P::t_star_gyr>("t_star_gyr", greater_than(0),
      "springel-hernquist: t_0^* [Gyr], the star-formation time scale at the threshold density, "
      "t_* = t_0^* (rho / rho_th)^-1/2 (GADGET's MaxSfrTimescale; SH03's fiducial 2.1)"),
  param_row<&P::supernova_temperature>("supernova_temperature", greater_than(0),
      "springel-hernquist: T_SN [K], the supernova energy per unit mass of massive stars as a "
      "temperature of fully ionised gas, u_SN (GADGET's TempSupernova; SH03: 1e8)"),
  param_row<&P::cloud_temperature>("cloud_temperature", greater_than(0),
      "springel-hernquist: T_c [K], the temperature of the cold clouds, u_c of neutral gas "
      "(GADGET's TempClouds; SH03: 1000)"),
  param_row<&P::beta>("beta", open_closed(0, 1),
      "springel-hernquist: beta, the mass fraction of massive stars that explode at once and "
      "return their gas (GADGET's FactorSN; SH03: 0.1, a Salpeter IMF)"),
  param_row<&P::evaporation_a0>("evaporation_a0", greater_than(0),
      "springel-hernquist: A_0 of the supernova evaporation of clouds, A = A_0 (rho / "
      "rho_th)^-4/5 (GADGET's FactorEVP; SH03: 1000)"),
  param_row<&P::density_threshold>("density_threshold", at_least(0),
      "n_H [cm^-3] of the physical density above which gas forms stars; 0: springel-hernquist "
      "derives it from its other parameters and the cooling function (SH03 eq. 23, 0.13 for the "
      "defaults), schmidt takes 0.1 (Stinson et al. 2006)"),
  param_row<&P::efficiency>("efficiency", open_closed(0, 1),
      "schmidt: eps_ff, the fraction of the gas turned into stars per free-fall time "
      "t_ff = sqrt(3 pi / (32 G rho)) (Stinson et al. 2006's c_* = 0.05)"),
  param_row<&P::temperature_threshold>("temperature_threshold", greater_than(0),
      "schmidt: only gas at or below this temperature [K] forms stars (Stinson et al. 2006: "
      "15000)"),
  param_row<&P::overdensity_threshold>("overdensity_threshold", at_least(0),
      "comoving runs: gas forms stars only where its density is also above this multiple of "
      "the mean baryon density Omega_b rho_crit (1 + z)^3, so that the gas of the early "
      "universe, above density_threshold before it collapses, does not (GADGET's "
      "CritOverDensity: 57.7); Newtonian runs ignore it"),
  param_row<&P::generations>("generations", closed(1, 255),
      "star particles one gas particle forms, each of its initial mass / generations (GADGET's "
      "GENERATIONS); the last takes the rest of the particle"),
};
// clang-format on

}  // namespace

std::span<const ParamRow<StarFormationParams>> StarFormationParams::rows() {
  return kRows;
}

void StarFormationParams::validate() const {
  check_rows(*this);
}

}  // namespace virial::star_formation
