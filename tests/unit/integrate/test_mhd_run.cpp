// A run with [mhd] (integrate/mhd_hooks.cpp): what it refuses, the field
// group it holds, E_mag in code and in Gaussian units, and a uniform field
// that stays uniform.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "cold_ball.hpp"
#include "core/errors.hpp"
#include "integrate/simulation.hpp"

namespace virial::integrate {
namespace {

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

constexpr int kSide = 8;

//! A lattice of gas at rest in the periodic unit box of Dim dimensions,
//! rho = 1, u = 1, with a uniform field b (none: no field group).
template <int Dim>
ParticleStore<Dim> gas_lattice(const Vec3* b) {
  ParticleStore<Dim> s;
  std::size_t n = 1;
  for (int d = 0; d < Dim; ++d) n *= kSide;
  s.resize(n, true);
  if (b) s.hold(FieldGroup::Magnetic);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t r = i;
    for (int d = 0; d < Dim; ++d) {
      s.pos[i][d] = (static_cast<double>(r % kSide) + 0.5) / kSide;
      r /= kSide;
    }
    s.vel[i].setZero();
    s.mass[i] = 1.0 / static_cast<double>(n);
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Gas;
    s.u[i] = 1.0;
    if (b) s.b_field[i] = *b;
  }
  return s;
}

SimulationParams mhd_params() {
  SimulationParams p;
  p.gravity.enabled = false;
  p.mhd.enabled = true;
  return p;
}

template <int Dim>
std::string refusal(const SimulationParams& p, const ParticleStore<Dim>& s) {
  try {
    Simulation<Dim> sim(p, s, Box<Dim>::cubic(1.0), 0.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MhdRun, RefusesWhatItCannotEvolve) {
  const Vec3 b(0.1, 0, 0);
  // Comoving coordinates: not in the equations.
  SimulationParams p = mhd_params();
  p.cosmology.enabled = true;
  p.hubble0 = 0.1;
  p.gravity.enabled = true;
  p.gravity.softening = 0.02;
  EXPECT_HAS(refusal(p, gas_lattice<3>(&b)), "cosmology.enabled = true is not supported");
  // No hydro to carry it.
  p = mhd_params();
  p.hydro.enabled = false;
  p.gravity.enabled = true;
  p.gravity.softening = 0.02;
  EXPECT_HAS(refusal(p, gas_lattice<3>(&b)), "needs hydro.enabled = true");
  // A field in the ICs of a run without [mhd] is not dropped silently.
  p = mhd_params();
  p.mhd.enabled = false;
  EXPECT_HAS(refusal(p, gas_lattice<3>(&b)), "mhd.enabled = false");
  const Vec3 zero = Vec3::Zero();
  EXPECT_EQ(refusal(p, gas_lattice<3>(&zero)), "");
  // A bad key is named.
  p = mhd_params();
  p.mhd.resistivity = -1;
  EXPECT_HAS(refusal(p, gas_lattice<3>(&b)), "resistivity");
}

// E_mag = sum m |B|^2 / (2 mu_0 rho) = |B|^2 / (2 mu_0) in the unit box at
// rho = 1 (to the SPH density's lattice error, measured 2e-4 of it): mu_0 =
// 1 in code units, 4 pi with physical units (Gauss). E_tot holds it.
TEST(MhdRun, MagneticEnergyInCodeAndGaussianUnits) {
  const Vec<3> b(0.3, 0.4, 0);  // |B|^2 = 0.25
  SimulationParams p = mhd_params();
  Simulation<3> code(p, gas_lattice<3>(&b), Box<3>::cubic(1.0), 0.0);
  code.start();
  const Conserved c = code.conserved();
  EXPECT_NEAR(c.E_mag, 0.125, 1e-3 * 0.125);
  EXPECT_DOUBLE_EQ(c.E_tot(), c.E_kin + c.E_int + c.E_pot + c.E_mag);
  p.units = UnitSystem{3.086e18, 1.989e33, 1e5};
  Simulation<3> gauss(p, gas_lattice<3>(&b), Box<3>::cubic(1.0), 0.0);
  gauss.start();
  EXPECT_NEAR(gauss.conserved().E_mag, 0.25 / (8 * std::numbers::pi),
              1e-3 * 0.25 / (8 * std::numbers::pi));
}

// A run whose ICs carry no field holds the group, with B = 0; a uniform
// field on a lattice exerts no force and does not change (measured: B and v
// to 1e-15 after 10 steps; bound 1e-12).
TEST(MhdRun, AUniformFieldStaysUniform) {
  Simulation<2> none(mhd_params(), gas_lattice<2>(nullptr), Box<2>::cubic(1.0), 0.0);
  EXPECT_TRUE(none.store().holds(FieldGroup::Magnetic));
  EXPECT_EQ(none.store().b_field.size(), none.store().size());
  const Vec3 b(0.5, -0.2, 0);
  Simulation<2> sim(mhd_params(), gas_lattice<2>(&b), Box<2>::cubic(1.0), 0.0);
  sim.start();
  for (int k = 0; k < 10; ++k) sim.step(sim.timestep());
  double worst_b = 0, worst_v = 0;
  for (std::size_t i = 0; i < sim.store().size(); ++i) {
    worst_b = std::max(worst_b, (sim.store().b_field[i] - b).norm());
    worst_v = std::max(worst_v, sim.store().vel[i].norm());
  }
  EXPECT_LT(worst_b, 1e-12);
  EXPECT_LT(worst_v, 1e-12);
}

// 1D and 2D runs (1.5D / 2.5D MHD) hold the velocities out of their plane
// beside the three components of B; a uniform field with components out of
// the line exerts no force there either (measured 1e-16 after 10 steps;
// bound 1e-12), and a 3D run holds none.
TEST(MhdRun, OneAndTwoDimensionsEvolveTheComponentsOutOfThePlane) {
  const Vec3 b(0.5, -0.2, 0.3);
  Simulation<1> line(mhd_params(), gas_lattice<1>(&b), Box<1>::cubic(1.0), 0.0);
  EXPECT_TRUE(line.store().holds(FieldGroup::OutOfPlane));
  EXPECT_EQ(line.store().vel_out.size(), line.store().size());
  line.start();
  for (int k = 0; k < 10; ++k) line.step(line.timestep());
  double worst_b = 0, worst_v = 0;
  for (std::size_t i = 0; i < line.store().size(); ++i) {
    worst_b = std::max(worst_b, (line.store().b_field[i] - b).norm());
    worst_v = std::max(worst_v, line.store().vel_out[i].norm() + line.store().vel[i].norm());
  }
  EXPECT_LT(worst_b, 1e-12);
  EXPECT_LT(worst_v, 1e-12);
  Simulation<2> plane(mhd_params(), gas_lattice<2>(&b), Box<2>::cubic(1.0), 0.0);
  EXPECT_TRUE(plane.store().holds(FieldGroup::OutOfPlane));
  Simulation<3> space(mhd_params(), gas_lattice<3>(&b), Box<3>::cubic(1.0), 0.0);
  EXPECT_FALSE(space.store().holds(FieldGroup::OutOfPlane));
  EXPECT_TRUE(space.store().vel_out.empty());
}

// The Courant step takes the fast magnetosonic speed for the sound speed:
// c^2 = gamma (gamma - 1) u = 10/9, v_A^2 = |B|^2 / rho = 0.29, so the step
// is c / sqrt(c^2 + v_A^2) = 0.8906 of the field-free one: measured 9.4e-7
// off (v_A from the SPH density, 1 to 2e-6); bound 1e-5.
TEST(MhdRun, TheCourantStepTakesTheFastSpeed) {
  const Vec3 b(0.5, -0.2, 0);
  Simulation<2> sim(mhd_params(), gas_lattice<2>(&b), Box<2>::cubic(1.0), 0.0);
  sim.start();
  SimulationParams p = mhd_params();
  p.mhd.enabled = false;
  Simulation<2> plain(p, gas_lattice<2>(nullptr), Box<2>::cubic(1.0), 0.0);
  plain.start();
  const double c2 = 10.0 / 9.0;
  EXPECT_NEAR(sim.timestep() / plain.timestep(), std::sqrt(c2 / (c2 + 0.29)), 1e-5);
}

// Sinks in a magnetised collapse: the cold lattice ball (tests/support)
// threaded by a weak uniform B_z (beta ~ 100) forms sinks, which take the
// accreted particles' field with them (docs/physics.md §30.5): every step's
// E_mag is the sum over the gas left, the field group follows the store, and
// the run goes on. Measured: 2 sinks at the creation step, E_mag from
// 4.56e-5 to 3.41e-5 across it (the accreted particles' share).
TEST(MhdRun, SinksFormInAMagnetisedCollapse) {
  SimulationParams p;
  p.hydro.eos = "isothermal";
  p.hydro.sound_speed = 0.03;
  p.gravity.softening = 0.02;
  p.sinks.enabled = true;
  p.sinks.density_threshold = 0.3;
  p.sinks.accretion_radius = 0.3;
  p.mhd.enabled = true;
  ParticleStore<3> ics = test_support::cold_lattice_ball(0);
  ics.hold(FieldGroup::Magnetic);
  for (auto& b : ics.b_field) b = Vec3(0, 0, 0.003);  // P = rho c^2 ~ 2e-4: beta ~ 50
  Simulation<3> sim(p, std::move(ics), Box<3>::open(), 0.0);
  sim.start();
  auto gas_energy = [&] {
    const auto& s = sim.store();
    double e = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.type[i] == ParticleType::Gas)
        e += 0.5 * s.mass[i] * s.b_field[i].squaredNorm() / s.rho[i];
    return e;
  };
  double before = 0;
  for (int k = 0; k < 200 && sim.sinks_formed() == 0; ++k) {
    before = sim.conserved().E_mag;
    sim.step(sim.timestep());
  }
  ASSERT_GE(sim.sinks_formed(), 1u);
  std::printf("sinks %llu; E_mag %.6e before the step, %.6e after\n",
              static_cast<unsigned long long>(sim.sinks_formed()), before, sim.conserved().E_mag);
  EXPECT_EQ(sim.store().b_field.size(), sim.store().size());
  EXPECT_DOUBLE_EQ(sim.conserved().E_mag, gas_energy());
  EXPECT_LT(sim.conserved().E_mag, before);  // the accreted particles' field went with them
  for (int k = 0; k < 5; ++k) sim.step(sim.timestep());
  EXPECT_TRUE(std::isfinite(sim.conserved().E_tot()));
  EXPECT_DOUBLE_EQ(sim.conserved().E_mag, gas_energy());
}

}  // namespace
}  // namespace virial::integrate
