//! Divergence cleaning (docs/physics.md §30.4; Tricco & Price 2012, J.
//! Comput. Phys. 231, 7214, the divergence advection test of
//! Dedner et al. 2002): a blob of B_x with div B != 0,
//!   B_x = [(r / r0)^8 - 2 (r / r0)^4 + 1] / sqrt(4 pi) for r < r0 = 1 / sqrt(8),
//! advected by v = (1, 1) through a periodic 2D box [-0.5, 1.5]^2 at rho = 1,
//! P = 6, gamma = 5/3. Without cleaning the divergence travels with the flow
//! and stays; the hyperbolic-parabolic cleaning carries it off in waves at
//! c_h and damps it. Measured: the mean and the largest h |div B| / |B|_max
//! at t = 0.1, with and without cleaning.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "hydro_schemes.hpp"
#include "ics/initial_conditions.hpp"
#include "ics/lattice.hpp"
#include "integrate/simulation.hpp"

namespace virial::validation {
namespace {

struct DivergenceError {
  double mean = 0;     //!< mean over particles of h |div B| / B0
  double largest = 0;  //!< largest h |div B| / B0
  double e_mag = 0;    //!< E_mag(t) / E_mag(0)
};

constexpr double kB0 = 1 / 1.7724538509055159;  // 1 / sqrt(pi): B_x at r = 0 is 1 / sqrt(4 pi)

ics::InitialConditions<2> blob(int side) {
  constexpr double kL = 2.0, kRho = 1.0, kP = 6.0, kGamma = 5.0 / 3.0;
  const double r0 = 1 / std::sqrt(8.0);
  ics::InitialConditions<2> ic;
  ic.box = Box<2>{true, Vec<2>(kL, kL)};
  ic.gamma = kGamma;
  const auto pos = ics::cubic_lattice<2>(Vec<2>::Zero(), {side, side}, kL / side);
  ic.store = ics::make_gas_store<2>(pos.size());
  auto& s = ic.store;
  s.hold(FieldGroup::Magnetic);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.pos[i] = pos[i];
    const Vec<2> centre(1.0, 1.0);  // (0.5, 0.5) of [-0.5, 1.5]^2, shifted to [0, 2)
    const double r = (pos[i] - centre).norm() / r0;
    s.b_field[i] = Vec3(r < 1 ? 0.5 * kB0 * (std::pow(r, 8) - 2 * std::pow(r, 4) + 1) : 0, 0, 0);
    s.vel[i] = Vec<2>(1, 1);
    s.mass[i] = kRho * kL * kL / static_cast<double>(pos.size());
    s.rho[i] = kRho;
    s.u[i] = kP / ((kGamma - 1) * kRho);
  }
  ics::finish_gas_fields(s, kGamma, sph::default_n_ngb(2));
  return ic;
}

DivergenceError run_blob(int side, double cleaning_speed) {
  const auto ic = blob(side);
  integrate::SimulationParams p = magnetic_params(2, ic.gamma);
  p.mhd.cleaning_speed = cleaning_speed;
  integrate::Simulation<2> sim(p, ic.store, ic.box, 0.0);
  sim.start();
  const double e0 = sim.conserved().E_mag;
  constexpr double kEnd = 0.1;
  while (sim.time() < kEnd) sim.step(std::min(sim.timestep(), kEnd - sim.time()));
  DivergenceError e;
  const auto& s = sim.store();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.h[i] * std::abs(s.div_b[i]) / (0.5 * kB0);
    e.mean += x;
    e.largest = std::max(e.largest, x);
  }
  e.mean /= static_cast<double>(s.size());
  e.e_mag = sim.conserved().E_mag / e0;
  std::printf(
      "divergence blob %d^2, cleaning_speed %g: <h |div B| / B0> = %.3e, max %.3e, "
      "E_mag(0.1) / E_mag(0) = %.4f\n",
      side, cleaning_speed, e.mean, e.largest, e.e_mag);
  std::fflush(stdout);
  return e;
}

// 64^2 particles, t = 0.1, the default scheme. Measured without cleaning
// (cleaning_speed = 0): largest h |div B| / B0 = 0.755, mean 3.11e-2,
// E_mag kept to 0.9938; with the defaults: largest 0.163 (0.216 of it), mean
// 2.17e-2, and E_mag falls to 0.696 (the blob's field is all divergence:
// cleaning removes it). Bounds: largest below 0.35 of the uncleaned one
// and below 0.25; the uncleaned largest above 0.6 (the blob keeps its
// divergence), its E_mag above 0.98; the cleaned E_mag below 0.9.
TEST(DivergenceCleaning, CarriesTheDivergenceOffTheBlob) {
  const DivergenceError none = run_blob(64, 0.0);
  const DivergenceError clean = run_blob(64, 1.0);
  EXPECT_LT(clean.largest, 0.35 * none.largest);
  EXPECT_LT(clean.largest, 0.25);
  EXPECT_LT(clean.mean, none.mean);
  EXPECT_GT(none.largest, 0.6);
  EXPECT_GT(none.e_mag, 0.98);
  EXPECT_LT(clean.e_mag, 0.9);
}

}  // namespace
}  // namespace virial::validation
