//! Gresho-Chan vortex (ics/gresho.hpp; Liska & Wendroff 2003, P0 = 5): a
//! stationary 2D vortex, run to t = 1 and compared with its exact v_phi(r).
//! The measure (docs/validation.md "Classic and modern SPH"): L1(v_phi) over
//! 25 radial bins of width 0.02 out to r = 0.5, the mean over bins of
//! |<v_phi> - <v_phi,exact(r_i)>| (means over the bin's particles), as Springel
//! (2010, MNRAS 401, 791) bins it; the mean over particles, which also counts the
//! particle noise, is printed beside it.
//! CTest runs 64^2 (the modern scheme against a bound, the classic one shown
//! to fail it); the goals at 128^2 run with
//!   build/tests/validate_gresho --gtest_also_run_disabled_tests --gtest_filter='*Goals*'
//! (scripts/validate-shear-flows).
#include "ics/gresho.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "hydro_schemes.hpp"
#include "integrate/simulation.hpp"

namespace virial::validation {
namespace {

struct VortexError {
  double l1 = 0;            //!< binned L1(v_phi)
  double l1_particles = 0;  //!< mean over particles of |v_phi - v_phi,exact(r)|
  double rms_vr = 0;        //!< rms radial velocity
  double seconds = 0;       //!< wall time of the run
};

VortexError measure(const ParticleStore<2>& s) {
  VortexError e;
  constexpr int kBins = 25;
  constexpr double kWidth = 0.02;
  double v_sum[kBins] = {}, exact_sum[kBins] = {}, count[kBins] = {};
  for (std::size_t i = 0; i < s.size(); ++i) {
    Vec<2> d = s.pos[i] - Vec<2>(0.5, 0.5);
    for (int k = 0; k < 2; ++k) d[k] -= std::round(d[k]);  // minimum image in the unit box
    const double r = d.norm();
    if (r == 0) continue;
    const double v_phi = (d[0] * s.vel[i][1] - d[1] * s.vel[i][0]) / r;
    const double v_r = (d[0] * s.vel[i][0] + d[1] * s.vel[i][1]) / r;
    const double exact = ics::gresho_v_phi(r);
    e.l1_particles += std::abs(v_phi - exact);
    e.rms_vr += v_r * v_r;
    const int b = static_cast<int>(r / kWidth);
    if (b < kBins) {
      v_sum[b] += v_phi;
      exact_sum[b] += exact;
      count[b] += 1;
    }
  }
  e.l1_particles /= static_cast<double>(s.size());
  e.rms_vr = std::sqrt(e.rms_vr / static_cast<double>(s.size()));
  int bins = 0;
  for (int b = 0; b < kBins; ++b) {
    if (count[b] == 0) continue;
    e.l1 += std::abs(v_sum[b] - exact_sum[b]) / count[b];
    ++bins;
  }
  e.l1 /= bins;
  return e;
}

//! The vortex on a side^2 lattice run to t = 1 with [hydro] `hydro`.
VortexError run_vortex(int side, const sph::HydroParams& hydro, const char* scheme) {
  ics::GreshoOptions o;
  o.n = static_cast<std::size_t>(side) * side;
  const auto ic = ics::gresho(o);
  integrate::SimulationParams p;
  p.gravity.enabled = false;
  p.hydro = hydro;
  p.hydro.gamma = ic.gamma;
  const auto start = std::chrono::steady_clock::now();
  integrate::Simulation<2> sim(p, ic.store, ic.box, 0.0);
  sim.start();
  constexpr double kEnd = 1.0;
  while (sim.time() < kEnd) sim.step(std::min(sim.timestep(), kEnd - sim.time()));
  VortexError e = measure(sim.store());
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "gresho %d^2, %s: L1(v_phi) = %.4f binned, %.4f per particle; rms v_r = %.4f; %.1f s\n", side,
      scheme, e.l1, e.l1_particles, e.rms_vr, e.seconds);
  std::fflush(stdout);
  return e;
}

// Modern (quintic spline, 50 neighbours) at 64^2: measured 0.0462 (binned;
// 0.053 per particle), 29 s on one core (Wendland C4 at 100: 0.0158). Bound
// 0.06: 30 % margin; the classic scheme gives 0.142. The goals are at 128^2
// (DISABLED_GoalsAt128, scripts/validate-shear-flows: 0.0244, ratio 0.53).
constexpr double kBound64 = 0.06;

TEST(Gresho, ModernSchemeKeepsTheVortexAt64) {
  EXPECT_LT(run_vortex(64, modern_hydro(2), "modern").l1, kBound64);
}

// The classic scheme (cubic spline, 20 neighbours, Balsara alpha = 0.8)
// fails the bound above by a factor of 2.4 (measured 0.142, 13 s): the
// bound tells the two schemes apart.
TEST(Gresho, ClassicSchemeFailsTheModernBoundAt64) {
  EXPECT_GT(run_vortex(64, classic_hydro(), "classic").l1, 2 * kBound64);
}

// The goals at the modern scheme: L1(128^2) < 0.04 and L1(128^2) / L1(64^2)
// <= 0.75. Measured 0.0088 and 0.58 (the classic scheme: 0.114 and 0.80);
// 6 min for the four runs, not in CTest.
TEST(Gresho, DISABLED_GoalsAt128) {
  const double coarse = run_vortex(64, modern_hydro(2), "modern").l1;
  const double fine = run_vortex(128, modern_hydro(2), "modern").l1;
  std::printf("gresho modern: L1(128^2) / L1(64^2) = %.3f\n", fine / coarse);
  EXPECT_LT(fine, 0.04);
  EXPECT_LE(fine / coarse, 0.75);
  run_vortex(64, classic_hydro(), "classic");
  run_vortex(128, classic_hydro(), "classic");
}

}  // namespace
}  // namespace virial::validation
