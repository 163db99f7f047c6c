//! TOML parameters: the keys and defaults of docs/parameters.md, overrides, path
//! resolution, round trip through to_toml, every kind of bad input, and
//! docs/parameters.md generated from the one parameter table.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../io/io_test_util.hpp"
#include "core/errors.hpp"
#include "driver/params_file.hpp"

namespace virial::driver {
namespace {

using io::test::TempDir;

std::string write_file(const TempDir& d, const std::string& name, const std::string& text) {
  std::ofstream(d.file(name)) << text;
  return d.file(name);
}

std::string error_of(const std::string& text, std::vector<std::string> ov = {}) {
  try {
    parse_params_text(text, "p.toml", "", ov);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

TEST(Params, InterfaceKeysExistWithTheirDefaults) {
  const RunParams p = parse_params_text("", "empty", "");
  const std::vector<std::pair<std::string, std::string>> keys{{"ic.file", "\"ics/evrard.h5\""},
                                                              {"time.t_end", "3.0"},
                                                              {"output.dir", "\"runs/evrard\""},
                                                              {"output.interval", "0.1"},
                                                              {"hydro.enabled", "true"},
                                                              {"hydro.gamma", "1.6666667"},
                                                              {"hydro.kernel", "\"quintic\""},
                                                              {"hydro.n_ngb", "0.0"},
                                                              {"hydro.alpha", "0.8"},
                                                              {"hydro.courant", "0.15"},
                                                              {"gravity.enabled", "true"},
                                                              {"gravity.G", "1.0"},
                                                              {"gravity.softening", "0.04"},
                                                              {"gravity.theta", "0.5"}};
  for (const auto& [key, value] : keys) {
    RunParams q = p;
    const BoundParam* s = nullptr;
    const std::vector<BoundParam> all = bind(q);
    for (const auto& b : all)
      if (b.name() == key) s = &b;
    ASSERT_NE(s, nullptr) << key;
    EXPECT_EQ(param_value_text(*s->info, s->ref), value) << key;
  }
}

TEST(Params, ParsesValuesAndResolvesIcFileAgainstTheParameterFile) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("ex"));
  const std::string path = write_file(dir, "ex/params.toml", R"(
[ic]
file = "ics/plummer.h5"
[time]
t_end = 2          # an integer for a float key is fine
[hydro]
enabled = false
kernel = "wendland-c4"
h_max_iterations = 12
[gravity]
theta = 0.7
)");
  const RunParams p = parse_params(path);
  EXPECT_EQ(p.ic.file, dir.file("ex/ics/plummer.h5"));
  EXPECT_EQ(p.time.t_end, 2.0);
  EXPECT_FALSE(p.hydro.enabled);
  EXPECT_EQ(p.hydro.kernel, "wendland-c4");
  EXPECT_EQ(p.hydro.h_max_iterations, 12);
  EXPECT_EQ(p.gravity.theta, 0.7);
  EXPECT_EQ(p.gravity.G, 1.0);  // default
  const RunParams q = parse_params(write_file(dir, "abs.toml", "[ic]\nfile = \"/data/x.h5\"\n"));
  EXPECT_EQ(q.ic.file, "/data/x.h5");
}

TEST(Params, OverridesApplyAfterTheFile) {
  TempDir dir;
  const std::string path = write_file(dir, "p.toml", "[hydro]\nalpha = 0.5\n");
  const RunParams p = parse_params(
      path, {"hydro.alpha=1.5", "hydro.kernel=quintic", "gravity.enabled=false", "ic.file=rel.h5",
             "time.t_end=10", "output.dir=\"out dir\"", "output.extra_times=[0.5, 2]"});
  EXPECT_EQ(p.hydro.alpha, 1.5);
  EXPECT_EQ(p.hydro.kernel, "quintic");
  EXPECT_FALSE(p.gravity.enabled);
  EXPECT_EQ(p.ic.file, "rel.h5");  // command-line paths stay relative to the working directory
  EXPECT_EQ(p.time.t_end, 10.0);
  EXPECT_EQ(p.output.dir, "out dir");
  EXPECT_EQ(p.output.extra_times, (std::vector<double>{0.5, 2.0}));
}

TEST(Params, ToTomlRoundTripsExactly) {
  RunParams p;
  p.ic.file = "/a/b \"quoted\"\\x.h5";
  p.time.t_end = 0.1 + 0.2;  // not a short decimal
  p.time.dt_min = 1e-300;
  p.hydro.gamma = 5.0 / 3.0;
  p.hydro.eos = "isothermal";
  p.hydro.viscosity = "constant";
  p.hydro.h_max_iterations = 7;
  p.gravity.softening = 0;
  p.gravity.opening = "relative";
  p.tree.leaf_size = 1;
  p.output.extra_times = {0.778, 1.0 / 3.0};
  const std::string text = to_toml(p);
  const RunParams q = parse_params_text(text, "round trip", "");
  EXPECT_EQ(to_toml(q), text);
  EXPECT_EQ(q.ic.file, p.ic.file);
  EXPECT_EQ(q.time.t_end, p.time.t_end);
  EXPECT_EQ(q.time.dt_min, p.time.dt_min);
  EXPECT_EQ(q.hydro.gamma, p.hydro.gamma);
  EXPECT_EQ(q.hydro.viscosity, "constant");
  EXPECT_EQ(q.tree.leaf_size, 1);
  EXPECT_EQ(q.output.extra_times, p.output.extra_times);
  RunParams keys = q;
  for (const auto& b : bind(keys))
    EXPECT_NE(text.find(std::string(b.info->key) + " = "), std::string::npos);
}

TEST(Params, UnknownSectionOrKey) {
  std::string m = error_of("[hydro]\ngamm = 1.4\n");
  EXPECT_HAS(m, "p.toml");
  EXPECT_HAS(m, "unknown key hydro.gamm");
  EXPECT_HAS(m, "gamma");  // lists the known keys
  m = error_of("[hydrodynamics]\nalpha = 1\n");
  EXPECT_HAS(m, "unknown section [hydrodynamics]");
  m = error_of("top = 1\n");
  EXPECT_HAS(m, "unknown section [top]");
  m = error_of("", {"hydro.gamm=1.4"});
  EXPECT_HAS(m, "--set hydro.gamm=1.4");
  EXPECT_HAS(m, "unknown parameter");
  m = error_of("", {"alpha=1"});
  EXPECT_HAS(m, "section.key");
}

TEST(Params, WrongType) {
  std::string m = error_of("[hydro]\ngamma = \"1.4\"\n");
  EXPECT_HAS(m, "hydro.gamma = '1.4'");
  EXPECT_HAS(m, "wrong type");
  EXPECT_HAS(m, "a number");
  m = error_of("[hydro]\nenabled = 1\n");
  EXPECT_HAS(m, "hydro.enabled = 1");
  EXPECT_HAS(m, "boolean");
  m = error_of("[hydro]\nh_max_iterations = 2.5\n");
  EXPECT_HAS(m, "an integer");
  m = error_of("[ic]\nfile = 3\n");
  EXPECT_HAS(m, "string");
  m = error_of("", {"hydro.alpha=fast"});
  EXPECT_HAS(m, "--set hydro.alpha=fast");
  EXPECT_HAS(m, "not a number");
  m = error_of("[hydro\n");
  EXPECT_HAS(m, "line 1");
  EXPECT_HAS(m, "not valid TOML");
}

TEST(Params, OutOfRange) {
  std::string m = error_of("[hydro]\ngamma = 0.9\n");
  EXPECT_HAS(m, "p.toml");
  EXPECT_HAS(m, "hydro.gamma = 0.9");
  EXPECT_HAS(m, "out of range");
  EXPECT_HAS(m, "(1.0, 10.0]");
  m = error_of("[hydro]\nkernel = \"gaussian\"\n");
  EXPECT_HAS(m, "hydro.kernel = \"gaussian\"");
  EXPECT_HAS(m, "one of cubic, quintic, wendland-c2, wendland-c4, wendland-c6");
  m = error_of("[output]\ninterval = 0\n");
  EXPECT_HAS(m, "output.interval = 0.0");
  EXPECT_HAS(m, "> 0.0");
  m = error_of("[tree]\nleaf_size = 0\n");
  EXPECT_HAS(m, "[1, 1024]");
  m = error_of("[time]\nt_end = nan\n");
  EXPECT_HAS(m, "time.t_end = nan");
  m = error_of("[hydro]\nh_max_iterations = 99999999999\n");
  EXPECT_HAS(m, "out of range");
  m = error_of("[output]\nextra_times = [0.5, -1]\n");
  EXPECT_HAS(m, "output.extra_times = [0.5, -1.0]");
  EXPECT_HAS(m, "a list of numbers >= 0.0");
  m = error_of("[output]\nextra_times = 0.5\n");
  EXPECT_HAS(m, "wrong type");
  m = error_of("[time]\ndt_min = 0.5\ndt_max = 0.1\n");
  EXPECT_HAS(m, "dt_min");
  m = error_of("", {"gravity.theta=-1"});
  EXPECT_HAS(m, "--set");
  EXPECT_HAS(m, "gravity.theta = -1.0");
  EXPECT_THROW(parse_params("/no/such/params.toml"), InputError);
}

TEST(Params, CompressionIsNoneOrGzipWithALevelFromOneToNine) {
  EXPECT_EQ(parse_params_text("", "p.toml", "").output.gzip_level(), 0);
  EXPECT_EQ(
      parse_params_text("[output]\ncompression = \"gzip:1\"\n", "p.toml", "").output.gzip_level(),
      1);
  EXPECT_EQ(
      parse_params_text("", "p.toml", "", {"output.compression=\"gzip:9\""}).output.gzip_level(),
      9);
  for (const char* bad : {"gzip:0", "gzip:10", "gzip", "gzip:", "lzf", "szip:4", "GZIP:4", ""}) {
    const std::string m = error_of(std::string("[output]\ncompression = \"") + bad + "\"\n");
    EXPECT_HAS(m, std::string("output.compression = \"") + bad + "\"");
    EXPECT_HAS(m,
               "one of none, gzip:1, gzip:2, gzip:3, gzip:4, gzip:5, gzip:6, gzip:7, gzip:8, "
               "gzip:9");
  }
}

TEST(Params, ValidateChecksEachStruct) {
  sph::HydroParams h;
  EXPECT_NO_THROW(h.validate());
  h.courant = 2;
  EXPECT_THROW(h.validate(), InputError);
  gravity::GravityParams g;
  g.G = 0;
  EXPECT_THROW(g.validate(), InputError);
  RunParams p;
  EXPECT_NO_THROW(p.validate());
  p.ic.file = "";
  EXPECT_THROW(p.validate(), InputError);
}

// docs/parameters.md must contain the table generated from the code. To
// regenerate it: VIRIAL_UPDATE_DOCS=1 build/tests/test_driver --gtest_filter=Params.Docs*
TEST(Params, DocsMatchTheParameterTable) {
  const std::string path = std::string(VIRIAL_SOURCE_DIR) + "/docs/parameters.md";
  const std::string begin =
      "<!-- BEGIN PARAMETER TABLE (generated; see tests/unit/driver/test_params_file.cpp) -->\n";
  const std::string end = "<!-- END PARAMETER TABLE -->";
  std::ifstream in(path);
  std::stringstream buf;
  buf << in.rdbuf();
  std::string doc = buf.str();
  const auto b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos) << path << " lacks the line " << begin;
  ASSERT_NE(e, std::string::npos) << path << " lacks the line " << end;
  const std::string table = doc.substr(b + begin.size(), e - b - begin.size());
  const std::string want = parameter_reference_markdown();
  if (table != want && std::getenv("VIRIAL_UPDATE_DOCS")) {
    doc.replace(b + begin.size(), e - b - begin.size(), want);
    std::ofstream(path) << doc;
    return;
  }
  EXPECT_EQ(table, want)
      << "docs/parameters.md is out of date; regenerate with\n"
         "  VIRIAL_UPDATE_DOCS=1 <build>/tests/test_driver --gtest_filter=Params.Docs*\n"
         "or paste this table:\n"
      << want;
}

}  // namespace
}  // namespace virial::driver

namespace virial::driver {
namespace {

// Every example's parameter file is valid and round-trips through to_toml.
TEST(Params, ExampleParameterFilesParse) {
  const std::filesystem::path examples = std::filesystem::path(VIRIAL_SOURCE_DIR) / "examples";
  if (!std::filesystem::exists(examples)) GTEST_SKIP() << "no examples/ folder";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(examples)) {
    const auto file = e.path() / "params.toml";
    if (!std::filesystem::exists(file)) continue;
    ++n;
    RunParams p;
    ASSERT_NO_THROW(p = parse_params(file.string())) << file;
    EXPECT_EQ(to_toml(parse_params_text(to_toml(p), "round trip")), to_toml(p)) << file;
  }
  EXPECT_GT(n, 0);
}

}  // namespace
}  // namespace virial::driver
