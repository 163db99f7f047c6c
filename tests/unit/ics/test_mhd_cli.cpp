// `virial ic` of the magnetised problems end to end: the field in the files
// (its mass-to-flux ratio recomputed from what was written), the 2D and 3D
// problems, and exit status 2 naming the option.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "../cli_fixture.hpp"
#include "core/units.hpp"
#include "ics/alfven_wave.hpp"
#include "io/snapshot.hpp"

using namespace virial;

namespace {

constexpr double kPi = std::numbers::pi;

class MhdIcCli : public virial::cli_test::CliTest {
 protected:
  MhdIcCli() : CliTest("ic") {}
};

//! (M / Phi)_crit = (0.53 / (3 pi)) sqrt(5 / G), Gaussian units (Mouschovias & Spitzer 1976).
double critical(double G) {
  return 0.53 / (3 * kPi) * std::sqrt(5 / G);
}

//! The one B_z of a file whose every particle carries B = (0, 0, B_z).
double uniform_b_z(const io::Loaded<3>& l) {
  EXPECT_TRUE(l.store.holds(FieldGroup::Magnetic));
  const double bz = l.store.b_field.at(0)[2];
  for (const auto& b : l.store.b_field) EXPECT_EQ(b, Vec<3>(0.0, 0.0, bz));
  return bz;
}

}  // namespace

TEST_F(MhdIcCli, BossBodenheimerFieldHasTheRequestedMassToFlux) {
  std::string out;
  ASSERT_EQ(run("boss-bodenheimer --n 3000 --field 5 -o " + path("bb.h5"), out), 0) << out;
  const auto l = io::read_particles<3>(path("bb.h5"));
  const UnitSystem& u = l.meta.units;
  // B in Gauss: the code's B times sqrt of the pressure unit (the dataset's
  // dimensions L^-1/2 M^1/2 t^-1).
  const double b_gauss = uniform_b_z(l) * u.to_cgs({-0.5, 0.5, -1});
  double m = 0;
  for (double x : l.store.mass) m += x * u.mass_in_g;
  const double phi = b_gauss * kPi * 5e16 * 5e16;  // flux through the cloud, R = 5e16 cm
  const double mu = (m / phi) / critical(kNewtonG_cgs);
  // Measured: B = 1.04061e-4 G (Price & Bate's 1.626e-4 G x (4/5)^2 for R
  // = 5e16 cm), mu = 5 + 3.5e-13 (the round-off of the mass sum); bounds
  // 1e-4 relative and 1e-11.
  std::printf("boss-bodenheimer --field 5: B_z = %.6g G, mu = %.15g\n", b_gauss, mu);
  EXPECT_NEAR(b_gauss, 1.040610e-4, 1e-8);
  EXPECT_NEAR(mu, 5.0, 1e-11);
  EXPECT_NE(out.find("uniform B_z = 0.000104061 G"), std::string::npos) << out;

  ASSERT_EQ(run("boss-bodenheimer --n 3000 -o " + path("plain.h5"), out), 0) << out;
  EXPECT_FALSE(io::read_particles<3>(path("plain.h5")).store.holds(FieldGroup::Magnetic));
}

TEST_F(MhdIcCli, TurbulentSphereFieldInCodeUnits) {
  std::string out;
  ASSERT_EQ(
      run("turbulent-sphere --n 2000 --grid 16 --mass 3 --radius 2 --field 10 -o " + path("t.h5"),
          out),
      0)
      << out;
  const auto l = io::read_particles<3>(path("t.h5"));
  EXPECT_TRUE(l.meta.units.is_code_units());
  // mu_0 = 1: the Gaussian-unit field is sqrt(4 pi) B_code; G = 1.
  const double b_gauss = std::sqrt(4 * kPi) * uniform_b_z(l);
  double m = 0;
  for (double x : l.store.mass) m += x;
  const double mu = (m / (b_gauss * kPi * 2 * 2)) / critical(1.0);
  std::printf("turbulent-sphere --field 10: B_z = %.6g code, mu = %.15g\n", uniform_b_z(l), mu);
  EXPECT_NEAR(mu, 10.0, 1e-11);  // measured: 10 + 5e-13
}

TEST_F(MhdIcCli, MagnetisedTestProblems) {
  std::string out;
  ASSERT_EQ(run("brio-wu --n 5000 -o " + path("bw.h5"), out), 0) << out;
  const auto bw = io::read_particles<3>(path("bw.h5"));
  ASSERT_TRUE(bw.store.holds(FieldGroup::Magnetic));
  for (std::size_t i = 0; i < bw.store.size(); ++i)
    EXPECT_EQ(bw.store.b_field[i], Vec<3>(0.75, bw.store.pos[i][0] < 1 ? 1.0 : -1.0, 0.0));
  EXPECT_DOUBLE_EQ(bw.meta.gamma, 2.0);

  // 1.5D: B_y and v_y off the line, in the file's third columns.
  ASSERT_EQ(run("brio-wu --dim 1 --n 900 -o " + path("bw1.h5"), out), 0) << out;
  EXPECT_EQ(io::inspect(path("bw1.h5")).dimension, 1);
  const auto bw1 = io::read_particles<1>(path("bw1.h5"));
  ASSERT_TRUE(bw1.store.holds(FieldGroup::OutOfPlane));
  for (std::size_t i = 0; i < bw1.store.size(); ++i)
    EXPECT_EQ(bw1.store.b_field[i], Vec3(0.75, bw1.store.pos[i][0] < 1 ? 1.0 : -1.0, 0.0));
  // 2.5D: the Alfven wave's v_z and B_z out of the plane, the exact wave's.
  ASSERT_EQ(run("alfven-wave --dim 2 --n 256 -o " + path("aw2.h5"), out), 0) << out;
  const auto aw2 = io::read_particles<2>(path("aw2.h5"));
  ASSERT_TRUE(aw2.store.holds(FieldGroup::OutOfPlane));
  ASSERT_EQ(aw2.store.size(), 256u);  // 32 spacings x 8
  for (std::size_t i = 0; i < aw2.store.size(); ++i) {
    const auto w = ics::alfven_wave_exact(ics::AlfvenWaveOptions{}, aw2.store.pos[i][0], 0);
    EXPECT_NEAR((aw2.store.b_field[i] - w.b).norm(), 0, 1e-15) << i;
    EXPECT_NEAR(aw2.store.vel_out[i][2] - w.v[2], 0, 1e-15) << i;
    EXPECT_NEAR(aw2.store.vel[i][1] - w.v[1], 0, 1e-15) << i;
  }

  ASSERT_EQ(run("orszag-tang --n 4096 -o " + path("ot.h5"), out), 0) << out;
  EXPECT_EQ(io::inspect(path("ot.h5")).dimension, 2);
  const auto ot = io::read_particles<2>(path("ot.h5"));
  double e_mag = 0;
  for (std::size_t i = 0; i < ot.store.size(); ++i)
    e_mag += ot.store.mass[i] / ot.store.rho[i] * 0.5 * ot.store.b_field[i].squaredNorm();
  EXPECT_NEAR(e_mag, 1 / (8 * kPi), 1e-12);  // B0^2 / 2 over the unit box; measured 3e-17 off

  ASSERT_EQ(run("field-loop --n 2000 -o " + path("fl.h5"), out), 0) << out;
  const auto fl = io::read_particles<2>(path("fl.h5"));
  EXPECT_EQ(fl.box.size, Vec<2>(2.0, 1.0));
  std::size_t inside = 0;
  for (std::size_t i = 0; i < fl.store.size(); ++i) {
    const double b = fl.store.b_field[i].norm();
    const bool in = (fl.store.pos[i] - Vec<2>(1.0, 0.5)).norm() < 0.3;
    inside += in;
    EXPECT_NEAR(b, in ? 1e-3 : 0.0, 1e-18);
  }
  EXPECT_GT(inside, 0u);

  ASSERT_EQ(run("field-loop --dim 3 --n 12288 -o " + path("fl3.h5"), out), 0) << out;
  EXPECT_EQ(io::inspect(path("fl3.h5")).dimension, 3);
  const auto fl3 = io::read_particles<3>(path("fl3.h5"));
  EXPECT_EQ(fl3.store.size(), 12288u);  // 64 x 32 x 6 = 12 k^2, k = 32
  EXPECT_EQ(fl3.box.size, Vec<3>(2.0, 1.0, 6.0 / 32));
}

TEST_F(MhdIcCli, BadInputNamesTheOption) {
  struct Case {
    std::string args, must_name;
  };
  std::string out;
  for (const Case& c : {Case{"brio-wu --dim 2", "--dim 2 is not supported (allowed: 1, 3)"},
                        Case{"alfven-wave --dim 4", "--dim 4 is not allowed (allowed: 1, 2, 3)"},
                        Case{"orszag-tang --n 16", "--n must be at least 25"},
                        Case{"field-loop --glass", "--glass does not apply"},
                        Case{"orszag-tang --dim 2", "--dim does not apply"},
                        Case{"field-loop --dim 1", "--dim 1 is not supported (allowed: 2, 3)"},
                        Case{"boss-bodenheimer --field 0", "--field must be a positive"},
                        Case{"turbulent-sphere --field -3", "--field must be a positive"},
                        Case{"sod --field 5", "--field does not apply"}}) {
    EXPECT_EQ(run(c.args + " -o " + path("bad.h5"), out), 2) << c.args;
    EXPECT_NE(out.find(c.must_name), std::string::npos) << c.args << ": " << out;
  }
  ASSERT_EQ(run("--help", out), 0);
  for (const char* p : {"brio-wu", "orszag-tang", "field-loop", "--field", "none: no field"})
    EXPECT_NE(out.find(p), std::string::npos) << p;
}
