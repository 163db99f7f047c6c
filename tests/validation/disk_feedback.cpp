//! Supernova feedback in the star-forming disc: a `virial ic disk` galaxy
//! at half the resolution of disk_star_formation.cpp (5000 halo, 2500
//! stellar disc, 1250 gas particles) with examples/disk-galaxy/params.toml's
//! primordial cooling but the schmidt law (springel-hernquist holds its
//! supernova energy already), run for 0.125 time units (122 Myr) with and
//! without thermal-stochastic feedback (Dalla Vecchia & Schaye 2012,
//! docs/physics.md §29). The supernovae suppress the star formation once
//! the first stars are 30 Myr old, as their disc galaxies show, and the
//! energy given is that of the stars older than the delay within the
//! Poisson noise of the heatings. One core: ~10 s and ~30 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "io/snapshot.hpp"
#include "run_util.hpp"

namespace virial::validation {
namespace {

//! The last value of column `name` at a time <= t.
double at_time(const std::map<std::string, std::vector<double>>& stats, const std::string& name,
               double t) {
  const auto& time = stats.at("time");
  const auto& v = stats.at(name);
  double out = 0;
  for (std::size_t k = 0; k < time.size() && time[k] <= t; ++k) out = v[k];
  return out;
}

TEST(DiskFeedback, SupernovaeSuppressStarFormationWithTheirWholeEnergy) {
  const std::string dir = fresh_dir("disk_feedback");
  ASSERT_EQ(
      virial("ic disk --n-halo 5000 --n-disk 2500 --n-gas 1250 --seed 1 -o " + dir + "/ics.h5"), 0);
  // The cooling's step limit is off: the update is sub-cycled, and heated gas
  // cooling through 1e5 K would take steps of 200 yr.
  const std::string common =
      "run " + source_path("examples/disk-galaxy/params.toml") + " --set ic.file=" + dir +
      "/ics.h5 --set time.t_end=0.125 --set output.interval=0.125 "
      "--set gravity.softening=0.2 --set star_formation.model=\\\"schmidt\\\" "
      "--set cooling.timestep_fraction=0 --threads 1 --out " +
      dir;
  ASSERT_EQ(virial(common + "/none"), 0);
  ASSERT_EQ(virial(common + "/feedback --set feedback.enabled=true"), 0);
  const auto none = read_statistics(dir + "/none/statistics.txt");
  const auto fb = read_statistics(dir + "/feedback/statistics.txt");
  // The star-formation rates over the last 50 Myr (0.075 .. 0.125).
  auto rate = [&](const std::map<std::string, std::vector<double>>& s) {
    return at_time(s, "M_stars", 0.125) - at_time(s, "M_stars", 0.075);
  };
  const double ratio = rate(fb) / rate(none);
  // The energy of the stars older than the delay (30 Myr = 0.03068 time
  // units) at the end: 1.736e49 erg per solar mass, in Msun (km/s)^2.
  const double delay = 30 * 3.15576e13 / (3.085678e21 / 1e5);
  const double e_per_msun = 1.736e49 / 1.98841e33 / 1e10;
  const double expected = e_per_msun * at_time(fb, "M_stars", 0.125 - delay);
  const double given = at_time(fb, "E_feedback", 1.0);
  // Its Poisson noise: heatings of m_gas Delta u, Delta u of 10^7.5 K for ionised gas.
  const auto ic = io::read_particles<3>(dir + "/ics.h5");
  double m_gas = 0;
  for (std::size_t i = 0; i < ic.store.size(); ++i)
    if (ic.store.type[i] == ParticleType::Gas) m_gas = ic.store.mass[i];
  const double du =
      1.380649e-16 * 3.16228e7 / (2.0 / 3 * (4 / (3 + 5 * 0.76)) * 1.67262192e-24) / 1e10;
  const double sigma = std::sqrt(expected * m_gas * du);
  std::printf(
      "SFR over 73-122 Myr: %.3e with feedback, %.3e without (ratio %.3f); E_feedback "
      "%.4e against %.4e +- %.2e (%.2f sigma, %.0f heatings)\n",
      rate(fb) / 0.05 * 1e-9 / 0.978, rate(none) / 0.05 * 1e-9 / 0.978, ratio, given, expected,
      sigma, (given - expected) / sigma, expected / (m_gas * du));
  // Measured: 2.10 Msun/yr with feedback against 5.29 without, ratio 0.397
  // (at full resolution 0.30). Bound: below 0.6 (feedback that does
  // nothing: 1).
  EXPECT_LT(ratio, 0.6);
  EXPECT_GT(ratio, 0.0);
  // Measured: 2.745e14 against 2.550e14 +- 0.275e14, +0.71 sigma (86
  // heatings). Bound 4 sigma (energy_fraction = 0.5 unaccounted: -5.0
  // sigma).
  EXPECT_LT(std::abs(given - expected), 4 * sigma);
}

}  // namespace
}  // namespace virial::validation
