// `virial ic disk` end to end: GADGET's types 0-3 in the file (the disc in
// /PartType2, the bulge in /PartType3 without AccretionRadius, read back as
// collisionless), the kpc / Msun / km/s /Units, exit status 2 naming the option.
#include <gtest/gtest.h>

#include <string>

#include "../cli_fixture.hpp"
#include "io/snapshot.hpp"

using namespace virial;

namespace {

class DiskCli : public virial::cli_test::CliTest {
 protected:
  DiskCli() : CliTest("ic") {}
};

}  // namespace

TEST_F(DiskCli, WritesGadgetTypesAndPhysicalUnits) {
  std::string out;
  ASSERT_EQ(run("disk --n-halo 3000 --n-disk 2000 --n-gas 1000 --bulge-fraction 0.01 "
                "--n-bulge 500 -o " +
                    path("g.h5"),
                out),
            0)
      << out;
  const io::FileSummary f = io::inspect(path("g.h5"));
  EXPECT_EQ(f.count[0], 1000u);
  EXPECT_EQ(f.count[1], 3000u);
  EXPECT_EQ(f.count[2], 2000u);
  EXPECT_EQ(f.count[3], 500u);
  EXPECT_EQ(f.count_total[2], 2000u);
  const auto l = io::read_particles<3>(path("g.h5"));
  ASSERT_EQ(l.store.size(), 6500u);
  EXPECT_EQ(l.store.count(ParticleType::Gas), 1000u);
  EXPECT_EQ(l.store.count(ParticleType::Collisionless), 5500u);  // no sinks
  EXPECT_DOUBLE_EQ(l.meta.units.length_in_cm, 3.085678e21);
  EXPECT_DOUBLE_EQ(l.meta.units.mass_in_g, 1.989e33);
  EXPECT_DOUBLE_EQ(l.meta.units.velocity_in_cm_per_s, 1e5);
  double m = 0;
  for (double x : l.store.mass) m += x;
  EXPECT_GT(m, 1e12);  // Msun: M200 = 1.36e12 for V200 = 160 km/s
  EXPECT_LT(m, 1.36e12);
  EXPECT_NE(out.find("Springel, Di Matteo & Hernquist"), std::string::npos) << out;
}

TEST_F(DiskCli, BadOptionsExitTwoNamingThem) {
  std::string out;
  EXPECT_EQ(run("disk --n 2000 --disk-fraction 1.5 -o " + path("x.h5"), out), 2);
  EXPECT_NE(out.find("--disk-fraction"), std::string::npos) << out;
  EXPECT_EQ(run("disk --n 2000 --gas-fraction 0 --n-gas 100 -o " + path("x.h5"), out), 2);
  EXPECT_NE(out.find("--n-gas"), std::string::npos) << out;
  EXPECT_EQ(run("disk --n 2000 --n-halo -5 -o " + path("x.h5"), out), 2);
  EXPECT_NE(out.find("--n-halo"), std::string::npos) << out;
  EXPECT_EQ(run("disk --grid 16 -o " + path("x.h5"), out), 2);
  EXPECT_NE(out.find("--grid"), std::string::npos) << out;
  EXPECT_EQ(run("plummer --v200 100 -o " + path("x.h5"), out), 2);
  EXPECT_NE(out.find("--v200"), std::string::npos) << out;
}

TEST_F(DiskCli, HelpListsTheOptionsWithDefaults) {
  std::string out;
  ASSERT_EQ(run("--help", out), 0);
  for (const char* s : {"disk", "--v200 ", "[160]", "--concentration", "--spin", "--gas-fraction",
                        "--n-bulge", "--scale-length", "--temperature", "[10000]"})
    EXPECT_NE(out.find(s), std::string::npos) << s;
}
