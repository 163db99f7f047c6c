//! make_star_formation_solver and the one solver template over the laws
//! (star_formation/star_formation_solver.hpp): code units to cgs and the gas
//! physics of the run's cooling.
#include "star_formation/star_formation_solver.hpp"

#include <string>

#include "cooling/primordial.hpp"
#include "core/errors.hpp"
#include "core/primordial_gas.hpp"
#include "star_formation/star_formation_model.hpp"
#include "star_formation/units.hpp"

namespace virial::star_formation {
namespace {

//! The gas physics of `cooling` at redshift z in cgs; without cooling, no
//! net heating and the temperature of neutral gas.
GasRates rates_of(const cooling::CoolingSolver* cooling, const cooling::CodeUnits& units,
                  double gamma, double z) {
  if (!cooling) {
    const double mu = mean_molecular_weight(Ionisation::Neutral);
    return {[](double, double) { return 0.0; },
            [gamma, mu](double, double u) { return temperature_of_energy(u, gamma, mu); }};
  }
  return {[cooling, units, z](double rho, double u) {
            return cooling->net_heating(rho / units.density_in_g_per_cm3,
                                        u / units.energy_in_erg_per_g, z) *
                   units.energy_in_erg_per_g / units.time_in_s;
          },
          [cooling, units, z](double rho, double u) {
            return cooling
                ->state(rho / units.density_in_g_per_cm3, u / units.energy_in_erg_per_g, z)
                .temperature;
          }};
}

template <StarFormationModel M>
class Solver final : public StarFormationSolver {
 public:
  Solver(const StarFormationParams& p, double gamma, const cooling::CodeUnits& units,
         double mass_in_g, const cooling::CoolingSolver* cooling, const GasRates& no_uv,
         double mean_baryon_density)
      : params_(p),
        mean_baryon_density_(mean_baryon_density),
        model_(p, gamma, no_uv),
        units_(units),
        mass_in_g_(mass_in_g),
        gamma_(gamma),
        cooling_(cooling) {}

  StarFormingGas evaluate(double rho, double u, double z) const override {
    if (!overdense(rho, z)) return {};
    StarFormingGas g =
        model_.evaluate(rho * units_.density_in_g_per_cm3, u * units_.energy_in_erg_per_g,
                        rates_of(cooling_, units_, gamma_, z));
    g.specific_rate *= units_.time_in_s;
    g.relax_time /= units_.time_in_s;
    g.u_eff /= units_.energy_in_erg_per_g;
    return g;
  }
  bool multiphase_at(double rho, double z) const override {
    return overdense(rho, z) && model_.multiphase_at(rho * units_.density_in_g_per_cm3);
  }
  bool holds_supernova_energy() const override { return M::holds_supernova_energy; }
  double threshold_density() const override {
    return model_.threshold_density() / units_.density_in_g_per_cm3;
  }
  double solar_masses_per_year(double mass_rate) const override {
    return mass_rate * mass_in_g_ / units_.time_in_s * kSecondsPerYear / kSolarMass_cgs;
  }
  const StarFormationParams& params() const override { return params_; }

 private:
  //! Above the overdensity threshold (always in Newtonian runs).
  bool overdense(double rho, double z) const {
    const double zp1 = 1 + z;
    return rho >= params_.overdensity_threshold * mean_baryon_density_ * zp1 * zp1 * zp1;
  }
  StarFormationParams params_;
  double mean_baryon_density_;
  M model_;
  cooling::CodeUnits units_;
  double mass_in_g_, gamma_;
  const cooling::CoolingSolver* cooling_;
};

}  // namespace

std::unique_ptr<StarFormationSolver> make_star_formation_solver(
    const StarFormationParams& params, double gamma, const cooling::CodeUnits& units,
    double mass_in_g, const cooling::CoolingSolver* cooling, double mean_baryon_density) {
  params.validate();
  // The threshold of the multiphase model comes from collisional cooling
  // only: the run's cooling function without its UV background, at z = 0.
  std::unique_ptr<cooling::CoolingSolver> no_uv;
  if (cooling) {
    cooling::CoolingParams c = cooling->params();
    c.uv_background = false;
    no_uv = cooling::make_cooling_solver(c, gamma, units);
  }
  const GasRates no_uv_rates = rates_of(no_uv.get(), units, gamma, 0.0);
  return StarFormationModels::select(
      params.model, "star_formation.model",
      [&]<class M>(std::type_identity<M>) -> std::unique_ptr<StarFormationSolver> {
        if (M::needs_primordial_cooling &&
            !(cooling && cooling->params().function == cooling::Primordial::name))
          throw InputError("star_formation.model = \"" + std::string(M::name) +
                           "\" needs cooling.enabled = true and cooling.function = "
                           "\"primordial\" (its cloud fraction and threshold come from the "
                           "cooling of the hot phase); turn that cooling on, or use "
                           "star_formation.model = \"schmidt\"");
        return std::make_unique<Solver<M>>(params, gamma, units, mass_in_g, cooling, no_uv_rates,
                                           mean_baryon_density);
      });
}

}  // namespace virial::star_formation
