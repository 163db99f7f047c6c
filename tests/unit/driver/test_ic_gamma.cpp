// hydro.gamma against the adiabatic index an IC file was written with (the
// unit exponents of its PartType0/Entropy, docs/interface.md "IC files"):
// adopted when not given (and said), kept with a warning when given and
// different, silent when they agree.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "../cli_fixture.hpp"

namespace virial::driver {
namespace {

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

class IcGamma : public cli_test::CliTest {
 protected:
  IcGamma() : CliTest("") {}
  void SetUp() override {
    CliTest::SetUp();
    if (IsSkipped()) return;
    std::string out;
    ASSERT_EQ(run("ic sod --dim 1 --n 90 --gamma 1.4 -o " + path("ic.h5"), out), 0) << out;
  }
  int run_with(const std::string& hydro, std::string& out) {
    std::ofstream(path("p.toml")) << "[ic]\nfile = \"ic.h5\"\n[time]\nt_end = 0.001\n"
                                  << "[gravity]\nenabled = false\n[hydro]\n"
                                  << hydro;
    return run("run " + path("p.toml") + " --out " + path("out") + " --overwrite", out);
  }
  std::string used() const {
    std::ifstream in(path("out/params-used.toml"));
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
};

TEST_F(IcGamma, AdoptedWhenNotGiven) {
  std::string out;
  ASSERT_EQ(run_with("", out), 0) << out;
  EXPECT_HAS(out, "hydro.gamma = 1.4 from the IC file");
  EXPECT_HAS(used(), "gamma = 1.4");
}

TEST_F(IcGamma, AGivenOneThatDiffersIsKeptWithAWarning) {
  std::string out;
  ASSERT_EQ(run_with("gamma = 1.6666667\n", out), 0) << out;
  EXPECT_HAS(out, "virial: warning: hydro.gamma = 1.6666667");
  EXPECT_HAS(out, "written for gamma = 1.4");
  EXPECT_HAS(out, "by the factor 1.6667");
  EXPECT_HAS(used(), "gamma = 1.6666667");
}

TEST_F(IcGamma, AgreeingIsSilent) {
  std::string out;
  ASSERT_EQ(run_with("gamma = 1.4\n", out), 0) << out;
  EXPECT_EQ(out.find("hydro.gamma"), std::string::npos) << out;
}

}  // namespace
}  // namespace virial::driver
