//! Sedov blast in a cold medium with individual time steps (docs/physics.md
//! §18): ambient u = 1e-8 against ~1e3 in the blast (sound speeds ~3e5
//! apart), the defaults of examples/sedov/params.toml (time bins and the
//! limiter on). The shock radius must follow the similarity solution, the
//! energy must be kept, and the force evaluations must be fewer than half of
//! a global step's. With the limiter off the run shows what goes wrong: the
//! blast overruns cold particles asleep in long bins and the energy is lost.
#include <algorithm>
#include <cmath>
#include <string>

#include "hydro_schemes.hpp"
#include "run_util.hpp"
#include "sedov_blast.hpp"

namespace virial::validation {
namespace {

struct RunSummary {
  double max_energy_error = 0;  //!< max |E_tot / E_tot(0) - 1| over the rows
  double evaluations = 0;       //!< sum of n_active over the rows with time <= t
  std::size_t steps = 0;
};

RunSummary summarise(const std::string& out, double t) {
  auto st = read_statistics(out + "/statistics.txt");
  RunSummary r;
  const auto& e = st["E_tot"];
  for (std::size_t k = 0; k < e.size(); ++k) {
    r.max_energy_error = std::max(r.max_energy_error, std::abs(e[k] / e[0] - 1));
    if (k > 0 && st["time"][k] <= t * (1 + 1e-12)) {
      r.evaluations += st["n_active"][k];
      ++r.steps;
    }
  }
  return r;
}

TEST(SedovCold, TimeBinsKeepTheShockAndTheEnergyAtAFifthOfTheCost) {
  const std::string dir = fresh_dir("sedov_cold");
  // P = (gamma - 1) rho u: u = 1e-8 in the ambient medium.
  ASSERT_EQ(virial("ic sedov --n 32768 --seed 1 --p-background 6.6666667e-9 -o " + dir + "/ics.h5"),
            0);
  const std::string run = "run " + source_path("examples/sedov/params.toml") + " " +
                          hydro_set_options(classic_hydro()) + " --set ic.file=" + dir +
                          "/ics.h5 --out " + dir;
  ASSERT_EQ(virial(run + "/bins"), 0);
  const std::string half = " --set time.t_end=0.05 --set output.interval=0.05";
  ASSERT_EQ(virial(run + "/global --set time.block_steps=false" + half), 0);
  ASSERT_EQ(virial(run + "/no_limiter --set time.limiter=false" + half), 0);

  const RunSummary bins = summarise(dir + "/bins", 0.05);
  const RunSummary global = summarise(dir + "/global", 0.05);
  const RunSummary loose = summarise(dir + "/no_limiter", 0.05);
  std::printf(
      "to t = 0.05: time bins %.0f force evaluations in %zu steps, global step %.0f in %zu "
      "(ratio %.3f); max |dE/E| to t = 0.1: bins %.2e; to t = 0.05: global %.2e, bins without "
      "the limiter %.2e\n",
      bins.evaluations, bins.steps, global.evaluations, global.steps,
      bins.evaluations / global.evaluations, bins.max_energy_error, global.max_energy_error,
      loose.max_energy_error);
  // Measured ratio 0.183 to t = 0.05 (1 181 264 against 6 455 296; 74.9
  // force evaluations per particle to t = 0.1, plus 52.9 density evaluations
  // of inactive neighbours, time.refresh_neighbours). Goal: below one half.
  EXPECT_LT(bins.evaluations, 0.5 * global.evaluations);
  // Measured 9.26e-4 (the global step: 6.35e-4 to t = 0.05). Bound 2e-3, the goal: the
  // wake-up's cut kicks must return what the blast gives the cold gas.
  EXPECT_LT(bins.max_energy_error, 2e-3);
  // Measured: without the limiter E_tot is off by 1.71 E_tot(0) by t = 0.05
  // (2.0 without the neighbour refresh): cold particles in the longest bin are kicked only at
  // their step's end, long after the shock has passed them. Asserted > 0.1,
  // so that a limiter that does nothing cannot pass the test above unnoticed.
  EXPECT_GT(loose.max_energy_error, 0.1);

  for (int k : {1, 2}) {
    const std::string snap = dir + "/bins/snapshot_000" + std::to_string(k) + ".h5";
    check_blast(snap, dir + "/profile_" + std::to_string(k) + ".csv");
  }
}

}  // namespace
}  // namespace virial::validation
