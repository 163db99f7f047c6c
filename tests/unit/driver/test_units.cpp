//! [units] (docs/interface.md "Units"): Newton's G in the given units, the
//! cosmological H0, G given twice, incomplete sections, and the IC file's
//! /Units adopted or checked by `virial run`.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../cli_fixture.hpp"
#include "core/errors.hpp"
#include "core/units_params.hpp"
#include "driver/params_file.hpp"

namespace virial::driver {
namespace {

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

std::string error_of(const std::string& text) {
  try {
    parse_params_text(text, "p.toml", "");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kGadgetUnits =
    "[units]\nlength_in_cm = 3.085678e21\nmass_in_g = 1.989e43\nvelocity_in_cm_per_s = 1e5\n";

TEST(Units, NewtonsConstantInGadgetUnits) {
  const UnitSystem u{3.085678e21, 1.989e43, 1e5};
  // G M / (L V^2) by hand: 6.6743e-8 * 1.989e43 / (3.085678e21 * 1e10) = 43021.93
  EXPECT_NEAR(u.gravitational_constant(), 43021.93, 0.01);
  // 100 km/s/Mpc in km/s per kpc: 0.1.
  EXPECT_NEAR(u.hubble_100(), 0.1, 1e-15);
  // cgs: G itself, and H0 / h = 3.2408e-18 / s.
  EXPECT_DOUBLE_EQ(UnitSystem{}.gravitational_constant(), 6.6743e-8);
  EXPECT_NEAR(UnitSystem{}.hubble_100(), 3.24078e-18, 1e-22);
}

TEST(Units, GivenUnitsSetG) {
  const RunParams p = parse_params_text(kGadgetUnits, "p.toml", "");
  EXPECT_TRUE(p.units.given());
  EXPECT_NEAR(p.gravity.G, 43021.93, 0.01);
  // Without [units] G is the key's.
  EXPECT_EQ(parse_params_text("[gravity]\nG = 2.5\n", "p.toml", "").gravity.G, 2.5);
  // The round trip keeps G derived (params-used.toml does not give it).
  const std::string text = to_toml(p);
  EXPECT_HAS(text, "# G = ");
  const RunParams q = parse_params_text(text, "round trip", "");
  EXPECT_EQ(q.gravity.G, p.gravity.G);
  EXPECT_EQ(to_toml(q), text);
}

TEST(Units, GravityGTogetherWithUnitsIsAnError) {
  const std::string msg = error_of(std::string(kGadgetUnits) + "[gravity]\nG = 1.0\n");
  EXPECT_HAS(msg, "gravity.G");
  EXPECT_HAS(msg, "[units]");
  try {
    parse_params_text(kGadgetUnits, "p.toml", "", {"gravity.G=1"});
    ADD_FAILURE() << "--set gravity.G with [units] was accepted";
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()), "gravity.G");
  }
}

TEST(Units, AllThreeOrNone) {
  const std::string msg = error_of("[units]\nlength_in_cm = 3.085678e21\n");
  EXPECT_HAS(msg, "units.mass_in_g");
  EXPECT_HAS(msg, "units.velocity_in_cm_per_s");
  EXPECT_HAS(error_of("[units]\nlength_in_cm = -1\n"), "units.length_in_cm");
}

TEST(Units, Agreement) {
  UnitsParams u;
  u.length_in_cm = 3.085678e21, u.mass_in_g = 1.989e43, u.velocity_in_cm_per_s = 1e5;
  EXPECT_NO_THROW(check_units_agree(u, {3.085678e21, 1.989e43, 1e5}, "IC file 'x'"));
  try {
    check_units_agree(u, {3.085678e24, 1.989e43, 1e5}, "IC file 'x'");
    ADD_FAILURE() << "different units accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_HAS(m, "IC file 'x'");
    EXPECT_HAS(m, "3.085678e+24");
    EXPECT_HAS(m, "units.length_in_cm = 3.085678e+21");
  }
}

// `virial run` on an IC file with physical /Units (GADGET units, as `virial
// ic cosmo` writes them).
class UnitsRun : public cli_test::CliTest {
 protected:
  UnitsRun() : CliTest("") {}
  void SetUp() override {
    CliTest::SetUp();
    if (IsSkipped()) return;
    std::string out;
    ASSERT_EQ(
        run("ic cosmo --grid 8 --box 8 --omega-m 1 --omega-lambda 0 --h 0.5 -o " + path("ic.h5"),
            out),
        0)
        << out;
  }
  int run_with(const std::string& extra, std::string& out) {
    std::ofstream(path("p.toml")) << "[ic]\nfile = \"ic.h5\"\n[hydro]\nenabled = false\n"
                                  << "[gravity]\nsoftening = 20\n"
                                  << extra;
    return run("run " + path("p.toml") + " --out " + path("out"), out);
  }
};

TEST_F(UnitsRun, GivenGWithPhysicalIcUnitsIsAnError) {
  std::string out;
  EXPECT_EQ(run_with("G = 1.0\n", out), 2) << out;
  EXPECT_HAS(out, "gravity.G = 1.0");
  EXPECT_HAS(out, "3.085678e+21");
}

TEST_F(UnitsRun, DisagreeingUnitsAreAnError) {
  std::string out;
  EXPECT_EQ(run_with("[units]\nlength_in_cm = 3.085678e24\nmass_in_g = 1.989e43\n"
                     "velocity_in_cm_per_s = 1e5\n",
                     out),
            2)
      << out;
  EXPECT_HAS(out, "ic.h5");
  EXPECT_HAS(out, "units.length_in_cm = 3.085678e+24");
}

}  // namespace
}  // namespace virial::driver
