//! The Evrard (1988) collapse, small (N ~ 5e3, to t = 3), end to end through
//! `virial ic evrard` and `virial run examples/evrard/params.toml`.
//! Published behaviour (Evrard 1988; docs/physics.md §14.3): E_tot conserved
//! to well under 1 %, peak kinetic energy near t = 0.9, minimum potential
//! energy near t = 1.05-1.1; at t = 0.778 the energies and the radial
//! profiles approach the 1D PPM solution of Steinmetz & Mueller (1993) as N
//! grows (docs/validation.md: convergence with N).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "evrard_reference.hpp"
#include "hydro_schemes.hpp"
#include "io/snapshot.hpp"
#include "run_util.hpp"

namespace virial::validation {

TEST(EvrardSmall, EnergyConservedAndCollapseTimedRight) {
  const std::string dir = fresh_dir("evrard_small");
  ASSERT_EQ(virial("ic evrard --n 5000 --seed 1 -o " + dir + "/ics.h5"), 0);
  ASSERT_EQ(virial("run " + source_path("examples/evrard/params.toml") + " --set ic.file=" + dir +
                   "/ics.h5 --out " + dir + "/out " + hydro_set_options(classic_hydro())),
            0);
  auto s = read_statistics(dir + "/out/statistics.txt");
  const auto& t = s["time"];
  ASSERT_GT(t.size(), 10u);
  EXPECT_NEAR(t.back(), 3.0, 1e-9);
  const double e0 = s["E_tot"][0];
  EXPECT_NEAR(e0, -0.6167, 0.02) << "initial energy of the Evrard sphere (E_pot -2/3 + E_int 0.05)";
  double max_err = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    max_err = std::max(max_err, std::abs(s["E_tot"][k] - e0) / std::abs(e0));
  }
  std::printf("max |dE/E| = %.3e over %zu steps\n", max_err, t.size() - 1);
  // Measured 1.163e-3 with individual time steps and the refresh of
  // inactive neighbours' densities (1790 steps, 663 force and 198 neighbour
  // density evaluations per particle), 1.37e-3 without the refresh, 5.0e-4
  // with global steps (1103 steps; docs/validation.md). Bound 1.3e-3, under
  // the required 2e-3: 12 % margin, and a run without the refresh (or
  // with a refresh that misses neighbours) fails it.
  EXPECT_LT(max_err, 1.3e-3);
  const auto i_kin = std::max_element(s["E_kin"].begin(), s["E_kin"].end()) - s["E_kin"].begin();
  const auto i_pot = std::min_element(s["E_pot"].begin(), s["E_pot"].end()) - s["E_pot"].begin();
  std::printf("peak E_kin at t = %.3f, minimum E_pot at t = %.3f\n", t[i_kin], t[i_pot]);
  // Measured 0.858 and 1.082 (global steps: 0.859 and 1.083; published: near
  // 0.9 and 1.05-1.1); the output
  // every 0.1 and the steps of ~3e-3 resolve these to ~0.01. Bound 0.1.
  EXPECT_NEAR(t[i_kin], 0.9, 0.1);
  EXPECT_NEAR(t[i_pot], 1.075, 0.1);

  // Energies at t = 0.778 (the run lands a step on this output time) against
  // the PPM profile's E_kin = 0.392, E_int = 0.404: at this N the smeared
  // shock holds less compressed, less heated gas (docs/validation.md).
  const auto k778 =
      std::find_if(t.begin(), t.end(), [](double x) { return std::abs(x - 0.778) < 1e-9; }) -
      t.begin();
  ASSERT_LT(static_cast<std::size_t>(k778), t.size()) << "no step landed on t = 0.778";
  const double e_kin = s["E_kin"][k778], e_int = s["E_int"][k778];
  std::printf("t = 0.778: E_kin = %.4f, E_int = %.4f (PPM profile 0.392, 0.404)\n", e_kin, e_int);
  // Measured 0.3089 and 0.3271 (global steps 0.3087 and 0.3269; 1e5
  // particles: 0.363, 0.340). Bounds +-0.015
  // (5 %): the code is deterministic, so only a change of the physics moves
  // them; going to 1e5 particles moves them by 0.05 and 0.013.
  EXPECT_NEAR(e_kin, 0.3087, 0.015);
  EXPECT_NEAR(e_int, 0.3269, 0.015);

  // Radial profiles at t = 0.778 against PPM, as examples/evrard/plot.py does.
  std::string snap778;
  for (const auto& f : std::filesystem::directory_iterator(dir + "/out")) {
    const auto name = f.path().filename().string();
    if (name.rfind("snapshot_", 0) == 0 && f.path().extension() == ".h5" &&
        std::abs(io::inspect(f.path().string()).time - 0.778) < 1e-9) {
      snap778 = f.path().string();
    }
  }
  ASSERT_FALSE(snap778.empty()) << "no snapshot at t = 0.778 (output.extra_times)";
  const auto ppm = load_ppm(source_path("examples/evrard/reference/ppm1oaf"));
  const ProfileL1 l1 = profile_l1(io::read_particles<3>(snap778).store, ppm);
  std::printf(
      "t = 0.778 profile against PPM (%d bins, 0.05 < r < 0.8): L1(log10 rho) = %.4f, "
      "L1(v_r) = %.4f\n",
      l1.bins, l1.log_rho, l1.v_r);
  // Measured 0.1368 and 0.2052 in 18 bins, the values examples/evrard/plot.py
  // gives for this run (0.085 / 0.148 at N = 2e4, 0.052 / 0.100 at 1e5).
  // Bounds 0.16 and 0.24: the measured values + 17 %, half the gain from
  // four times more particles; a profile worse than that fails.
  EXPECT_GE(l1.bins, 15);
  EXPECT_LT(l1.log_rho, 0.16);
  EXPECT_LT(l1.v_r, 0.24);

  // The remnant at t = 3 is close to virial equilibrium, 2 E_kin + 3 (gamma-1) E_int + E_pot
  // = 0 (reported, not asserted: the outer envelope is still settling).
  const double vir = (2 * s["E_kin"].back() + 2 * s["E_int"].back() + s["E_pot"].back()) /
                     std::abs(s["E_pot"].back());
  std::printf("virial residual (2K + 2U + W) / |W| at t = 3: %.3f\n", vir);
}

}  // namespace virial::validation
