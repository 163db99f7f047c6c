//! Shocks with the Cullen & Dehnen (2010) viscosity (hydro.viscosity =
//! "cullen-dehnen", docs/physics.md "Time-dependent viscosity"): the 1D Sod
//! tube against the exact Riemann solution (Toro 2009, ch. 4), with the
//! switch's alpha raised where the shock is arriving and at alpha_min in the
//! undisturbed gas ahead of it, and the 3D Sedov blast against the similarity
//! solution with its energy kept.
#include <algorithm>
#include <cmath>
#include <fstream>

#include "io/snapshot.hpp"
#include "riemann_exact.hpp"
#include "run_util.hpp"
#include "sedov_blast.hpp"

namespace virial::validation {
namespace {

const char* const kCullenDehnen =
    " --set hydro.kernel=cubic --set hydro.n_ngb=0 --set hydro.conduction=none"
    " --set hydro.viscosity=cullen-dehnen";

struct SodResult {
  double l1_rho = 0, l1_vel = 0, l1_p = 0;
  double alpha_arriving = 0;  //!< largest alpha within 2 h ahead of the exact shock
  double alpha_ahead = 0;     //!< largest alpha beyond 4 h ahead of it (undisturbed gas)
  double alpha_behind = 0;    //!< mean alpha in the post-shock plateau, 4 h to 8 h behind
};

//! Volume-weighted L1 errors over the standard domain [0, 1] (tube x in [0.5,
//! 1.5] shifted by -0.5) at snapshot_0002 (t = 0.2) and alpha about the shock.
SodResult sod_1d(std::size_t n) {
  const std::string dir = fresh_dir("cullen_dehnen_sod_" + std::to_string(n));
  EXPECT_EQ(virial("ic sod --dim 1 --n " + std::to_string(n) + " -o " + dir + "/ics.h5"), 0);
  EXPECT_EQ(virial("run " + source_path("examples/sod/params.toml") + " --set ic.file=" + dir +
                   "/ics.h5 --out " + dir + "/out" + kCullenDehnen),
            0);
  auto snap = io::read_particles<1>(dir + "/out/snapshot_0002.h5");
  const auto& s = snap.store;
  const double t = snap.meta.time;
  const ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  // The shock speed of the exact solution: the fastest x / t where rho leaves 0.125.
  double x_shock = 0.5;
  for (double xi = 3.0; xi > 0; xi -= 1e-4)
    if (exact.sample(xi).rho > 0.1250001) {
      x_shock = 0.5 + xi * t;
      break;
    }
  std::ofstream csv(dir + "/profile.csv");
  csv << "# x rho v_x P alpha h (t = " << t << ", exact shock at " << x_shock << ")\n";
  SodResult r;
  double volume = 0, behind_sum = 0, behind_n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.pos[i][0] - 0.5;
    if (x < 0 || x > 1) continue;
    const GasState q = exact.sample((x - 0.5) / t);
    const double w = s.mass[i] / s.rho[i];
    r.l1_rho += w * std::abs(s.rho[i] - q.rho);
    r.l1_vel += w * std::abs(s.vel[i][0] - q.u);
    r.l1_p += w * std::abs(s.pressure[i] - q.p);
    volume += w;
    const double d = (x - x_shock) / s.h[i];  // in smoothing lengths, > 0 ahead
    const double a = s.alpha_visc[i];
    if (d > 0 && d < 2) r.alpha_arriving = std::max(r.alpha_arriving, a);
    if (d > 4) r.alpha_ahead = std::max(r.alpha_ahead, a);
    if (d < -4 && d > -8) {
      behind_sum += a;
      behind_n += 1;
    }
    csv << x << " " << s.rho[i] << " " << s.vel[i][0] << " " << s.pressure[i] << " " << a << " "
        << s.h[i] << "\n";
  }
  r.l1_rho /= volume;
  r.l1_vel /= volume;
  r.l1_p /= volume;
  r.alpha_behind = behind_n > 0 ? behind_sum / behind_n : 0;
  std::printf(
      "Sod 1D N = %zu, cullen-dehnen: L1 rho = %.4f, v = %.4f, P = %.4f; alpha arriving %.3f, "
      "ahead %.3g, behind %.3f\n",
      n, r.l1_rho, r.l1_vel, r.l1_p, r.alpha_arriving, r.alpha_ahead, r.alpha_behind);
  return r;
}

TEST(CullenDehnenShocks, SodTubeMatchesTheExactSolutionAndAlphaRisesAheadOfTheShock) {
  const SodResult coarse = sod_1d(450);
  const SodResult fine = sod_1d(1800);
  // The balsara run's bounds (tests/validation/sod.cpp: 0.01 / 0.03 / 0.012
  // at N = 450; balsara measured 0.0066 / 0.0201 / 0.0077 there). Measured
  // with cullen-dehnen: 0.0069 / 0.0254 / 0.0082 at N = 450, 0.0026 / 0.0083
  // / 0.0030 at N = 1800 (fine / coarse 0.38 / 0.33 / 0.37 against the
  // bound 0.6).
  EXPECT_LT(coarse.l1_rho, 0.01);
  EXPECT_LT(coarse.l1_vel, 0.03);
  EXPECT_LT(coarse.l1_p, 0.012);
  EXPECT_LT(fine.l1_rho, 0.6 * coarse.l1_rho);
  EXPECT_LT(fine.l1_vel, 0.6 * coarse.l1_vel);
  EXPECT_LT(fine.l1_p, 0.6 * coarse.l1_p);
  for (const SodResult* r : {&coarse, &fine}) {
    // The switch acts as the shock arrives (CD10's point): within 2 h ahead
    // of the exact shock alpha is already raised (measured 0.363 and 0.357
    // at N = 450 and 1800, alpha_max = 1), the gas beyond 4 h ahead keeps
    // alpha_min = 0 to 1e-3 (measured 0 and 2.8e-5: the smoothed shock's
    // faint precursor), and behind the shock alpha has decayed (measured
    // 0.180 and 0.143 from 4 h to 8 h behind).
    EXPECT_GT(r->alpha_arriving, 0.25);
    EXPECT_LT(r->alpha_ahead, 1e-3);
    EXPECT_LT(r->alpha_behind, 0.7 * r->alpha_arriving);
  }
}

TEST(CullenDehnenShocks, SedovBlastFollowsTheSimilaritySolution) {
  const std::string dir = fresh_dir("cullen_dehnen_sedov");
  const double max_err = run_sedov_blast(dir, kCullenDehnen, "cullen-dehnen Sedov");
  // The balsara run's bound (tests/validation/sedov.cpp, 2e-3; balsara
  // measured 9.5e-4 over 409 steps, cullen-dehnen 8.9e-4 over 411).
  EXPECT_LT(max_err, 2e-3);
  // Radius within 5 % of the similarity solution, peak density in [1.8,
  // 4.4]: measured +3.4 % / +3.2 %, peak 2.31 / 2.51 at t = 0.05 / 0.1
  // (balsara +2.6 % / +1.4 %, 2.29 / 2.75). Mutation: alpha_max = 2 gives
  // +6.9 % and fails (docs/physics.md §6.1).
  for (int k : {1, 2}) {
    const std::string snap = dir + "/out/snapshot_000" + std::to_string(k) + ".h5";
    check_blast(snap, dir + "/profile_" + std::to_string(k) + ".csv");
  }
}

}  // namespace
}  // namespace virial::validation
