//! make_cooling_solver and the one solver template over the cooling
//! functions (cooling/cooling_solver.hpp): code units to cgs, the floor, and
//! the sub-cycled update of cooling/energy_integrator.hpp.
#include "cooling/cooling_solver.hpp"

#include <cmath>
#include <limits>

#include "cooling/cooling_function.hpp"
#include "cooling/energy_integrator.hpp"

namespace virial::cooling {
namespace {

template <CoolingFunction F>
class Solver final : public CoolingSolver {
 public:
  Solver(const CoolingParams& p, double gamma, const CodeUnits& units)
      : params_(p), f_(p, gamma), units_(units), gamma_(gamma) {}

  double cooled(double rho, double u, double dt, double z, double dlnrho_dt) const override {
    const double rho_cgs = rho * units_.density_in_g_per_cm3;
    const double to_erg = units_.energy_in_erg_per_g;
    const auto rates = f_.at(z);
    const double u_floor = rates.energy(rho_cgs, params_.temperature_floor);
    const double dt_s = dt * units_.time_in_s;
    if (dlnrho_dt == 0) {
      auto rate = [&](double e) { return rates.net_heating(rho_cgs, e); };
      return integrate_energy(rate, u * to_erg, dt_s, u_floor).u / to_erg;
    }
    // rho(t) = rho_end exp(s (t - dt)) over the step; u follows it
    // adiabatically, (gamma - 1) u s, from its start value, and cools at it.
    const double s = dlnrho_dt / units_.time_in_s;
    const double gm1 = gamma_ - 1;
    auto rate = [&](double t, double e) {
      return rates.net_heating(rho_cgs * std::exp(s * (t - dt_s)), e) + gm1 * s * e;
    };
    const double u_start = u * to_erg * std::exp(-gm1 * s * dt_s);
    return integrate_energy(rate, u_start, dt_s, u_floor).u / to_erg;
  }

  double cooling_time(double rho, double u, double z) const override {
    const double rho_cgs = rho * units_.density_in_g_per_cm3;
    const double e = u * units_.energy_in_erg_per_g;
    const auto rates = f_.at(z);
    const double rate = rates.net_heating(rho_cgs, e);
    const bool held = rate < 0 && e <= rates.energy(rho_cgs, params_.temperature_floor);
    if (rate == 0 || held) return std::numeric_limits<double>::infinity();
    return e / std::abs(rate) / units_.time_in_s;
  }

  double net_heating(double rho, double u, double z) const override {
    const double rate =
        f_.at(z).net_heating(rho * units_.density_in_g_per_cm3, u * units_.energy_in_erg_per_g);
    return rate * units_.time_in_s / units_.energy_in_erg_per_g;
  }

  GasState state(double rho, double u, double z) const override {
    return f_.at(z).state(rho * units_.density_in_g_per_cm3, u * units_.energy_in_erg_per_g);
  }

  const CoolingParams& params() const override { return params_; }

 private:
  CoolingParams params_;
  F f_;
  CodeUnits units_;
  double gamma_;
};

}  // namespace

std::unique_ptr<CoolingSolver> make_cooling_solver(const CoolingParams& params, double gamma,
                                                   const CodeUnits& units) {
  CoolingParams p = params;
  p.enabled = true;  // the function's own rules
  p.validate();
  return CoolingFunctions::select(
      params.function, "cooling.function",
      [&]<class F>(std::type_identity<F>) -> std::unique_ptr<CoolingSolver> {
        return std::make_unique<Solver<F>>(params, gamma, units);
      });
}

}  // namespace virial::cooling
