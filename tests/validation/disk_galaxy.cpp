//! A small isolated disc galaxy (`virial ic disk`, 40000 halo, 8000 stellar
//! disc, 2000 gas particles) run with gravity and adiabatic SPH through
//! examples/disk-galaxy/params.toml, without its cooling and star formation
//! and with 50 neighbours, for 0.25 time units (244 Myr, 1.8
//! rotations at R_d = 3.92 kpc): a disc in equilibrium stays a disc. The
//! stellar layer's median |z| and the stellar and gas rotation curves at the
//! end against the start (docs/physics.md §13.9). One core: ~40 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "io/snapshot.hpp"
#include "run_util.hpp"

namespace virial::validation {
namespace {

constexpr std::size_t kGas = 2000, kHalo = 40000, kDisk = 8000;
constexpr double kScaleLength = 3.91917;  // R_d of the default galaxy [kpc]

//! The disc particles' figures: median |z - z_cm| inside 3 R_d and the mean
//! v_phi of stars and gas in annuli of R_d about the disc's centre of mass.
struct DiskFigures {
  double median_height = 0;
  std::array<double, 4> star_vphi{}, gas_vphi{};
};

DiskFigures measure(const std::string& path) {
  const auto l = io::read_particles<3>(path);
  const auto& s = l.store;
  // The stellar disc by its IDs (after gas and halo; a run writes every
  // collisionless particle to /PartType1).
  const auto is_disk = [](std::uint64_t id) {
    return id > kGas + kHalo && id <= kGas + kHalo + kDisk;
  };
  Vec<3> x_cm = Vec<3>::Zero(), v_cm = Vec<3>::Zero();
  double m = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (is_disk(s.id[i])) {
      x_cm += s.mass[i] * s.pos[i];
      v_cm += s.mass[i] * s.vel[i];
      m += s.mass[i];
    }
  x_cm /= m;
  v_cm /= m;
  DiskFigures f;
  std::vector<double> heights;
  std::array<double, 4> star_n{}, gas_n{};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool gas = s.type[i] == ParticleType::Gas;
    if (!gas && !is_disk(s.id[i])) continue;
    const Vec<3> x = s.pos[i] - x_cm, v = s.vel[i] - v_cm;
    const double R = std::hypot(x[0], x[1]);
    if (!gas && R < 3 * kScaleLength) heights.push_back(std::abs(x[2]));
    const int k = static_cast<int>(R / kScaleLength);
    if (k >= 4 || std::abs(x[2]) > 2) continue;
    const double vphi = (x[0] * v[1] - x[1] * v[0]) / R;
    (gas ? f.gas_vphi : f.star_vphi)[k] += vphi;
    (gas ? gas_n : star_n)[k] += 1;
  }
  std::sort(heights.begin(), heights.end());
  f.median_height = heights[heights.size() / 2];
  for (int k = 0; k < 4; ++k) {
    f.star_vphi[k] /= star_n[k];
    f.gas_vphi[k] /= gas_n[k];
  }
  return f;
}

TEST(DiskGalaxy, StaysADisc) {
  const std::string dir = fresh_dir("disk_galaxy");
  ASSERT_EQ(
      virial("ic disk --n-halo 40000 --n-disk 8000 --n-gas 2000 --seed 1 -o " + dir + "/ics.h5"),
      0);
  ASSERT_EQ(
      virial("run " + source_path("examples/disk-galaxy/params.toml") + " --set ic.file=" + dir +
             "/ics.h5 --set time.t_end=0.25 --set output.interval=0.125 "
             "--set gravity.softening=0.15 --set hydro.n_ngb=50 --set cooling.enabled=false "
             "--set star_formation.enabled=false --threads 1 --out " +
             dir + "/out"),
      0);
  const DiskFigures a = measure(dir + "/out/snapshot_0000.h5");
  const DiskFigures mid = measure(dir + "/out/snapshot_0001.h5");
  const DiskFigures b = measure(dir + "/out/snapshot_0002.h5");
  std::printf("median |z| of the stellar disc (R < 3 R_d): %.3f -> %.3f -> %.3f kpc\n",
              a.median_height, mid.median_height, b.median_height);
  for (int k = 0; k < 4; ++k)
    std::printf("R in [%d, %d) R_d: stars v_phi %.1f -> %.1f, gas %.1f -> %.1f km/s\n", k, k + 1,
                a.star_vphi[k], b.star_vphi[k], a.gas_vphi[k], b.gas_vphi[k]);
  // The sech^2 layer's median |z| is z0 artanh(1/2) = 0.549 z0 = 0.430 kpc
  // (sampling error of the median ~0.007 kpc). Measured: 0.424 at t = 0.
  EXPECT_NEAR(a.median_height, 0.430, 0.02);
  // The layer thickens by two-body heating from the halo particles (4.3
  // times the disc particles' mass here; 16 times: +16 % in the same time)
  // and the spiral structure of a disc of Toomre Q ~ 1.2 (stars) at 1-2 R_d.
  // Measured: 0.424 -> 0.429 -> 0.453 kpc (+6.9 %); margin 15 %.
  EXPECT_NEAR(b.median_height / a.median_height, 1.0, 0.15);
  // Rotation: the spiral arms move angular momentum outwards (inner disc
  // slower, outer faster). Measured: stars -10.6, -6.3, -0.1, +2.2 %, gas
  // -9.0, -7.4, +0.0, +0.6 % in annuli [0, 1) .. [3, 4) R_d; margins 15 %
  // for the stars' inner annulus, 10 % outside it (the gas's inner annulus,
  // a layer thinner than the softening and the smoothing length, is only
  // printed).
  EXPECT_NEAR(b.star_vphi[0] / a.star_vphi[0], 1.0, 0.15) << "stars, annulus 0";
  for (int k = 1; k < 4; ++k) {
    EXPECT_NEAR(b.star_vphi[k] / a.star_vphi[k], 1.0, 0.1) << "stars, annulus " << k;
    EXPECT_NEAR(b.gas_vphi[k] / a.gas_vphi[k], 1.0, 0.1) << "gas, annulus " << k;
  }
}

}  // namespace
}  // namespace virial::validation
