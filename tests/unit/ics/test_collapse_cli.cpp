// `virial ic turbulent-sphere` and `virial ic boss-bodenheimer` end to end:
// the files, the Boss-Bodenheimer /Units, exit status 2 naming the option.
#include <gtest/gtest.h>

#include <string>

#include "../cli_fixture.hpp"
#include "io/snapshot.hpp"

using namespace virial;

namespace {

class CollapseCli : public virial::cli_test::CliTest {
 protected:
  CollapseCli() : CliTest("ic") {}
};

}  // namespace

TEST_F(CollapseCli, BossBodenheimerHasPhysicalUnits) {
  std::string out;
  ASSERT_EQ(run("boss-bodenheimer --n 3000 -o " + path("bb.h5"), out), 0) << out;
  const auto l = io::read_particles<3>(path("bb.h5"));
  EXPECT_DOUBLE_EQ(l.meta.units.length_in_cm, 1e16);
  EXPECT_DOUBLE_EQ(l.meta.units.mass_in_g, 1.989e33);
  EXPECT_DOUBLE_EQ(l.meta.units.velocity_in_cm_per_s, 1e5);
  double m = 0;
  for (double x : l.store.mass) m += x;
  EXPECT_NEAR(m, 1.0, 1e-12);  // 1 Msun
  EXPECT_NE(out.find("Burkert & Bodenheimer"), std::string::npos) << out;
}

TEST_F(CollapseCli, TurbulentSphereOptionsAndErrors) {
  std::string out;
  ASSERT_EQ(run("turbulent-sphere --n 2000 --grid 16 --mode solenoidal --virial-ratio 0.5 "
                "--power-index 3 --radius 2 --mass 3 -o " +
                    path("t.h5"),
                out),
            0)
      << out;
  const auto l = io::read_particles<3>(path("t.h5"));
  double m = 0;
  for (double x : l.store.mass) m += x;
  EXPECT_NEAR(m, 3.0, 1e-12);
  EXPECT_EQ(run("turbulent-sphere --mode helical -o " + path("x.h5"), out), 2);
  EXPECT_NE(out.find("--mode"), std::string::npos) << out;
  EXPECT_EQ(run("turbulent-sphere --amplitude 0.2 -o " + path("x.h5"), out), 2);
  EXPECT_NE(out.find("--amplitude"), std::string::npos) << out;
  EXPECT_EQ(run("boss-bodenheimer --power-index 3 -o " + path("x.h5"), out), 2);
  EXPECT_NE(out.find("--power-index"), std::string::npos) << out;
}
