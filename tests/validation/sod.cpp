//! Sod shock tube (gamma = 1.4; left rho = P = 1, right rho = 0.125, P = 0.1)
//! at t = 0.2 against the exact Riemann solution (Toro 2009, ch. 4), in 1D
//! and 3D, each at two resolutions: L1 errors of density, velocity and
//! pressure must be small and must shrink with resolution; between the
//! rarefaction tail and the shock the pressure must stay flat across the
//! contact (no "blip"), for the classic and the modern scheme.
#include <algorithm>
#include <cmath>
#include <fstream>

#include "hydro_schemes.hpp"
#include "io/snapshot.hpp"
#include "riemann_exact.hpp"
#include "run_util.hpp"

namespace virial::validation {
namespace {

struct L1 {
  double rho = 0, vel = 0, pressure = 0;
};

//! Volume-weighted L1 errors over the standard domain [0, 1] (tube x in
//! [0.5, 1.5], shifted by -0.5), and a profile file for the plots.
template <int Dim>
L1 sod_errors(const std::string& snapshot, const std::string& profile_csv) {
  auto snap = io::read_particles<Dim>(snapshot);
  const auto& s = snap.store;
  const double t = snap.meta.time;
  const ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  std::ofstream csv(profile_csv);
  csv << "# x rho v_x P rho_exact v_exact P_exact (t = " << t << ")\n";
  L1 e;
  double volume = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.pos[i][0] - 0.5;
    if (x < 0 || x > 1) continue;
    const GasState q = exact.sample((x - 0.5) / t);
    const double w = s.mass[i] / s.rho[i];
    e.rho += w * std::abs(s.rho[i] - q.rho);
    e.vel += w * std::abs(s.vel[i][0] - q.u);
    e.pressure += w * std::abs(s.pressure[i] - q.p);
    volume += w;
    csv << x << " " << s.rho[i] << " " << s.vel[i][0] << " " << s.pressure[i] << " " << q.rho << " "
        << q.u << " " << q.p << "\n";
  }
  e.rho /= volume;
  e.vel /= volume;
  e.pressure /= volume;
  return e;
}

//! The star region of the exact solution at time t, from the rarefaction
//! tail to the shock (x in the standard domain), where P = P*.
struct StarRegion {
  double tail = 1e30, shock = -1e30, p_star = 0;
};

StarRegion star_region(double t) {
  const ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  StarRegion r;
  r.p_star = exact.p_star();
  for (double xi = -3; xi < 3; xi += 1e-5) {
    if (exact.sample(xi).p != r.p_star) continue;
    r.tail = std::min(r.tail, 0.5 + xi * t);
    r.shock = std::max(r.shock, 0.5 + xi * t);
  }
  return r;
}

//! max |P - P*| / P* over the star region (x = 0.486 .. 0.850 at t = 0.2)
//! less 0.03 at each end, the smoothed rarefaction tail and shock: the
//! particles across the contact (x = 0.685). The maximum is at the contact
//! for both schemes and does not change for margins of 0.01 to 0.06.
template <int Dim>
double contact_pressure_blip(const std::string& snapshot) {
  constexpr double margin = 0.03;
  auto snap = io::read_particles<Dim>(snapshot);
  const auto& s = snap.store;
  const StarRegion star = star_region(snap.meta.time);
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.pos[i][0] - 0.5;
    if (x < star.tail + margin || x > star.shock - margin) continue;
    worst = std::max(worst, std::abs(s.pressure[i] / star.p_star - 1));
  }
  return worst;
}

//! A run's errors against the exact solution at t = 0.2.
struct SodErrors {
  L1 l1;
  double blip = 0;          //!< contact_pressure_blip
  double energy_error = 0;  //!< max |E_tot - E_tot(0)| / |E_tot(0)| over the run's steps
};

//! max |E_tot / E_tot(0) - 1| over the rows of a run's statistics.txt.
double max_energy_error(const std::string& statistics) {
  const auto e = read_statistics(statistics)["E_tot"];
  double worst = 0;
  for (double x : e) worst = std::max(worst, std::abs(x / e.front() - 1));
  return worst;
}

//! `virial ic sod` and `virial run` of examples/sod/params.toml with the
//! scheme's [hydro] (hydro_schemes.hpp) into validation-runs/sod_<D>d_<N>_<label>.
template <int Dim>
SodErrors run_sod(std::size_t n, const std::string& ic_options, const sph::HydroParams& hydro,
                  const std::string& label) {
  const std::string name = "sod_" + std::to_string(Dim) + "d_" + std::to_string(n) + "_" + label;
  const std::string dir = fresh_dir(name);
  EXPECT_EQ(virial("ic sod --dim " + std::to_string(Dim) + " --n " + std::to_string(n) + " " +
                   ic_options + " -o " + dir + "/ics.h5"),
            0);
  EXPECT_EQ(virial("run " + source_path("examples/sod/params.toml") + " --set ic.file=" + dir +
                   "/ics.h5 --out " + dir + "/out " + hydro_set_options(hydro)),
            0);
  const std::string snapshot = dir + "/out/snapshot_0002.h5";
  const SodErrors e{sod_errors<Dim>(snapshot, dir + "/profile.csv"),
                    contact_pressure_blip<Dim>(snapshot),
                    max_energy_error(dir + "/out/statistics.txt")};
  std::printf(
      "%s: L1 rho = %.4f, v = %.4f, P = %.4f; max |P - P*| / P* across the contact = %.4f; "
      "max |dE/E| = %.2e\n",
      name.c_str(), e.l1.rho, e.l1.vel, e.l1.pressure, e.blip, e.energy_error);
  return e;
}

TEST(Sod, OneDimensionConvergesToExactSolution) {
  // classic_hydro() sets no n_ngb: the 1D default of 5 neighbours. With the 3D value of 50 a 1D
  // tube is over-smoothed: L1(rho) = 0.024 at t = 0.2, which the bounds below reject.
  const L1 coarse = run_sod<1>(450, "", classic_hydro(), "classic").l1;
  const SodErrors fine_run = run_sod<1>(1800, "", classic_hydro(), "classic");
  const L1& fine = fine_run.l1;
  // Measured (docs/validation.md): 0.0066 / 0.020 / 0.0077 at N = 450 and
  // 0.0024 / 0.0043 / 0.0026 at N = 1800. A shock speed or post-shock state
  // wrong by a few per cent gives errors of 0.02 and more.
  EXPECT_LT(coarse.rho, 0.01);
  EXPECT_LT(coarse.vel, 0.03);
  EXPECT_LT(coarse.pressure, 0.012);
  // Convergence: measured fine / coarse = 0.36 / 0.21 / 0.34 (first order in
  // the spacing would give 0.25); bound 0.6, a scheme that stops converging
  // (e.g. a smoothing length that does not shrink with the spacing) fails.
  EXPECT_LT(fine.rho, 0.6 * coarse.rho);
  EXPECT_LT(fine.vel, 0.6 * coarse.vel);
  EXPECT_LT(fine.pressure, 0.6 * coarse.pressure);
  // The contact: measured 0.110 at N = 1800 (the particle next to the
  // contact; 0.109 at N = 450: the blip keeps its height as N grows);
  // bound 0.12 (10 %).
  EXPECT_LT(fine_run.blip, 0.12);
}

TEST(Sod, ThreeDimensionsConvergesToExactSolution) {
  // Glasses, as GADGET-2 and SWIFT use: on two cubic lattices the rarefied
  // gas stays a lattice stretched along x and the star state comes out wrong
  // (P = 0.42 left of the contact, 0.27 right of it; docs/validation.md).
  const SodErrors coarse_run = run_sod<3>(10000, "--glass", classic_hydro(), "classic");
  const SodErrors fine_run = run_sod<3>(40000, "--glass", classic_hydro(), "classic");
  const L1 &coarse = coarse_run.l1, &fine = fine_run.l1;
  // Measured: 0.011 / 0.039 / 0.012 at N = 10^4 and 0.0078 / 0.031 / 0.0088 at
  // 4 x 10^4; the lattice ICs' wrong star state gave 0.039 / 0.078 / 0.044.
  EXPECT_LT(coarse.rho, 0.02);
  EXPECT_LT(coarse.vel, 0.06);
  EXPECT_LT(coarse.pressure, 0.02);
  // Convergence: measured fine / coarse = 0.71 / 0.79 / 0.72 (N^(-1/3) would
  // give 0.63); bound 0.85. The lattice ICs' wrong star state gave 1.0.
  EXPECT_LT(fine.rho, 0.85 * coarse.rho);
  EXPECT_LT(fine.vel, 0.85 * coarse.vel);
  EXPECT_LT(fine.pressure, 0.85 * coarse.pressure);
  // The contact: measured 0.240 at N = 10^4 and 0.222 at 4 x 10^4, the
  // particles at x = 0.68 .. 0.70 (glass noise elsewhere stays below 0.1);
  // bounds 10 % above.
  EXPECT_LT(coarse_run.blip, 0.26);
  EXPECT_LT(fine_run.blip, 0.26);
}

TEST(Sod, ModernSchemeOneDimensionPressureFlatAcrossTheContact) {
  const SodErrors e = run_sod<1>(1800, "", modern_hydro(1), "modern");
  // Measured 0.0025 / 0.0079 / 0.0028 (quintic spline, 8 neighbours),
  // against the classic scheme's 0.0024 / 0.0044 / 0.0026: the
  // Cullen-Dehnen alpha, 0.4 at most in this shock, leaves the post-shock
  // plateau ringing (docs/validation.md "The modern scheme's regressions
  // separated"); bounds about 20 % above.
  EXPECT_LT(e.l1.rho, 0.003);
  EXPECT_LT(e.l1.vel, 0.0095);
  EXPECT_LT(e.l1.pressure, 0.0034);
  // Measured 0.0605 (the conduction; classic 0.110; 0.052 without the
  // switch's viscosity limiter); bound 0.07, which the classic scheme fails.
  EXPECT_LT(e.blip, 0.07);
}

TEST(Sod, ModernSchemeThreeDimensionsPressureFlatAcrossTheContact) {
  const SodErrors e = run_sod<3>(10000, "--glass", modern_hydro(3), "modern");
  // The tube is 0.114 wide: 110 neighbours at rho = 0.125 would need h =
  // 0.067, so the light gas has h capped at half the width (0.057, about 65
  // neighbours; docs/validation.md "Classic and modern SPH").
  // Measured 0.0104 / 0.0431 / 0.0100 (quintic spline, 110 neighbours;
  // classic 0.0110 / 0.0391 / 0.0122; Wendland C4 at 200 0.0109 / 0.0366 /
  // 0.0101); bounds about 15 % above.
  EXPECT_LT(e.l1.rho, 0.012);
  EXPECT_LT(e.l1.vel, 0.05);
  EXPECT_LT(e.l1.pressure, 0.0115);
  // Measured 0.125 (classic 0.240); bound 0.145, which the classic scheme fails.
  EXPECT_LT(e.blip, 0.145);
  // Measured 1.4e-5 (classic 1.3e-5); bound 3e-5. The capped particles'
  // grad-h factor taken from rho(h) instead of f = 1 gave 3.6e-4, growing
  // from the first steps (sph/density_pass.hpp).
  EXPECT_LT(e.energy_error, 3e-5);
}

}  // namespace
}  // namespace virial::validation
