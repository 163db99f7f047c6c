#pragma once
//! The cooling of gas particles in code units (docs/physics.md §26-27): the
//! interface the integrator calls per active particle, and
//! make_cooling_solver, which chooses the cooling function once.
#include <memory>

#include "cooling/cooling_params.hpp"
#include "cooling/gas_state.hpp"
#include "core/units.hpp"

namespace virial::cooling {

//! Code units in cgs for physical densities, energies and times: with
//! cosmology, lengths and masses per h and times per h (GADGET), h = 1
//! otherwise.
struct CodeUnits {
  double density_in_g_per_cm3 = 1;
  double energy_in_erg_per_g = 1;  //!< of u
  double time_in_s = 1;

  CodeUnits() = default;
  CodeUnits(const UnitSystem& u, double h)
      : density_in_g_per_cm3(u.mass_in_g / (u.length_in_cm * u.length_in_cm * u.length_in_cm) * h *
                             h),
        energy_in_erg_per_g(u.velocity_in_cm_per_s * u.velocity_in_cm_per_s),
        time_in_s(u.time_in_s() / h) {}
};

//! The cooling at one redshift, its rates chosen once (the tables of the
//! background's rows, its rates at z) for a loop over a step's particles;
//! its answers are CoolingSolver's at that z. Safe to use from several
//! threads at once.
class CoolingAtRedshift {
 public:
  virtual ~CoolingAtRedshift() = default;
  //! CoolingSolver::cooled at this redshift.
  virtual double cooled(double rho, double u, double dt, double dlnrho_dt = 0) const = 0;
  //! CoolingSolver::cooling_time at this redshift.
  virtual double cooling_time(double rho, double u) const = 0;
};

class CoolingSolver {
 public:
  virtual ~CoolingSolver() = default;
  //! The specific energy after time dt >= 0 that ends at physical density
  //! rho with u (all physical, code units) at redshift z, integrated to the
  //! accuracy of cooling/energy_integrator.hpp and never below the
  //! temperature floor (gas below it is raised to it). `dlnrho_dt` [1 /
  //! code time]: the density's rate of change over the step (comoving runs:
  //! -3 H), along which the rates are evaluated, u having followed it
  //! adiabatically (the SPH step's change, already in u).
  virtual double cooled(double rho, double u, double dt, double z, double dlnrho_dt = 0) const = 0;
  //! The net cooling time u / |du/dt| [code time] (+inf without net change,
  //! and for gas at the floor that would cool).
  virtual double cooling_time(double rho, double u, double z) const = 0;
  //! The net heating rate du/dt (< 0 cools) of gas at physical rho and u at
  //! redshift z [code units] (star formation's multiphase model asks it of
  //! its hot phase).
  virtual double net_heating(double rho, double u, double z) const = 0;
  //! The cooling at redshift z for many particles (one look-up of the rates).
  virtual std::unique_ptr<const CoolingAtRedshift> at(double z) const = 0;
  //! Temperature and ionisation state of gas at rho and u (code units).
  virtual GasState state(double rho, double u, double z) const = 0;
  //! The parameters.
  virtual const CoolingParams& params() const = 0;
};

//! The solver of params.function, for gas of adiabatic index gamma in
//! `units`. Throws InputError naming cooling.function when it is unknown.
std::unique_ptr<CoolingSolver> make_cooling_solver(const CoolingParams& params, double gamma,
                                                   const CodeUnits& units);

}  // namespace virial::cooling
