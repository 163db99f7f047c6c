#pragma once
//! The star-formation law of a run in code units (docs/physics.md §28): the
//! interface the integrator calls per active gas particle, and
//! make_star_formation_solver, which chooses the law once.
#include <memory>

#include "cooling/cooling_solver.hpp"
#include "star_formation/star_formation_params.hpp"
#include "star_formation/star_forming_gas.hpp"

namespace virial::star_formation {

class StarFormationSolver {
 public:
  virtual ~StarFormationSolver() = default;
  //! The verdict on gas at physical density rho and specific energy u (code
  //! units) at redshift z: specific_rate per code time, u_eff in code units,
  //! relax_time in code time. Gas below the overdensity threshold of
  //! comoving runs forms no stars (and is not multiphase).
  virtual StarFormingGas evaluate(double rho, double u, double z) const = 0;
  //! True when the law's multiphase model holds gas of physical density
  //! rho (code units) at redshift z: its energy is the model's, not the
  //! cooling's.
  virtual bool multiphase_at(double rho, double z) const = 0;
  //! True when the law returns its stars' supernova energy itself.
  virtual bool holds_supernova_energy() const = 0;
  //! The physical threshold density [code units].
  virtual double threshold_density() const = 0;
  //! A mass rate in code units in Msun/yr.
  virtual double solar_masses_per_year(double mass_rate) const = 0;
  virtual const StarFormationParams& params() const = 0;
};

//! The solver of params.model for gas of adiabatic index gamma in `units`
//! (code masses of mass_in_g grams); `cooling` (null: none) gives the net
//! heating and temperature of the gas; `mean_baryon_density`: comoving
//! runs' Omega_b rho_crit today in code units (0: Newtonian, no
//! overdensity threshold). Throws InputError naming
//! star_formation.model when it is unknown, and naming it and
//! cooling.enabled when the law needs primordial cooling and `cooling` is
//! none or another function.
std::unique_ptr<StarFormationSolver> make_star_formation_solver(
    const StarFormationParams& params, double gamma, const cooling::CodeUnits& units,
    double mass_in_g, const cooling::CoolingSolver* cooling, double mean_baryon_density = 0);

}  // namespace virial::star_formation
