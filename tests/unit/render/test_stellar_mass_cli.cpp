//! `virial render --quantity stellar-mass` as a user runs it: Msun pc^-2 with
//! physical /Units, no star dots on the stellar map, exit status 2 with the
//! file and the fix for snapshots without stars and for --slice.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../cli_fixture.hpp"
#include "io/hdf5_util.hpp"
#include "star_test_util.hpp"

namespace virial::render {
namespace {

class StellarMassCli : public cli_test::CliTest {
 protected:
  StellarMassCli() : CliTest("render") {}
};

// A periodic 8^3 lattice of stars of total mass 1 in a box of side 10, with
// /Units kpc, 1e10 Msun, km/s: Sigma = 1e10 Msun / (1e4 pc)^2 = 100 Msun
// pc^-2 on average over the box (ToCGS = 1e10 x 1e-6 = 1e4 Msun pc^-2 per
// code unit by hand). Measured mean 100 x (1 + 2.3e-6): every star's mass
// on the map once, to the midpoint rule's error at h = 2 a = 8 pixels
// (docs/render.md); bound 1e-4. The gas map of the same file marks the 512
// stars as dots; the stellar map does not.
TEST_F(StellarMassCli, MsunPerSquareParsecAndNoStarDots) {
  test::Stars s;
  const double L = 10.0, a = L / 8;
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        s.pos.emplace_back((x + 0.5) * a, (y + 0.5) * a, (z + 0.5) * a);
        s.mass.push_back(1.0 / 512);
      }
  const std::string snap = path("lattice.h5"), map = path("map.h5");
  test::write_stars(snap, s, Box<3>::cubic(L), UnitSystem{3.085678e21, 1.989e43, 1e5});
  std::string out;
  ASSERT_EQ(
      run(snap + " -o " + path("stars.png") + " --quantity stellar-mass --pixels 32 --map " + map,
          out),
      0)
      << out;
  EXPECT_NE(out.find("stellar-mass projection"), std::string::npos) << out;
  EXPECT_NE(out.find("Msun pc^-2"), std::string::npos) << out;
  EXPECT_EQ(out.find("marks"), std::string::npos) << out;

  io::h5::Handle f = io::h5::open_readonly(map);
  ASSERT_TRUE(f.valid());
  io::h5::Handle ds(H5Dopen2(f.get(), "Map", H5P_DEFAULT));
  ASSERT_TRUE(ds.valid());
  EXPECT_EQ(io::h5::read_attr_string(ds.get(), "Units").value_or(""), "Msun pc^-2");
  EXPECT_EQ(io::h5::read_attr_string(ds.get(), "Quantity").value_or(""), "stellar-mass");
  const double to_unit = io::h5::read_attr_doubles(ds.get(), "ToCGS").value().at(0);
  EXPECT_NEAR(to_unit / 1e4, 1.0, 1e-12);
  std::vector<double> values(32 * 32);
  io::h5::read_dataset(f.get(), "Map", H5T_NATIVE_DOUBLE, values.data());
  double mean = 0;
  for (double v : values) mean += v * to_unit / values.size();
  EXPECT_NEAR(mean / 100.0, 1.0, 1e-4) << mean;

  ASSERT_EQ(run(snap + " -o " + path("gas.png") + " --pixels 32", out), 0) << out;
  EXPECT_NE(out.find("512 sink/star marks"), std::string::npos) << out;
}

TEST_F(StellarMassCli, NoStarsAndSliceExitTwoNamingTheFileAndTheFix) {
  const std::string gas_only = path("gas_only.h5"), stars = path("stars.h5");
  test::write_stars(gas_only, test::Stars{});
  test::Stars s;
  test::add_cluster(s, 100, Vec<3>(0, 0, 0), 1.0, 1.0, 3);
  test::write_stars(stars, s);
  std::string out;
  EXPECT_EQ(run(gas_only + " -o " + path("x.png") + " --quantity stellar-mass", out), 2) << out;
  EXPECT_NE(out.find("gas_only.h5"), std::string::npos) << out;
  EXPECT_NE(out.find("has no stars (PartType4)"), std::string::npos) << out;
  EXPECT_NE(out.find("--quantity column-density"), std::string::npos) << out;
  EXPECT_EQ(run(stars + " -o " + path("x.png") + " --quantity stellar-mass --slice", out), 2)
      << out;
  EXPECT_NE(out.find("stars.h5"), std::string::npos) << out;
  EXPECT_NE(out.find("stellar-mass is a projection"), std::string::npos) << out;
  EXPECT_NE(out.find("drop --slice"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(path("x.png")));
}

}  // namespace
}  // namespace virial::render
