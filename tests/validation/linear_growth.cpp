//! Linear growth in a comoving run: the power spectrum of a dark-matter box
//! from `virial ic cosmo` (z = 49) grows as D(a)^2 at low k up to z = 9
//! (flat LCDM, Omega_m = 0.3; D from the integral form, docs/physics.md
//! §19.1), within 3 % below 3 k_f and 5 % in [3, 4) k_f (docs/physics.md §22).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "../power_estimator.hpp"
#include "ics/cosmo/fft3d.hpp"
#include "ics/cosmo/growth.hpp"
#include "io/snapshot.hpp"
#include "run_util.hpp"

namespace virial::validation {
namespace {

using virial::test::measured_power;

TEST(LinearGrowth, LowKPowerGrowsAsDSquared) {
  const std::string dir = fresh_dir("linear_growth");
  ASSERT_EQ(virial("ic cosmo --grid 32 --box 200 --z-start 49 --omega-m 0.3 --omega-lambda 0.7 "
                   "--h 0.7 --seed 5 -o " +
                   dir + "/ic.h5"),
            0);
  std::ofstream(dir + "/params.toml")
      << "[ic]\nfile = \"ic.h5\"\n[time]\nz_end = 9.0\n[output]\ndir = \"" << dir
      << "/out\"\n[hydro]\nenabled = false\n[gravity]\nsoftening = 300.0\n"
      << "[cosmology]\nenabled = true\nomega_m = 0.3\nomega_lambda = 0.7\nh = 0.7\n";
  ASSERT_EQ(virial("run " + dir + "/params.toml --threads 1"), 0);
  const auto s0 = io::read_particles<3>(dir + "/out/snapshot_0000.h5");
  const auto s1 = io::read_particles<3>(dir + "/out/snapshot_0001.h5");
  EXPECT_NEAR(s0.meta.time, 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(s1.meta.time, 0.1);
  const std::vector<double> edges{1, 2, 3, 4};  // k_f = 2 pi / L; k_Nyquist = 16 k_f
  const double L = s0.box.size[0];
  const auto p0 = measured_power(s0.store, ParticleType::Collisionless, L, 64, edges);
  const auto p1 = measured_power(s1.store, ParticleType::Collisionless, L, 64, edges);
  ics::cosmo::Cosmology c;
  c.omega_m = 0.3, c.omega_lambda = 0.7, c.h = 0.7;
  const double expected = std::pow(
      ics::cosmo::growth_factor(c, s1.meta.time) / ics::cosmo::growth_factor(c, s0.meta.time), 2);
  // Measured (seed 5, one thread): 0.9943, 0.9905, 0.9701 in the three bins.
  // With G 4 % too large in the run's forces 1.0536, 1.0495, 1.0272; 4 % too
  // small 0.9378, 0.9343, 0.9156. The two lowest bins must be within 3 % of 1
  // (margins 2.4 % and 2 %; either error in G fails both by 2 % or more); the
  // third, 3 % low at the start of mode coupling, within 5 %.
  const double tolerance[3] = {0.03, 0.03, 0.05};
  for (std::size_t b = 0; b < p0.size(); ++b) {
    const double ratio = p1[b] / p0[b] / expected;
    std::printf("k in [%g, %g) k_f: P(z = 9) / P(z = 49) / (D9 / D49)^2 = %.4f\n", edges[b],
                edges[b + 1], ratio);
    EXPECT_NEAR(ratio, 1.0, tolerance[b]);
  }
}

}  // namespace
}  // namespace virial::validation
