//! Isochoric cooling of hot primordial gas (docs/physics.md §26-27):
//! uniform periodic boxes at rest at n_H = 1e-3 and 1 cm^-3 from 1e7 K with
//! cooling.function = "primordial" (no UV background, z = 0), against the
//! ODE du/dt = -n_H^2 Lambda(T(u)) / rho of the same rate library
//! (cooling/primordial_rates.hpp) integrated here by classical RK4 in small
//! steps, with E_tot + E_radiated conserved.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cooling/primordial_rates.hpp"
#include "ics/lattice.hpp"
#include "integrate/simulation.hpp"
#include "rk4.hpp"

namespace virial::validation {
namespace {

constexpr double kGamma = 5.0 / 3.0;
constexpr double kMp = 1.67262192e-24, kX = 0.76;
// kpc, solar mass, km/s: time unit 0.978 Gyr.
const UnitSystem kUnits{3.085678e21, 1.989e33, 1e5};
const double kRhoUnit = kUnits.mass_in_g / std::pow(kUnits.length_in_cm, 3);
// 6^3 particles 1 Mpc apart: the lattice's sound crossing of a spacing at
// 1e7 K is 2 Gyr, longer than the runs, so the gas stays at rest.
constexpr double kSpacing = 1000;  // kpc

double du_dt(double n_H, double u) {  // erg g^-1 s^-1, no radiation field
  const cooling::PhotoRates none;
  const cooling::EquilibriumGas g = cooling::equilibrium_at_energy(n_H, u, kGamma, none);
  return -n_H * n_H * cooling::net_cooling_rate(n_H, g.T, 0.0, none, g.state) / (n_H * kMp / kX);
}

TEST(CoolingHotGas, PrimordialHistoryFollowsTheRatesOde) {
  // n_H = 1: outputs every 4.9 Myr to 39 Myr follow the gas from 1e7 K
  // through the cooling peak near 1e5 K to 8800 K (steps of 4.9 Myr, the
  // cooling limit off). n_H = 1e-3 (bremsstrahlung): every 0.98 Gyr to 7.8
  // Gyr, 1e7 to 5.2e6 K. Measured max |u / u_ode - 1| over the 8 outputs:
  // 2.9e-7 (n_H = 1), 1.4e-6 (1e-3); bound 1e-5. One backward-Euler solve
  // per step instead of the sub-steps: 1.0 and 4.1e-3.
  // |E_tot + E_radiated - E_0| / E_0: measured 1e-12, bound 1e-6.
  struct Case {
    double n_H, t_first;  // [cm^-3], first output [code time]
  };
  for (const Case c : {Case{1.0, 5e-3}, Case{1e-3, 1.0}}) {
    integrate::SimulationParams p;
    p.gravity.enabled = false;
    p.hydro.gamma = kGamma;
    p.time.block_steps = false;
    p.time.dt_max = c.t_first;
    p.units = kUnits;
    p.cooling.enabled = true;
    p.cooling.function = "primordial";
    p.cooling.uv_background = false;
    p.cooling.timestep_fraction = 0;
    const auto pos = ics::cubic_lattice<3>(Vec<3>::Zero(), {6, 6, 6}, kSpacing);
    ParticleStore<3> s;
    s.resize(pos.size(), true);
    const double rho = c.n_H * kMp / kX / kRhoUnit;
    // u of 1e7 K in the equilibrium state there (fully ionised: mu = 0.588).
    const cooling::IonisationState hot = cooling::ionisation_equilibrium(c.n_H, 1e7, {});
    const double u_cgs = energy_of_temperature(1e7, kGamma, cooling::mean_molecular_weight(hot));
    for (std::size_t i = 0; i < pos.size(); ++i) {
      s.pos[i] = pos[i];
      s.vel[i].setZero();
      s.mass[i] = rho * std::pow(kSpacing, 3);
      s.id[i] = i + 1;
      s.type[i] = ParticleType::Gas;
      s.u[i] = u_cgs / 1e10;
    }
    integrate::Simulation<3> sim(p, std::move(s), Box<3>::cubic(6 * kSpacing), 0.0);
    sim.start();
    const double n_sph = sim.store().rho[0] * kRhoUnit * kX / kMp;
    const double E0 = sim.conserved().E_tot();
    double worst = 0, worst_energy = 0, u_prev = u_cgs, t_prev = 0;
    for (int k = 1; k <= 8; ++k) {
      const double t = c.t_first * k;
      while (sim.time() < t) sim.step(std::min(sim.timestep(), t - sim.time()));
      u_prev = rk4([&](double u) { return du_dt(n_sph, u); }, u_prev,
                   (t - t_prev) * kUnits.time_in_s(), 20000);
      t_prev = t;
      worst = std::max(worst, std::abs(sim.store().u[0] * 1e10 / u_prev - 1));
      const integrate::Conserved e = sim.conserved();
      worst_energy = std::max(worst_energy, std::abs(e.E_tot() + e.E_radiated - E0) / E0);
    }
    const double T_end = sim.cooling()->state(sim.store().rho[0], sim.store().u[0], 0).temperature;
    std::printf("n_H = %g: T(end) = %.4g K, max |u / u_ode - 1| = %.2e, max |dE / E| = %.2e\n",
                c.n_H, T_end, worst, worst_energy);
    EXPECT_LT(worst, 1e-5) << c.n_H;
    EXPECT_LT(worst_energy, 1e-6) << c.n_H;
  }
}

}  // namespace
}  // namespace virial::validation
