//! Isochoric cooling and heating (docs/physics.md §26-27): uniform periodic
//! boxes of warm atomic gas at rest, n_H = 0.1, 1, 10 and 100 cm^-3 from
//! 5000 K, with the Koyama & Inutsuka function. The static lattice keeps its
//! density, so each particle's temperature follows dT/dt of its own density
//! alone: the test integrates that ODE itself (RK4 in small steps, with the
//! rates written out here again from Vazquez-Semadeni et al. 2007, eq. 4),
//! and checks the run's history against it, the end against the equilibrium
//! temperature n_H Lambda/Gamma(T_eq) = 1, and E_tot + E_radiated.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "ics/lattice.hpp"
#include "integrate/simulation.hpp"
#include "rk4.hpp"

namespace virial::validation {
namespace {

constexpr double kGamma = 5.0 / 3.0;
constexpr double kMp = 1.67262192e-24, kKb = 1.380649e-16, kX = 0.76;
const double kMu = 1.0 / (kX + (1 - kX) / 4);  // neutral atoms
// pc, solar mass, km/s: time unit 0.978 Myr.
const UnitSystem kUnits{3.085678e18, 1.989e33, 1e5};
const double kRhoUnit = kUnits.mass_in_g / std::pow(kUnits.length_in_cm, 3);
const double kEnergyUnit = 1e10;

double lambda_over_gamma(double T) {  // cm^3
  return 1e7 * std::exp(-1.184e5 / (T + 1000)) + 1.4e-2 * std::sqrt(T) * std::exp(-92 / T);
}
//! dT/dt [K/s] of gas with n_H [cm^-3] at T [K]: rho du/dt = n_H Gamma (1 - n_H Lambda/Gamma).
double dT_dt(double n_H, double T) {
  const double rho = n_H * kMp / kX;
  const double du_dt = n_H * 2e-26 * (1 - n_H * lambda_over_gamma(T)) / rho;
  return (kGamma - 1) * kMu * kMp / kKb * du_dt;
}
double equilibrium_temperature(double n_H) {  // n_H Lambda/Gamma increases with T
  double lo = 5, hi = 1e5;
  for (int k = 0; k < 200; ++k) {
    const double mid = std::sqrt(lo * hi);
    (n_H * lambda_over_gamma(mid) > 1 ? hi : lo) = mid;
  }
  return std::sqrt(lo * hi);
}
double energy_of(double T) {
  return kKb * T / ((kGamma - 1) * kMu * kMp) / kEnergyUnit;
}

//! 6^3 gas particles kSpacing apart, at n_H and 5000 K, at rest. A lattice
//! is an unstable equilibrium of SPH: its round-off grows on the sound
//! crossing time of a spacing, which this one (1 kpc at 7 km/s: 140 Myr)
//! makes longer than the runs, so that the gas stays at rest and isochoric.
constexpr double kSpacing = 1000;  // pc
ParticleStore<3> box_of(double n_H) {
  const auto pos = ics::cubic_lattice<3>(Vec<3>::Zero(), {6, 6, 6}, kSpacing);
  ParticleStore<3> s;
  s.resize(pos.size(), true);
  const double rho = n_H * kMp / kX / kRhoUnit;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    s.pos[i] = pos[i];
    s.vel[i].setZero();
    s.mass[i] = rho * kSpacing * kSpacing * kSpacing;
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Gas;
    s.u[i] = energy_of(5000);
  }
  return s;
}

integrate::SimulationParams cooling_params(bool block_steps, double timestep_fraction) {
  integrate::SimulationParams p;
  p.gravity.enabled = false;
  p.hydro.gamma = kGamma;
  p.time.block_steps = block_steps;
  p.units = kUnits;
  p.cooling.enabled = true;
  p.cooling.function = "koyama-inutsuka";
  p.cooling.timestep_fraction = timestep_fraction;
  return p;
}

//! Temperature of particle 0 and the box's relative energy error.
struct Sample {
  double T, energy_error;
};

//! Runs the box to each time of `times` [code units], calling `at` there.
void run_box(integrate::Simulation<3>& sim, const std::vector<double>& times,
             const std::function<void(double, const Sample&)>& at) {
  sim.start();
  const double E0 = sim.conserved().E_tot();
  for (const double t : times) {
    if (sim.block_steps()) {
      while (!sim.step_bins(t).synchronised) {
      }
    } else {
      while (sim.time() < t) sim.step(std::min(sim.timestep(), t - sim.time()));
    }
    const integrate::Conserved c = sim.conserved();
    const double u = sim.store().u[0];
    const double T = (kGamma - 1) * kMu * kMp * u * kEnergyUnit / kKb;
    at(t, {T, std::abs(c.E_tot() + c.E_radiated - E0) / E0});
  }
}

TEST(CoolingBoxes, TemperatureHistoryFollowsTheRatesOdeInStepsOfSeveralCoolingTimes) {
  // Global steps of at most 2 time units (2 Myr) with the cooling limit off,
  // from outputs at 0.1 .. 12.8 Myr: at n_H = 100 (initial cooling time 18
  // kyr) the first step is 5 cooling times and later ones hundreds.
  // Measured max |T / T_ode - 1| over the 8 outputs: 7.9e-8 (n_H = 0.1),
  // 2.1e-8 (1), 5.9e-8 (10), 4.5e-8 (100); bound 1e-5. One backward-Euler
  // solve per step instead of the sub-steps: 2.2e-2, 1.8e-4, 1.4, 6.2; the
  // rates' 1.184e5 changed to 1.18e5: 3.8e-3 at n_H = 0.1.
  // |E_tot + E_radiated - E_0| / E_0 measured below 6e-15 (bound 1e-6);
  // E_radiated of the wrong sign: 5e-3 .. 2.
  for (const double n_H : {0.1, 1.0, 10.0, 100.0}) {
    integrate::SimulationParams p = cooling_params(false, 0.0);
    p.time.dt_max = 2.0;
    integrate::Simulation<3> sim(p, box_of(n_H), Box<3>::cubic(6 * kSpacing), 0.0);
    double worst = 0, worst_energy = 0;
    double n_sph = 0;  // the SPH density's n_H (the lattice sum, within 1e-3 of n_H)
    std::vector<double> times;
    for (int k = 1; k <= 8; ++k) times.push_back(0.05 * std::pow(2.0, k));  // 0.1 .. 12.8 Myr
    run_box(sim, times, [&](double t, const Sample& s) {
      if (n_sph == 0) n_sph = sim.store().rho[0] * kRhoUnit * kX / kMp;
      const double t_s = t * kUnits.time_in_s();
      const double T_ode = rk4([&](double T) { return dT_dt(n_sph, T); }, 5000, t_s, 200000);
      worst = std::max(worst, std::abs(s.T / T_ode - 1));
      worst_energy = std::max(worst_energy, s.energy_error);
    });
    std::printf("n_H = %g: max |T / T_ode - 1| = %.2e, max |dE / E| = %.2e\n", n_H, worst,
                worst_energy);
    EXPECT_LT(worst, 1e-5) << n_H;
    EXPECT_LT(worst_energy, 1e-6) << n_H;
  }
}

TEST(CoolingBoxes, TimeBinsReachTheEquilibriumTemperatures) {
  // Time bins with the default cooling limit (steps at most 0.1 of the net
  // cooling time) to 200 Myr, many relaxation times at every density:
  // T_eq = 7489.3, 4987.7, 160.00, 41.716 K for the SPH density's n_H (from
  // n_H Lambda/Gamma(T_eq) = 1 by bisection; 7491.7, 5006.3, 160.53, 41.770 K
  // at the nominal n_H). Measured max |T / T_eq - 1|: 7.3e-8; bound 1e-5
  // (1.18e5 for the rates' 1.184e5: 3.8e-3). E_tot + E_radiated: measured
  // 1.3e-12, bound 1e-6.
  for (const double n_H : {0.1, 1.0, 10.0, 100.0}) {
    integrate::SimulationParams p = cooling_params(true, 0.1);
    p.time.dt_max = 5.0;
    integrate::Simulation<3> sim(p, box_of(n_H), Box<3>::cubic(6 * kSpacing), 0.0);
    double T_end = 0, energy = 0;
    run_box(sim, {50.0, 100.0, 200.0}, [&](double, const Sample& s) {
      T_end = s.T;
      energy = std::max(energy, s.energy_error);
    });
    const double n_sph = sim.store().rho[0] * kRhoUnit * kX / kMp;
    const double T_eq = equilibrium_temperature(n_sph);
    std::printf("n_H = %g: T = %.8g K, T_eq = %.8g K, |T / T_eq - 1| = %.2e, |dE / E| = %.2e\n",
                n_H, T_end, T_eq, std::abs(T_end / T_eq - 1), energy);
    EXPECT_NEAR(T_end / T_eq, 1.0, 1e-5) << n_H;
    EXPECT_LT(energy, 1e-6) << n_H;
  }
}

TEST(CoolingBoxes, TheCoolingLimitBoundsTheSteps) {
  // n_H = 100 from 5000 K: the net cooling time is 18 kyr (0.018 time
  // units), far below the Courant step of 5000 K gas 1 kpc apart (23 time
  // units). The global step is timestep_fraction times it, and the time
  // bins' first step at most that (a power-of-two fraction of the 10 time
  // units to the target). Without the limit in Simulation::timestep: 12495
  // times longer; without it in assign_steps: the whole 10 time units.
  for (const bool bins : {false, true}) {
    integrate::Simulation<3> sim(cooling_params(bins, 0.1), box_of(100),
                                 Box<3>::cubic(6 * kSpacing), 0.0);
    sim.start();
    const double rho = sim.store().rho[0], u = sim.store().u[0];
    const double t_cool = sim.cooling()->cooling_time(rho, u, 0);
    EXPECT_NEAR(t_cool * kUnits.time_in_s() / 3.15576e10, 18.0, 1.0);  // kyr
    if (!bins) {
      EXPECT_NEAR(sim.timestep() / (0.1 * t_cool), 1.0, 1e-12);
    } else {
      const integrate::BinStep r = sim.step_bins(10.0);
      EXPECT_LE(r.dt, 0.1 * t_cool);
      EXPECT_GT(r.dt, 0.05 * t_cool);
    }
  }
}

}  // namespace
}  // namespace virial::validation
