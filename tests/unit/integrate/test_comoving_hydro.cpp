//! Comoving runs where they meet the gas physics (integrate/comoving.cpp,
//! docs/physics.md §22): the equations of state and run combinations a
//! comoving run refuses, the isothermal gas's comoving factors, a static
//! isothermal box that stays static, and GADGET-2's fac_mu in the signal
//! velocity for gamma != 5/3.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "integrate/simulation.hpp"

namespace virial::integrate {
namespace {

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

constexpr int kSide = 7;  // lattice points per side of the unit box (odd: nearest images symmetric)

//! A cubic lattice of gas at rest in the unit periodic box, u = 1, total
//! mass 1e-4 (G = 1): the Jeans length c_s sqrt(pi / (G rho)) = 53 for c_s =
//! 0.3 is far beyond the box, so the lattice is stable.
ParticleStore<3> gas_lattice() {
  ParticleStore<3> s;
  const std::size_t n = kSide * kSide * kSide;
  s.resize(n, true);
  for (std::size_t i = 0; i < n; ++i) {
    const int x = static_cast<int>(i % kSide), y = static_cast<int>(i / kSide % kSide),
              z = static_cast<int>(i / (kSide * kSide));
    s.pos[i] = (Vec<3>(x, y, z) + Vec<3>::Constant(0.5)) / kSide;
    s.vel[i].setZero();
    s.mass[i] = 1e-4 / n;
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Gas;
    s.u[i] = 1.0;
    s.h[i] = 0;
  }
  return s;
}

//! A comoving run (flat LCDM 0.3 / 0.7, H0 = 0.1) starting at a = 0.5.
SimulationParams comoving_params() {
  SimulationParams p;
  p.cosmology.enabled = true;
  p.hubble0 = 0.1;
  p.gravity.softening = 0.02;
  p.gravity.periodic_method = "ewald";
  return p;
}

const double kTau0 = std::log(0.5);

std::string refusal(const SimulationParams& p) {
  try {
    Simulation<3> sim(p, gas_lattice(), Box<3>::cubic(1.0), kTau0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ComovingHydro, SinksAndBarotropicGasAreRefused) {
  SimulationParams p = comoving_params();
  p.sinks.enabled = true;
  p.sinks.accretion_radius = 0.05;
  p.sinks.density_threshold = 1.0;
  const std::string sinks = refusal(p);
  EXPECT_HAS(sinks, "[sinks] enabled = true");
  EXPECT_HAS(sinks, "[cosmology] enabled = true");
  p = comoving_params();
  p.hydro.eos = "barotropic";
  const std::string baro = refusal(p);
  EXPECT_HAS(baro, "hydro.eos = \"barotropic\"");
  EXPECT_HAS(baro, "[cosmology] enabled = true");
  EXPECT_HAS(baro, "\"isothermal\"");
  // Also on a process without gas of its own (its share of a run with gas):
  // every process refuses alike.
  p.hydro.eos = "barotropic";
  ParticleStore<3> dark;
  dark.resize(1, false);
  dark.pos[0] = Vec<3>::Constant(0.5);
  dark.vel[0].setZero();
  dark.mass[0] = 1e-4;
  dark.id[0] = 1;
  dark.type[0] = ParticleType::Collisionless;
  try {
    Simulation<3> sim(p, dark, Box<3>::cubic(1.0), kTau0);
    ADD_FAILURE() << "barotropic accepted without gas";
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()), "hydro.eos = \"barotropic\"");
  }
  for (const char* eos : {"adiabatic", "isothermal"}) {
    p.hydro.eos = eos;
    EXPECT_EQ(refusal(p), "") << eos;
  }
}

TEST(ComovingHydro, IsothermalFactorsAreThoseOfGammaOne) {
  // P_c = c_s^2 rho_c: -grad_x P / rho = -c_s^2 grad_x rho_c / rho_c, the same
  // at every a, so dp/dt = f_sph (hydro kick int dt), u = c_s^2 / (gamma - 1)
  // unscaled, fac_mu = 1 / a. Einstein-de Sitter closed forms: int dt =
  // 2 (a1^1.5 - a0^1.5) / (3 H0), int dt / a^2 = 2 (a0^-0.5 - a1^-0.5) / H0.
  SimulationParams p = comoving_params();
  p.cosmology.omega_m = 1.0;
  p.cosmology.omega_lambda = 0.0;
  p.hydro.eos = "isothermal";
  p.hydro.sound_speed = 0.3;
  const Simulation<3> sim(p, gas_lattice(), Box<3>::cubic(1.0), kTau0);
  const TimeCoordinate& c = sim.coordinate();
  EXPECT_EQ(c.gamma(), 1.0);
  const double a0 = 0.5, a1 = 0.6, H0 = 0.1;
  const StepFactors f = c.factors(std::log(a0), std::log(a1));
  EXPECT_NEAR(f.kick_hydro, 2 * (std::pow(a1, 1.5) - std::pow(a0, 1.5)) / (3 * H0), 1e-12);
  EXPECT_NEAR(f.kick_entropy, 2 * (1 / std::sqrt(a0) - 1 / std::sqrt(a1)) / H0, 1e-12);
  EXPECT_DOUBLE_EQ(c.viscosity_velocity_factor(std::log(a0)), 2.0);
}

TEST(ComovingHydro, SwitchFactorIsTheIntegralOfThePhysicalRates) {
  // The conduction switch's rates of comoving h, u and v_sig are
  // a^((3 gamma - 1) / 2) times the physical ones, so it advances over int dt
  // / a^((3 gamma - 1) / 2). Einstein-de Sitter (dt = da / (H0 a^-1/2)),
  // gamma = 1.4: int dt / a^1.6 = (a1^-0.1 - a0^-0.1) / (-0.1 H0) = 1.93637
  // for a = 0.5 to 0.6, to 1e-12 (the quadrature's error is 1e-14). The
  // drift factor times a0^(1 - 3 (gamma - 1) / 2), the step's start held
  // fixed, gives 1.86765 (-3.5 %, computed by hand). gamma = 5/3: the drift
  // factor bit for bit.
  cosmology::CosmologyParams eds;
  eds.enabled = true;
  eds.omega_m = 1.0;
  eds.omega_lambda = 0.0;
  const double H0 = 0.1, a0 = 0.5, a1 = 0.6;
  const TimeCoordinate c(cosmology::Background(eds, H0), 1.4);
  const double expected = (std::pow(a1, -0.1) - std::pow(a0, -0.1)) / (-0.1 * H0);
  EXPECT_NEAR(c.switch_factor(std::log(a0), std::log(a1)), expected, 1e-12 * expected);
  const TimeCoordinate c53(cosmology::Background(eds, H0), 5.0 / 3.0);
  EXPECT_EQ(c53.switch_factor(std::log(a0), std::log(a1)),
            c53.factors(std::log(a0), std::log(a1)).drift);
}

TEST(ComovingHydro, StaticIsothermalBoxStaysStatic) {
  // A lattice at rest in comoving coordinates is a static solution (no
  // pressure gradient; the Hubble flow does not trigger the viscosity). Over
  // 64 steps in ln a from a = 0.5 to 0.75: max |p| measured 8.1e-10 (bound
  // 1e-8 = 3.3e-8 c_s), max |rho_c / rho_c0 - 1| 1.1e-10 (bound 1e-9), and u
  // the physical c_s^2 / (gamma - 1) = 0.135 to 2.2e-16 (bound 1e-12; with
  // the adiabatic a^(3 (gamma - 1)) scaling of u it would be 0.135 / a^2).
  SimulationParams p = comoving_params();
  p.hydro.eos = "isothermal";
  p.hydro.sound_speed = 0.3;
  // The h iteration to 1e-12: every particle's h alike, so the pair forces
  // cancel to the gravity solver's error (|g| 4e-11 at the start).
  p.hydro.h_tolerance = 1e-12;
  Simulation<3> sim(p, gas_lattice(), Box<3>::cubic(1.0), kTau0);
  sim.start();
  const double rho0 = sim.store().rho[0];
  const double target = std::log(0.75);
  int steps = 0;
  for (bool done = false; !done && steps < 1000; ++steps) done = sim.step_bins(target).synchronised;
  EXPECT_GE(steps, 32);
  const auto& s = sim.store();
  const double u_phys = 0.3 * 0.3 / (p.hydro.gamma - 1);
  double max_p = 0, max_drho = 0, max_du = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    max_p = std::max(max_p, s.vel[i].norm());
    max_drho = std::max(max_drho, std::abs(s.rho[i] / rho0 - 1));
    max_du = std::max(max_du, std::abs(s.u[i] / u_phys - 1));
  }
  std::printf("static box: %d steps, max |p| %.3g, max |drho / rho| %.3g, max |du / u| %.3g\n",
              steps, max_p, max_drho, max_du);
  EXPECT_LT(max_p, 1e-8);
  EXPECT_LT(max_drho, 1e-9);
  EXPECT_LT(max_du, 1e-12);
}

TEST(ComovingSoftening, TheCapKeepsTheSolverAndItsEwaldTable) {
  // gravity.max_physical_softening = 0.005 caps the comoving 0.02 from a =
  // 0.25 on: from a = 0.5 to 0.75 every force computation has a new comoving
  // softening 0.005 / a, set on the one solver, whose Ewald table is made once.
  SimulationParams p = comoving_params();
  p.hydro.eos = "isothermal";
  p.hydro.sound_speed = 0.3;
  p.gravity.max_physical_softening = 0.005;
  Simulation<3> sim(p, gas_lattice(), Box<3>::cubic(1.0), kTau0);
  sim.start();
  const gravity::GravitySolver* solver = sim.gravity();
  EXPECT_DOUBLE_EQ(solver->params().softening, 0.005 / 0.5);
  const double target = std::log(0.75);
  int remade = 0;
  for (bool done = false; !done;) {
    done = sim.step_bins(target).synchronised;
    // A remade solver is a new object at each force computation (the freed
    // address may come back every second time: checked after every step).
    remade += sim.gravity() != solver;
  }
  EXPECT_EQ(remade, 0);
  EXPECT_EQ(sim.gravity(), solver);
  EXPECT_EQ(solver->tables_built(), 1u);
  EXPECT_NEAR(solver->params().softening, 0.005 / 0.75, 1e-12);
}

//! The signal velocity of the lattice's particle 1 moving with p = (p0, 0, 0)
//! at a = 0.5, and the one the hand formula gives with the run's fac_mu.
struct SignalVelocity {
  double measured = 0, expected = 0;
};
SignalVelocity signal_velocity(const std::string& eos, double gamma, double fac_mu) {
  SimulationParams p = comoving_params();
  p.hydro.eos = eos;
  p.hydro.gamma = gamma;
  p.hydro.sound_speed = 0.3;
  ParticleStore<3> ics = gas_lattice();
  const double p0 = 0.5;
  ics.vel[0] = Vec<3>(p0, 0, 0);  // id 1, at (0.5, 0.5, 0.5) / kSide
  Simulation<3> sim(p, ics, Box<3>::cubic(1.0), kTau0);
  sim.start();
  const auto& s = sim.store();
  std::size_t i = 0, j = 0;  // id 1 and its +x neighbour, id 2
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.id[k] == 1) i = k;
    if (s.id[k] == 2) j = k;
  }
  // The neighbour ahead has the most negative approach speed: with the
  // Hubble flow a^2 H dx across the spacing d, w = a^2 H d - p0 (a times the
  // physical approach), and v_sig = c_i + c_j - 3 fac_mu w.
  const double a = 0.5, d = 1.0 / kSide;
  const double H = 0.1 * std::sqrt(0.3 / (a * a * a) + 0.7);
  const double w = a * a * H * d - p0;
  auto c = [&](std::size_t k) {
    return eos == "isothermal" ? 0.3 : std::sqrt(gamma * s.pressure[k] / s.rho[k]);
  };
  return {s.v_sig[i], c(i) + c(j) - 3 * fac_mu * w};
}

TEST(ComovingHydro, SignalVelocityCarriesFacMu) {
  // GADGET-2 (hydra.c): mu = fac_mu w, fac_mu = a^(3 (gamma - 1) / 2) / a, so
  // that w is on the comoving sound speed's scale. At a = 0.5: gamma = 7/5
  // gives 0.5^-0.4 = 1.3195079 and isothermal gas (gamma_c = 1) 1 / a = 2;
  // with fac_mu = 1 v_sig would be short by 3 (fac_mu - 1) |w| = 0.47 and
  // 1.48 (|w| = 0.4927). Measured agreement to round-off; bound 1e-12.
  const SignalVelocity ad = signal_velocity("adiabatic", 1.4, std::pow(0.5, -0.4));
  EXPECT_NEAR(ad.measured, ad.expected, 1e-12 * ad.expected);
  const SignalVelocity iso = signal_velocity("isothermal", 1.4, 2.0);
  EXPECT_NEAR(iso.measured, iso.expected, 1e-12 * iso.expected);
  // gamma = 5/3: fac_mu = 1, the plain formula.
  const SignalVelocity five_thirds = signal_velocity("adiabatic", 5.0 / 3.0, 1.0);
  EXPECT_NEAR(five_thirds.measured, five_thirds.expected, 1e-12 * five_thirds.expected);
}

}  // namespace
}  // namespace virial::integrate
