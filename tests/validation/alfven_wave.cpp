//! The circularly polarised Alfven wave (ics/alfven_wave.hpp; Toth 2000):
//! an exact non-linear solution of ideal MHD, travelling one wavelength
//! along x in one period. Run for one period with the default scheme and
//! [mhd] at its defaults, and compared with the initial field:
//!   L1(B_perp) = mean over particles of |B_perp - B_perp,exact(x, t)|
//! (both transverse components), at two resolutions for the order of
//! convergence, which Price (2012, J. Comput. Phys. 231, 759)
//! finds to be second order at fixed neighbour number.
#include "ics/alfven_wave.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "hydro_schemes.hpp"
#include "integrate/simulation.hpp"

namespace virial::validation {
namespace {

struct WaveResult {
  double l1 = 0;            //!< L1(B_perp) at t = 1
  double l1_v = 0;          //!< L1(v_perp) at t = 1
  double energy_drift = 0;  //!< |E_tot(1) - E_tot(0)| / E_tot(0)
  double e_mag_ratio = 0;   //!< E_mag(1) / E_mag(0)
  double div_b = 0;         //!< mean h |div B| / |B|
  double seconds = 0;
};

template <int Dim = 3>
WaveResult run_wave(int n, bool block_steps) {
  ics::AlfvenWaveOptions o;
  o.n = static_cast<std::size_t>(n);  // n spacings per wavelength
  for (int d = 1; d < Dim; ++d) o.n *= static_cast<std::size_t>(o.width);
  const auto ic = ics::alfven_wave<Dim>(o);
  integrate::SimulationParams p = magnetic_params(Dim, ic.gamma);
  p.time.block_steps = block_steps;
  const auto start = std::chrono::steady_clock::now();
  integrate::Simulation<Dim> sim(p, ic.store, ic.box, 0.0);
  sim.start();
  const integrate::Conserved c0 = sim.conserved();
  constexpr double kEnd = 1.0;
  if (block_steps)
    while (sim.time() < kEnd) sim.step_bins(kEnd);
  else
    while (sim.time() < kEnd) sim.step(std::min(sim.timestep(), kEnd - sim.time()));
  const integrate::Conserved c1 = sim.conserved();
  WaveResult r;
  const auto& s = sim.store();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const ics::AlfvenWaveState w = ics::alfven_wave_exact(o, s.pos[i][0], kEnd);
    r.l1 += std::abs(s.b_field[i][1] - w.b[1]) + std::abs(s.b_field[i][2] - w.b[2]);
    r.div_b += s.h[i] * std::abs(s.div_b[i]) / s.b_field[i].norm();
    // The velocity out of the plane (vel_out in 1D / 2D) travels with B.
    const Vec3 v = to_vec3<Dim>(s.vel[i]) + (Dim < 3 ? s.vel_out[i] : Vec3::Zero());
    r.l1_v += std::abs(v[1] - w.v[1]) + std::abs(v[2] - w.v[2]);
  }
  r.l1 /= 2.0 * static_cast<double>(s.size());
  r.l1_v /= 2.0 * static_cast<double>(s.size());
  r.div_b /= static_cast<double>(s.size());
  r.energy_drift = std::abs(c1.E_tot() - c0.E_tot()) / std::abs(c0.E_tot());
  r.e_mag_ratio = c1.E_mag / c0.E_mag;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "alfven-wave %dD n = %d (%s): L1(B_perp) = %.3e, L1(v_perp) = %.3e, |dE/E| = %.2e, "
      "E_mag(1)/E_mag(0) = %.5f, <h |div B| / |B|> = %.2e, %.1f s\n",
      Dim, n, block_steps ? "time bins" : "global step", r.l1, r.l1_v, r.energy_drift,
      r.e_mag_ratio, r.div_b, r.seconds);
  std::fflush(stdout);
  return r;
}

// Measured (quintic spline, 110 neighbours, [mhd] defaults): L1(B_perp) =
// 1.27e-2 at n = 16 and 3.06e-3 at n = 32, order 2.06 (5.81e-4 at n = 64:
// order 2.40, DISABLED_At64); |dE/E| = 2.6e-6 and E_mag(1) / E_mag(0) =
// 0.99982 at n = 32; <h |div B| / |B|> = 8.8e-7. Bounds: L1(32) < 4.5e-3
// (47 % margin; a wave at v_A / sqrt(4 pi), mu_0 = 4 pi in code units,
// would lag 0.7 wavelengths: an L1 near the amplitude 0.1), order > 1.7,
// |dE/E| < 2e-5, E_mag kept to 1e-3, <h |div B| / |B|> < 1e-4 (without the
// B_a div v term of the induction sum: 1.5e-4).
TEST(AlfvenWave, TravelsOnePeriodAndConvergesAtSecondOrder) {
  const WaveResult coarse = run_wave(16, false);
  const WaveResult fine = run_wave(32, false);
  const double order = std::log2(coarse.l1 / fine.l1);
  std::printf("alfven-wave: order %.2f\n", order);
  EXPECT_LT(fine.l1, 4.5e-3);
  EXPECT_GT(order, 1.7);
  EXPECT_LT(fine.energy_drift, 2e-5);
  EXPECT_NEAR(fine.e_mag_ratio, 1, 1e-3);
  EXPECT_LT(fine.div_b, 1e-4);
}

// The time bins (every particle in one bin: the bins' kicks and predictions
// of B and psi / c_h) against the global step at n = 16: measured L1 1.320e-2
// against 1.274e-2 (3.6 % apart), |dE/E| 4.2e-6. Bounds: 10 % apart, 2e-5.
TEST(AlfvenWave, TimeBinsKeepTheWave) {
  const WaveResult global = run_wave(16, false);
  const WaveResult bins = run_wave(16, true);
  EXPECT_NEAR(bins.l1, global.l1, 0.1 * global.l1);
  EXPECT_LT(bins.energy_drift, 2e-5);
}

// 1.5D and 2.5D: the wave's v and B out of the line (1D) or the plane (2D)
// are vel_out and b_field's third components.
// Measured (quintic spline, 8 / 50 neighbours): L1(B_perp) at n = 16 / 32
// 2.45e-2 / 6.41e-3 in 1D (order 1.93), 2.36e-2 / 6.05e-3 in 2D (order
// 1.96), twice the 3D figures (the kernel is wider there: sigma 0.94 / 0.92
// spacings against 0.68); L1(v_perp) within 1 % of L1(B_perp); |dE/E| at
// n = 32 6.7e-6 / 5.8e-6; the time bins 1.3 % / 0.7 % off the global step.
// Bounds: L1(32) < 9e-3 for B and v (40 % margin; a transverse velocity
// left unkicked, or its difference left out of the induction, leaves the
// wave standing: L1 near the amplitude 0.1), order > 1.7, |dE/E| < 3e-5,
// the bins within 10 %.
TEST(AlfvenWave, OneAndTwoDimensionsCarryTheWaveOutOfThePlane) {
  for (const int dim : {1, 2}) {
    const WaveResult coarse = dim == 1 ? run_wave<1>(16, false) : run_wave<2>(16, false);
    const WaveResult fine = dim == 1 ? run_wave<1>(32, false) : run_wave<2>(32, false);
    const WaveResult bins = dim == 1 ? run_wave<1>(32, true) : run_wave<2>(32, true);
    const double order = std::log2(coarse.l1 / fine.l1);
    std::printf("alfven-wave %dD: order %.2f\n", dim, order);
    EXPECT_LT(fine.l1, 9e-3) << dim << "D";
    EXPECT_LT(fine.l1_v, 9e-3) << dim << "D";
    EXPECT_GT(order, 1.7) << dim << "D";
    EXPECT_LT(fine.energy_drift, 3e-5) << dim << "D";
    EXPECT_NEAR(bins.l1, fine.l1, 0.1 * fine.l1) << dim << "D";
  }
}

// n = 64 for the convergence table of docs/validation.md (19 s).
TEST(AlfvenWave, DISABLED_At64) {
  run_wave<1>(64, false);
  run_wave<2>(64, false);
  run_wave(64, false);
}

}  // namespace
}  // namespace virial::validation
