//! Sedov-Taylor blast wave in 3D (gamma = 5/3, E = rho = 1): the shock
//! radius must follow R(t) = xi_0 (E t^2 / rho)^(1/5), xi_0 = 1.15167, within
//! 5 % at t = 0.05 and t = 0.1; the peak density ratio is reported against
//! the strong-shock limit (gamma + 1) / (gamma - 1) = 4. The total energy
//! (thermal + kinetic; no gravity) must stay that of the blast.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "hydro_schemes.hpp"
#include "run_util.hpp"
#include "sedov_blast.hpp"

namespace virial::validation {
namespace {

TEST(Sedov, ShockRadiusFollowsSimilaritySolution) {
  const std::string dir = fresh_dir("sedov");
  const double max_err = run_sedov_blast(dir, hydro_set_options(classic_hydro()), "classic");
  // Measured 1.17e-3 over 409 steps of the time bins (53.6 force
  // evaluations per particle), 7.0e-4 over 287 global steps. Bound 2e-3: the
  // viscous heating must return, to that accuracy, the kinetic energy the
  // viscosity takes from the shocked gas.
  EXPECT_LT(max_err, 2e-3);
  for (int k : {1, 2}) {
    const std::string snap = dir + "/out/snapshot_000" + std::to_string(k) + ".h5";
    // Measured +2.6 % and +1.4 % (global steps: +2.6 % and +1.6 %; the lead
    // shrinks as R grows against the smoothing length, ~0.07 here).
    check_blast(snap, dir + "/profile_" + std::to_string(k) + ".csv");
  }
}

// The default (modern) scheme on the same blast. Price (2008) conduction
// spreads the shocked shell: its density peak is lower and wider, so the
// half-height point on its outer flank (check_blast's radius) lies further out
// while the peak itself sits closer to the similarity radius than the classic
// scheme's. Measured (quintic spline, 110 neighbours, Cullen-Dehnen, price08
// with the viscosity limiter): half-height +5.2 % / +4.0 %, peak bin (0.01
// wide) -3.6 % / -2.9 % at t = 0.05 / 0.1, peak density 2.04 / 2.38
// (classic +2.6 % / +1.4 %, -3.6 % / -5.1 %, 2.29 / 2.72; without the
// limiter the half-height is +6.5 % / +5.2 %; at 64^3 without it +3.8 % /
// +2.7 %, docs/validation.md). Bounds: half-height within 6 %, peak bin
// within 5 %, peak density in [1.8, 4.4]. Mutation: the limiter removed
// (+6.5 % at t = 0.05) fails the first.
TEST(Sedov, DefaultSchemeShellFollowsTheSimilaritySolution) {
  const std::string dir = fresh_dir("sedov_default");
  const double max_err = run_sedov_blast(dir, hydro_set_options(modern_hydro(3)), "default scheme");
  // Measured 2.16e-3 (classic 9.5e-4): the pair terms of viscosity and
  // conduction taken by the two particles over different steps of the time
  // bins (docs/validation.md, "Evrard N = 5 040 with conduction"). Bound 3e-3.
  EXPECT_LT(max_err, 3e-3);
  for (int k : {1, 2}) {
    const std::string snap = dir + "/out/snapshot_000" + std::to_string(k) + ".h5";
    const Blast b = measure_blast(snap, dir + "/profile_" + std::to_string(k) + ".csv");
    const double exact = 1.15167 * std::pow(b.time * b.time, 0.2);
    std::printf("t = %.3f: half-height radius %+.1f %%, peak bin %+.1f %%, peak density %.2f\n",
                b.time, 100 * (b.radius / exact - 1), 100 * (b.peak_radius / exact - 1),
                b.peak_density);
    EXPECT_NEAR(b.radius / exact, 1.0, 0.06);
    EXPECT_NEAR(b.peak_radius / exact, 1.0, 0.05);
    EXPECT_GT(b.peak_density, 1.8);
    EXPECT_LT(b.peak_density, 4.4);
  }
}

}  // namespace
}  // namespace virial::validation
