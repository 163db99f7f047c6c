//! make_cooling_solver and the one solver template over the cooling
//! functions (cooling/cooling_solver.hpp): code units to cgs, the floor, and
//! the sub-cycled update of cooling/energy_integrator.hpp.
#include "cooling/cooling_solver.hpp"

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "cooling/cooling_function.hpp"
#include "cooling/energy_integrator.hpp"
#include "core/primordial_gas.hpp"

namespace virial::cooling {
namespace {

template <CoolingFunction F>
class Solver final : public CoolingSolver {
  //! The rates of F at one redshift (a copy per particle update: the direct
  //! evaluation keeps its warm start there).
  using Rates = std::remove_cvref_t<decltype(std::declval<const F&>().at(0.0))>;

 public:
  Solver(const CoolingParams& p, double gamma, const CodeUnits& units)
      : params_(p),
        f_(p, gamma),
        units_(units),
        gamma_(gamma),
        floor_bound_(energy_of_temperature(p.temperature_floor, gamma,
                                           mean_molecular_weight(Ionisation::FullyIonised)) *
                     (1 + 1e-9)) {}

  double cooled(double rho, double u, double dt, double z, double dlnrho_dt) const override {
    return cooled_with(f_.at(z), rho, u, dt, dlnrho_dt);
  }

  double cooling_time(double rho, double u, double z) const override {
    return cooling_time_with(f_.at(z), rho, u);
  }

  double net_heating(double rho, double u, double z) const override {
    const double rate =
        f_.at(z).net_heating(rho * units_.density_in_g_per_cm3, u * units_.energy_in_erg_per_g);
    return rate * units_.time_in_s / units_.energy_in_erg_per_g;
  }

  GasState state(double rho, double u, double z) const override {
    return f_.at(z).state(rho * units_.density_in_g_per_cm3, u * units_.energy_in_erg_per_g);
  }

  std::unique_ptr<const CoolingAtRedshift> at(double z) const override {
    return std::make_unique<const AtRedshift>(*this, f_.at(z));
  }

  const CoolingParams& params() const override { return params_; }

 private:
  class AtRedshift final : public CoolingAtRedshift {
   public:
    AtRedshift(const Solver& solver, Rates rates) : solver_(solver), rates_(std::move(rates)) {}
    double cooled(double rho, double u, double dt, double dlnrho_dt) const override {
      return solver_.cooled_with(Rates(rates_), rho, u, dt, dlnrho_dt);
    }
    double cooling_time(double rho, double u) const override {
      return solver_.cooling_time_with(Rates(rates_), rho, u);
    }

   private:
    const Solver& solver_;
    Rates rates_;
  };

  //! The floor's energy at rho_cgs: the equilibrium at the floor temperature
  //! is solved only for gas that comes within floor_bound_ of it.
  auto floor_at(const Rates& rates, double rho_cgs) const {
    return BoundedFloor(floor_bound_, [&rates, rho_cgs, this] {
      return rates.energy(rho_cgs, params_.temperature_floor);
    });
  }

  double cooled_with(const Rates& rates, double rho, double u, double dt, double dlnrho_dt) const {
    const double rho_cgs = rho * units_.density_in_g_per_cm3;
    const double to_erg = units_.energy_in_erg_per_g;
    const auto floor = floor_at(rates, rho_cgs);
    const double dt_s = dt * units_.time_in_s;
    if (dlnrho_dt == 0) {
      auto rate = [&](double e) { return rates.net_heating(rho_cgs, e); };
      return integrate_energy_above(rate, u * to_erg, dt_s, floor).u / to_erg;
    }
    // rho(t) = rho_end exp(s (t - dt)) over the step; u follows it
    // adiabatically, (gamma - 1) u s, from its start value, and cools at it.
    const double s = dlnrho_dt / units_.time_in_s;
    const double gm1 = gamma_ - 1;
    auto rate = [&](double t, double e) {
      return rates.net_heating(rho_cgs * std::exp(s * (t - dt_s)), e) + gm1 * s * e;
    };
    const double u_start = u * to_erg * std::exp(-gm1 * s * dt_s);
    return integrate_energy_above(rate, u_start, dt_s, floor).u / to_erg;
  }

  double cooling_time_with(const Rates& rates, double rho, double u) const {
    const double rho_cgs = rho * units_.density_in_g_per_cm3;
    const double e = u * units_.energy_in_erg_per_g;
    const double rate = rates.net_heating(rho_cgs, e);
    const bool held = rate < 0 && floor_at(rates, rho_cgs).holds(e);
    if (rate == 0 || held) return std::numeric_limits<double>::infinity();
    return e / std::abs(rate) / units_.time_in_s;
  }

  CoolingParams params_;
  F f_;
  CodeUnits units_;
  double gamma_;
  //! Above this energy [erg/g] no gas is at the floor: that of the floor
  //! temperature at the smallest mean molecular weight (fully ionised), with
  //! a margin for the round-off of mu.
  double floor_bound_;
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
