//! The star-forming disc: a small `virial ic disk` galaxy (10000 halo, 5000
//! stellar disc, 2500 gas particles) run with examples/disk-galaxy/params.toml
//! (primordial cooling, Springel & Hernquist 2003 star formation) for 0.1
//! time units (98 Myr). Its star-formation-rate surface density in 2 kpc
//! annuli against the gas surface density follows Kennicutt (1998),
//! Sigma_SFR = 2.5e-4 Sigma_gas^1.4 (Msun / yr / kpc^2, Sigma_gas in Msun /
//! pc^2), within a factor 2 over the star-forming radii (docs/physics.md §28).
//! One core: ~20 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "io/snapshot.hpp"
#include "run_util.hpp"

namespace virial::validation {
namespace {

constexpr double kPi = 3.14159265358979323846;

//! Gas surface density [Msun / pc^2] and SFR surface density [Msun / yr /
//! kpc^2] in 2 kpc annuli about the gas's median position, |z| < 2 kpc
//! (the IC's units: kpc and Msun; StarFormationRates in Msun / yr).
struct Annuli {
  std::vector<double> sigma_gas, sigma_sfr;
  double total_sfr = 0;
};

Annuli measure(const std::string& path, int count) {
  const auto l = io::read_particles<3>(path);
  const auto& s = l.store;
  std::vector<double> xs[3];
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == ParticleType::Gas)
      for (int d = 0; d < 3; ++d) xs[d].push_back(s.pos[i][d]);
  Vec<3> c;
  for (int d = 0; d < 3; ++d) {
    std::nth_element(xs[d].begin(), xs[d].begin() + xs[d].size() / 2, xs[d].end());
    c[d] = xs[d][xs[d].size() / 2];
  }
  Annuli a;
  a.sigma_gas.assign(count, 0);
  a.sigma_sfr.assign(count, 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != ParticleType::Gas) continue;
    a.total_sfr += s.sfr[i];
    const Vec<3> x = s.pos[i] - c;
    const int k = static_cast<int>(std::hypot(x[0], x[1]) / 2.0);
    if (k >= count || std::abs(x[2]) > 2) continue;
    a.sigma_gas[k] += s.mass[i];
    a.sigma_sfr[k] += s.sfr[i];
  }
  for (int k = 0; k < count; ++k) {
    const double area = kPi * (std::pow(2.0 * (k + 1), 2) - std::pow(2.0 * k, 2));  // kpc^2
    a.sigma_gas[k] /= area * 1e6;
    a.sigma_sfr[k] /= area;
  }
  return a;
}

//! The disc galaxy run to t_end (one snapshot there), its annuli measured.
Annuli run_disc(const std::string& name, double t_end) {
  const std::string dir = fresh_dir(name);
  EXPECT_EQ(
      virial("ic disk --n-halo 10000 --n-disk 5000 --n-gas 2500 --seed 1 -o " + dir + "/ics.h5"),
      0);
  const std::string t = std::to_string(t_end);
  EXPECT_EQ(virial("run " + source_path("examples/disk-galaxy/params.toml") + " --set ic.file=" +
                   dir + "/ics.h5 --set time.t_end=" + t + " --set output.interval=" + t +
                   " --set gravity.softening=0.2 --threads 1 --out " + dir + "/out"),
            0);
  return measure(dir + "/out/snapshot_0001.h5", 4);
}

TEST(DiskStarFormation, FollowsTheKennicuttLaw) {
  const Annuli a = run_disc("disk_star_formation", 0.1);
  std::printf("total SFR %.3f Msun/yr\n", a.total_sfr);
  for (int k = 0; k < 4; ++k) {
    const double ks = 2.5e-4 * std::pow(a.sigma_gas[k], 1.4);
    std::printf(
        "R in [%d, %d) kpc: Sigma_gas %.2f Msun/pc^2, Sigma_SFR %.3e (Kennicutt %.3e, %.2f)\n",
        2 * k, 2 * k + 2, a.sigma_gas[k], a.sigma_sfr[k], ks, a.sigma_sfr[k] / ks);
    // Measured 0.92, 0.89, 0.80, 0.78 of Kennicutt's rate in [0, 2) .. [6,
    // 8) kpc (Sigma_gas 22.5 .. 8.9 Msun/pc^2; at 8-10 kpc, 6.4 Msun/pc^2,
    // near SH03's threshold, 0.54). Bound: a factor 2 either way (the law's
    // own scatter). Mutation: t_star_gyr = 21 (ten times slower) gives 0.20.
    EXPECT_GT(a.sigma_sfr[k] / ks, 0.5) << "annulus " << k;
    EXPECT_LT(a.sigma_sfr[k] / ks, 2.0) << "annulus " << k;
  }
  // A Milky-Way-like disc forms a few Msun / yr: measured 2.06.
  EXPECT_GT(a.total_sfr, 0.5);
  EXPECT_LT(a.total_sfr, 10.0);
}

// The same disc over half a gigayear (t = 0.5114, 92 s on one core;
// scripts/validate-long-tests runs it): measured 1.05, 0.87, 0.82, 0.66 of
// Kennicutt's rate in [0, 2) .. [6, 8) kpc (Sigma_gas 42.9, 16.7, 9.8, 6.6
// Msun/pc^2: the gas flows inwards and is used up), 1.74 Msun/yr; with
// snapshots every 0.1 (other time-bin segments) 1.06, 0.86, 0.81, 0.57.
// Bounds: a factor 2 either way.
TEST(DiskStarFormation, DISABLED_FollowsTheKennicuttLawOverHalfAGigayear) {
  const Annuli a = run_disc("disk_star_formation_long", 0.5114);
  std::printf("total SFR %.3f Msun/yr\n", a.total_sfr);
  for (int k = 0; k < 4; ++k) {
    const double ks = 2.5e-4 * std::pow(a.sigma_gas[k], 1.4);
    std::printf("R in [%d, %d) kpc: Sigma_gas %.2f Msun/pc^2, Sigma_SFR %.3e (/ Kennicutt %.2f)\n",
                2 * k, 2 * k + 2, a.sigma_gas[k], a.sigma_sfr[k], a.sigma_sfr[k] / ks);
    EXPECT_GT(a.sigma_sfr[k] / ks, 0.5) << "annulus " << k;
    EXPECT_LT(a.sigma_sfr[k] / ks, 2.0) << "annulus " << k;
  }
}

}  // namespace
}  // namespace virial::validation
