#pragma once
//! The shock of a Sedov blast measured from a snapshot (shared by the Sedov
//! validation problems).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "io/snapshot.hpp"
#include "run_util.hpp"

namespace virial::validation {

struct Blast {
  double time, radius, peak_density;
  double
      peak_radius;  //!< centre of the densest bin (the exact solution's density peaks at the shock)
};

//! Radially binned density about the box centre; the shock radius is where
//! the outer flank of the binned profile falls to halfway between its peak
//! and the ambient density (the middle of the SPH-smoothed jump).
inline Blast measure_blast(const std::string& snapshot, const std::string& profile_csv) {
  auto snap = io::read_particles<3>(snapshot);
  const auto& s = snap.store;
  const Vec<3> centre = snap.box.size / 2;
  const double r_max = 0.5 * snap.box.size.minCoeff();
  const int nbins = 50;
  std::vector<double> sum(nbins, 0), count(nbins, 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = snap.box.separation(s.pos[i], centre).norm();
    const int b = static_cast<int>(r / r_max * nbins);
    if (b < nbins) {
      sum[b] += s.rho[i];
      count[b] += 1;
    }
  }
  std::ofstream csv(profile_csv);
  csv << "# r rho_mean (t = " << snap.meta.time << ")\n";
  int peak = 0;
  std::vector<double> rho(nbins, 0);
  for (int b = 0; b < nbins; ++b) {
    rho[b] = count[b] > 0 ? sum[b] / count[b] : 0;
    if (rho[b] > rho[peak]) peak = b;
    csv << (b + 0.5) * r_max / nbins << " " << rho[b] << "\n";
  }
  const double half = 0.5 * (rho[peak] + 1.0);
  double radius = r_max;
  for (int b = peak; b + 1 < nbins; ++b) {
    if (rho[b + 1] < half) {
      const double r0 = (b + 0.5) * r_max / nbins, r1 = (b + 1.5) * r_max / nbins;
      radius = r0 + (r1 - r0) * (rho[b] - half) / (rho[b] - rho[b + 1]);
      break;
    }
  }
  return {snap.meta.time, radius, rho[peak], (peak + 0.5) * r_max / nbins};
}

//! Measures the blast of `snapshot` (profile into `profile_csv`) and checks
//! it against the similarity solution R = 1.15167 (E t^2 / rho)^(1/5) (E =
//! rho = 1) within 5 % (R ~ E^(1/5): the blast's energy wrong by 25 % moves
//! R by 5 %), and a density jump between 1.8 and the strong-shock limit 4
//! (+10 %).
inline void check_blast(const std::string& snapshot, const std::string& profile_csv) {
  const Blast b = measure_blast(snapshot, profile_csv);
  const double exact = 1.15167 * std::pow(b.time * b.time, 0.2);
  std::printf(
      "t = %.3f: shock radius %.4f (similarity %.4f, %+.1f %%), peak density %.2f "
      "(strong-shock limit 4)\n",
      b.time, b.radius, exact, 100 * (b.radius / exact - 1), b.peak_density);
  EXPECT_NEAR(b.radius / exact, 1.0, 0.05);
  EXPECT_GT(b.peak_density, 1.8) << "a blast with no density jump is not a shock";
  EXPECT_LT(b.peak_density, 4.4) << "above the strong-shock limit";
}

//! Runs examples/sedov/params.toml with `options` on the blast of `virial ic
//! sedov --n 32768 --seed 1`, into dir/out, and returns the largest
//! |E_tot / E_tot(0) - 1| of its statistics.txt (printed after `label`;
//! -1 when the run did not start: a failure has been recorded).
inline double run_sedov_blast(const std::string& dir, const std::string& options,
                              const char* label) {
  EXPECT_EQ(virial("ic sedov --n 32768 --seed 1 -o " + dir + "/ics.h5"), 0);
  EXPECT_EQ(virial("run " + source_path("examples/sedov/params.toml") + " --set ic.file=" + dir +
                   "/ics.h5 --out " + dir + "/out " + options),
            0);
  auto stats = read_statistics(dir + "/out/statistics.txt");
  const auto& e_tot = stats["E_tot"];
  EXPECT_GT(e_tot.size(), 10u);
  if (e_tot.empty()) return -1;
  double max_err = 0;
  for (double e : e_tot) max_err = std::max(max_err, std::abs(e / e_tot[0] - 1));
  std::printf("%s: E_tot(0) = %.6f, max |dE/E| = %.3e over %zu steps\n", label, e_tot[0], max_err,
              e_tot.size() - 1);
  return max_err;
}

}  // namespace virial::validation
