// The run's warnings about smoothing lengths a density pass had to limit
// (driver/run.cpp LimitReport): a periodic box too small for its neighbour
// number caps every h at half the box, which the run must say, naming the
// key that fixes it.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../cli_fixture.hpp"

namespace virial::driver {
namespace {

class DensityLimits : public cli_test::CliTest {
 protected:
  DensityLimits() : CliTest("") {}
};

TEST_F(DensityLimits, CappedSmoothingLengthsInAPeriodicBoxAreReported) {
  // 64 particles cannot give 200 neighbours within half the box: all 64 are
  // capped (measured: "for 64 gas particles" at the first step, and in the
  // closing summary). With n_ngb = 20 no particle is capped and nothing is
  // said. Mutation: dropping the report, or reporting n_floored instead,
  // fails the first run's checks.
  std::string out;
  ASSERT_EQ(run("ic uniform --dim 3 --n 64 -o " + path("u.h5"), out), 0) << out;
  auto params = [&](int n_ngb, const std::string& dir) {
    const std::string file = path("p" + std::to_string(n_ngb) + ".toml");
    std::ofstream(file) << "[ic]\nfile = \"" << path("u.h5") << "\"\n[time]\nt_end = 0.01\n"
                        << "[output]\ndir = \"" << path(dir) << "\"\ninterval = 0.01\n"
                        << "[hydro]\nkernel = \"wendland-c4\"\nn_ngb = " << n_ngb
                        << "\n[gravity]\nenabled = false\n";
    return file;
  };
  ASSERT_EQ(run("run " + params(200, "coarse"), out), 0) << out;
  EXPECT_NE(out.find("warning: the smoothing length was capped at half the periodic box for 64 "
                     "gas particles"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("hydro.n_ngb"), std::string::npos) << out;
  EXPECT_NE(out.find("capped at half the periodic box for up to 64 gas particles"),
            std::string::npos)
      << out;
  ASSERT_EQ(run("run " + params(20, "fine"), out), 0) << out;
  EXPECT_EQ(out.find("capped"), std::string::npos) << out;
}

}  // namespace
}  // namespace virial::driver
