//! `virial run` with [cosmology] (docs/interface.md "Cosmology"): the keys
//! that are errors there, the IC header's cosmology and total mass checked
//! against [cosmology], and a short run's outputs: header Time = a exactly at
//! the requested redshifts, Redshift, Omega0 / OmegaLambda / HubbleParam,
//! GADGET's sqrt(a) dx/dt velocities, the a and z columns of statistics.txt.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "../cli_fixture.hpp"
#include "core/errors.hpp"
#include "driver/cosmological_run.hpp"
#include "driver/params_file.hpp"
#include "driver/statistics_log.hpp"
#include "io/snapshot.hpp"

namespace virial::driver {
namespace {

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

TEST(CosmologyParams, TimeEndAndIntervalAreErrors) {
  for (const char* key : {"[time]\nt_end = 1.0\n", "[output]\ninterval = 0.1\n"}) {
    try {
      parse_params_text(std::string("[cosmology]\nenabled = true\n") + key, "p.toml", "");
      ADD_FAILURE() << key << " accepted";
    } catch (const InputError& e) {
      EXPECT_HAS(std::string(e.what()), "cosmological runs");
    }
  }
  // Without cosmology they are fine; with it the round trip does not give them.
  EXPECT_NO_THROW(parse_params_text("[time]\nt_end = 1.0\n", "p.toml", ""));
  const RunParams p = parse_params_text("[cosmology]\nenabled = true\n", "p.toml", "");
  EXPECT_NO_THROW(parse_params_text(to_toml(p), "round trip", ""));
}

class CosmoRun : public cli_test::CliTest {
 protected:
  CosmoRun() : CliTest("") {}
  void SetUp() override {
    CliTest::SetUp();
    if (IsSkipped()) return;
    std::string out;
    ASSERT_EQ(run("ic cosmo --grid 8 --box 16 --z-start 19 --omega-m 0.3 --omega-lambda 0.7 "
                  "--h 0.7 -o " +
                      path("ic.h5"),
                  out),
              0)
        << out;
  }
  int run_with(const std::string& cosmology, std::string& out, const std::string& ic = "ic.h5",
               const std::string& gravity = "softening = 50.0\n") {
    std::ofstream(path("p.toml")) << "[ic]\nfile = \"" << ic << "\"\n[time]\nz_end = 9.0\n"
                                  << "[output]\nredshifts = [14.0]\n[hydro]\nenabled = false\n"
                                  << "[gravity]\n"
                                  << gravity << "[cosmology]\nenabled = true\n"
                                  << cosmology;
    return run("run " + path("p.toml") + " --out " + path("out") + " --overwrite", out);
  }
};

TEST_F(CosmoRun, HeaderMismatchIsAnError) {
  std::string out;
  EXPECT_EQ(run_with("omega_m = 0.25\nomega_lambda = 0.7\nh = 0.7\n", out), 2) << out;
  EXPECT_HAS(out, "Omega0 = 0.3");
  EXPECT_HAS(out, "omega_m = 0.25");
  EXPECT_EQ(run_with("omega_m = 0.3\nomega_lambda = 0.7\nh = 0.5\n", out), 2) << out;
  EXPECT_HAS(out, "HubbleParam = 0.7");
}

TEST_F(CosmoRun, MassMismatchIsAnError) {
  // The IC's mass is Omega_m = 0.3's; a file without header cosmology and a
  // different omega_m is caught by the mass check.
  std::string out;
  auto ic = io::read_particles<3>(path("ic.h5"));
  ic.meta.omega0 = 0;
  io::write_snapshot<3>(path("bare.h5"), ic.store, ic.box, ic.meta);
  EXPECT_EQ(run_with("omega_m = 0.5\nomega_lambda = 0.5\nh = 0.7\n", out, "bare.h5"), 2) << out;
  EXPECT_HAS(out, "total mass");
  EXPECT_HAS(out, "cosmology.omega_m = 0.5");
}

TEST_F(CosmoRun, SofteningFromTheHeaderWhenNotGiven) {
  // `ic cosmo --grid 8 --box 16` writes Softening = 16000 / 8 / 40 = 50
  // (kpc/h): a run without gravity.softening takes it (not the 0.04 default),
  // says so and records it in params-used.toml and the snapshots.
  const std::string lcdm = "omega_m = 0.3\nomega_lambda = 0.7\nh = 0.7\n";
  std::string out;
  ASSERT_EQ(run_with(lcdm, out, "ic.h5", ""), 0) << out;
  EXPECT_HAS(out, "gravity.softening = 50.0 (comoving) from the IC file's header Softening");
  std::ifstream used(path("out/params-used.toml"));
  const std::string toml((std::istreambuf_iterator<char>(used)), std::istreambuf_iterator<char>());
  EXPECT_HAS(toml, "softening = 50");
  EXPECT_EQ(io::read_particles<3>(path("out/snapshot_0001.h5")).meta.softening, 50.0);
  // A given key wins, silently.
  ASSERT_EQ(run_with(lcdm, out, "ic.h5", "softening = 40.0\n"), 0) << out;
  EXPECT_EQ(out.find("header Softening"), std::string::npos) << out;
  // No key and no header: an input error naming the key.
  auto ic = io::read_particles<3>(path("ic.h5"));
  ic.meta.softening = 0;
  io::write_snapshot<3>(path("bare.h5"), ic.store, ic.box, ic.meta);
  EXPECT_EQ(run_with(lcdm, out, "bare.h5", ""), 2) << out;
  EXPECT_HAS(out, "a cosmological run needs gravity.softening");
  EXPECT_HAS(out, "bare.h5");
}

TEST_F(CosmoRun, IcAndRunWriteOnePressure) {
  // `ic cosmo` with gas and a run from it write Pressure in one convention,
  // the comoving A rho_c^gamma with a-scale exponent -3 gamma (a
  // physical P under that name would differ by a^(3 gamma) = 3e-7 at z =
  // 19). Measured agreement 1e-16 in both files; bound 1e-12.
  std::string out;
  ASSERT_EQ(run("ic cosmo --grid 8 --box 16 --z-start 19 --omega-m 0.3 --omega-lambda 0.7 "
                "--omega-b 0.05 --h 0.7 -o " +
                    path("gas.h5"),
                out),
            0)
      << out;
  std::ofstream(path("g.toml")) << "[ic]\nfile = \"gas.h5\"\n[time]\nz_end = 18.0\n"
                                << "[cosmology]\nenabled = true\nomega_m = 0.3\n"
                                << "omega_lambda = 0.7\nomega_b = 0.05\nh = 0.7\n";
  ASSERT_EQ(run("run " + path("g.toml") + " --out " + path("gout"), out), 0) << out;
  for (const char* file : {"gas.h5", "gout/snapshot_0000.h5"}) {
    SCOPED_TRACE(file);
    const auto f = io::read_particles<3>(path(file));
    double worst = 0;
    std::size_t n_gas = 0;
    for (std::size_t i = 0; i < f.store.size(); ++i) {
      if (f.store.type[i] != ParticleType::Gas) continue;
      ++n_gas;
      const double p = f.store.entropy[i] * std::pow(f.store.rho[i], f.meta.gamma);
      worst = std::max(worst, std::abs(f.store.pressure[i] / p - 1));
    }
    EXPECT_EQ(n_gas, 512u);
    EXPECT_LT(worst, 1e-12);
    EXPECT_EQ(io::scale_exponents("Pressure", Dimensions{-1, 1, -2}, f.meta).a, -3 * f.meta.gamma);
  }
}

TEST_F(CosmoRun, OutputsAtTheRedshiftsInGadgetConventions) {
  std::string out;
  ASSERT_EQ(run_with("omega_m = 0.3\nomega_lambda = 0.7\nh = 0.7\n", out), 0) << out;
  // The messages name the redshift; no |dE/E|, which comoving runs do not conserve.
  EXPECT_HAS(out, "at a = 0.1, z = 9 (step");
  EXPECT_EQ(out.find("dE/E"), std::string::npos) << out;
  const auto ic = io::read_particles<3>(path("ic.h5"));
  const auto s0 = io::read_particles<3>(path("out/snapshot_0000.h5"));
  const auto s1 = io::read_particles<3>(path("out/snapshot_0001.h5"));
  const auto s2 = io::read_particles<3>(path("out/snapshot_0002.h5"));
  EXPECT_DOUBLE_EQ(s1.meta.time, 1.0 / 15.0);
  EXPECT_DOUBLE_EQ(s2.meta.time, 0.1);
  EXPECT_NEAR(s2.meta.redshift, 9.0, 1e-12);
  EXPECT_EQ(s2.meta.omega0, 0.3);
  EXPECT_EQ(s2.meta.omega_lambda, 0.7);
  EXPECT_EQ(s2.meta.hubble_param, 0.7);
  EXPECT_DOUBLE_EQ(s2.meta.units.length_in_cm, 3.085678e21);
  // Snapshot 0 has the IC's velocities back in sqrt(a) dx/dt (converted to
  // p = a^2 dx/dt and back: round-off only).
  double max_dv = 0, max_v = 0, e_kin = 0;
  for (std::size_t i = 0; i < s0.store.size(); ++i)
    for (std::size_t j = 0; j < ic.store.size(); ++j)
      if (ic.store.id[j] == s0.store.id[i]) {
        max_dv = std::max(max_dv, (s0.store.vel[i] - ic.store.vel[j]).norm());
        max_v = std::max(max_v, ic.store.vel[j].norm());
      }
  EXPECT_LT(max_dv, 1e-12 * max_v);
  // The first row's E_kin is sum 1/2 m (p / a)^2 with p = a^1.5 v of the
  // file's v = sqrt(a) dx/dt: sum 1/2 m a v^2 at a = 1/20 (a^1 both ways
  // would give 20 times this; measured agreement 1e-16, bound 1e-12).
  for (std::size_t j = 0; j < ic.store.size(); ++j)
    e_kin += 0.5 * ic.store.mass[j] * ic.meta.time * ic.store.vel[j].squaredNorm();
  EXPECT_DOUBLE_EQ(ic.meta.time, 0.05);
  std::ifstream st(path("out/statistics.txt"));
  std::string header, units, first, last, line;
  std::getline(st, header);
  std::getline(st, units);
  std::getline(st, first);
  while (std::getline(st, line)) last = line;
  EXPECT_HAS(header, " a z");
  {
    std::istringstream row(first);
    double step = -1, t = 0, dt = 0, kin = 0;
    row >> step >> t >> dt >> kin;
    EXPECT_EQ(step, 0);
    EXPECT_NEAR(kin, e_kin, 1e-12 * e_kin);
  }
  // The units line: one token per column, the code units per h, what time is.
  EXPECT_EQ(units.rfind("# units: - T T E E E E P P P J J J s - - -;", 0), 0u) << units;
  EXPECT_HAS(units, "L = 3.085678e+21 cm/h");
  EXPECT_HAS(units, "time is cosmic time since a = 0");
  std::istringstream row(last);
  std::vector<double> v;
  for (double x; row >> x;) v.push_back(x);
  ASSERT_GE(v.size(), 2u);
  EXPECT_DOUBLE_EQ(v[v.size() - 2], 0.1);
  EXPECT_NEAR(v.back(), 9.0, 1e-12);
  // time is cosmic time: 2 / (3 H0 sqrt(OL)) asinh(sqrt(OL / Om) a^1.5) with H0 = 0.1.
  const double t =
      2.0 / (3.0 * 0.1 * std::sqrt(0.7)) * std::asinh(std::sqrt(0.7 / 0.3) * std::pow(0.1, 1.5));
  EXPECT_NEAR(v[1], t, 1e-9 * t);
}

TEST(CosmologyConversions, SnapshotVelocitiesAreSqrtADxDt) {
  // p = a^2 dx/dt = a^1.5 (sqrt(a) dx/dt): at a = 0.25 the snapshot's velocity
  // is p / 0.125 = 8 p (hand value; a^1 would give 4 p). The acceleration is
  // the physical peculiar g / a^2 + f_sph a^(2 - 3 gamma_c): 16 g and, for
  // gamma_c = 7/5, 0.25^-2.2 = 21.11212657 f_sph.
  ParticleStore<3> s;
  s.resize(1, false);
  s.vel[0] = Vec<3>(1, -2, 3);
  s.acc_grav[0] = Vec<3>(1, 0, 0);
  s.acc[0] = Vec<3>(1, 2, 0);  // f_sph = (0, 2, 0)
  const ParticleStore<3> out = snapshot_store(s, 0.25, 1.4);
  EXPECT_EQ(out.vel[0], Vec<3>(8, -16, 24));
  EXPECT_DOUBLE_EQ(out.acc[0][0], 16.0);
  EXPECT_NEAR(out.acc[0][1], 2 * 21.11212657, 1e-7);
}

TEST(StatisticsHeader, OneUnitPerColumn) {
  // Newtonian, no [units]: 15 columns; with sinks two more (M, -).
  const std::string plain = statistics_units_header({}, nullptr);
  EXPECT_EQ(plain.rfind("# units: - T T E E E E P P P J J J s -;", 0), 0u) << plain;
  EXPECT_HAS(plain, "in code units");
  EXPECT_EQ(plain.find("cosmic"), std::string::npos);
  UnitSystem u;
  u.length_in_cm = 1e16;
  u.mass_in_g = 1.989e33;
  u.velocity_in_cm_per_s = 1e5;
  const std::string sinks = statistics_units_header({.sinks = true}, &u);
  EXPECT_EQ(sinks.rfind("# units: - T T E E E E P P P J J J s - M -;", 0), 0u) << sinks;
  EXPECT_HAS(sinks, "L = 1e+16 cm, M = 1.989e+33 g, T = 1e+11 s");
}

}  // namespace
}  // namespace virial::driver
