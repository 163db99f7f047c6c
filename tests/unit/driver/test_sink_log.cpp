// sinks.txt (driver/sink_log.hpp): the rows a run writes, their restart, and
// the final rows of a sink run against its last snapshot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../cli_fixture.hpp"
#include "cold_ball.hpp"
#include "driver/sink_log.hpp"
#include "io/snapshot.hpp"

namespace virial::driver {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> data_rows(const std::string& text) {
  std::vector<std::string> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  return rows;
}

// Two sinks over six steps: sink 7 from step 1, sink 3 formed at step 4;
// sink 7 grows at steps 2, 4 and 5; steps 3 and 6 are snapshot times.
struct Script {
  std::vector<std::vector<SinkState>> sinks;  // per step 1..6
  std::vector<bool> due;
};

Script script() {
  auto at = [](std::uint64_t id, double m) { return SinkState{id, m, {0.1, 0.2, 0.3}, {1, 2, 3}}; };
  Script s;
  s.sinks = {{at(7, 1.0)},
             {at(7, 1.5)},
             {at(7, 1.5)},
             {at(3, 0.2), at(7, 1.8)},
             {at(3, 0.2), at(7, 2.0)},
             {at(3, 0.2), at(7, 2.0)}};
  s.due = {false, false, true, false, false, true};
  return s;
}

class SinkLogFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("virial_sinklog_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(SinkLogFile, RowsWhenASinkFormsOrGrowsAndAtSnapshots) {
  const Script s = script();
  {
    SinkLog log(path("sinks.txt"), false, 0, std::nullopt);
    for (std::size_t k = 0; k < s.sinks.size(); ++k)
      log.record(k + 1, 0.5 * (k + 1), s.sinks[k], s.due[k]);
  }
  const std::string text = read_text(path("sinks.txt"));
  EXPECT_NE(text.find("# step time ID mass x y z vx vy vz dM_dt"), std::string::npos) << text;
  EXPECT_NE(text.find("# units: code units"), std::string::npos) << text;
  const auto rows = data_rows(text);
  // Step 1 (new sink 7), 2 (7 grew), 3 (snapshot), 4 (sink 3 new: both rows),
  // 5 (7 grew: both), 6 (snapshot: both): 1 + 1 + 1 + 2 + 2 + 2 rows.
  ASSERT_EQ(rows.size(), 9u) << text;
  // Sink 7 at step 2: dM/dt = (1.5 - 1.0) / (1.0 - 0.5) = 1; its first row 0.
  EXPECT_EQ(rows[0].rfind("1 0.5 7 1 ", 0), 0u) << rows[0];
  EXPECT_NE(rows[0].find(" 0.0000000000e+00"), std::string::npos) << rows[0];
  EXPECT_EQ(rows[1].rfind("2 1 7 1.5 ", 0), 0u) << rows[1];
  EXPECT_NE(rows[1].find(" 1.0000000000e+00"), std::string::npos) << rows[1];
  // Step 4, sink 7: (1.8 - 1.5) / (2.0 - 1.5) since its snapshot row at
  // step 3; step 5: (2.0 - 1.8) / 0.5.
  EXPECT_EQ(rows[4].rfind("4 2 7 1.8 ", 0), 0u) << rows[4];
  EXPECT_NE(rows[4].find(" 6.0000000000e-01"), std::string::npos) << rows[4];
  EXPECT_EQ(rows[6].rfind("5 2.5 7 2 ", 0), 0u) << rows[6];
  EXPECT_NE(rows[6].find(" 4.0000000000e-01"), std::string::npos) << rows[6];
}

TEST_F(SinkLogFile, RestartContinuesWithoutDuplicatedOrLostRows) {
  // Uninterrupted: steps 1..6. Interrupted: killed after step 5 with its
  // last checkpoint at step 3, restarted there (rows of 4 and 5 dropped, the
  // sinks' last rows read back), steps 4..6 again. The two files agree.
  // Mutations: not cutting the file duplicates the rows of steps 4 and 5;
  // not reading the last rows back writes sink 7's row of step 4 with
  // dM/dt = 0 instead of 0.6 (both fail).
  const Script s = script();
  {
    SinkLog log(path("a.txt"), false, 0, std::nullopt);
    for (std::size_t k = 0; k < 6; ++k) log.record(k + 1, 0.5 * (k + 1), s.sinks[k], s.due[k]);
  }
  {
    SinkLog log(path("b.txt"), false, 0, std::nullopt);
    for (std::size_t k = 0; k < 5; ++k) log.record(k + 1, 0.5 * (k + 1), s.sinks[k], s.due[k]);
  }
  {
    SinkLog log(path("b.txt"), true, 3, std::nullopt);
    for (std::size_t k = 3; k < 6; ++k) log.record(k + 1, 0.5 * (k + 1), s.sinks[k], s.due[k]);
  }
  EXPECT_EQ(read_text(path("b.txt")), read_text(path("a.txt")));
}

TEST_F(SinkLogFile, HeaderNamesThePhysicalUnits) {
  UnitSystem u;
  u.length_in_cm = 1e16;
  u.mass_in_g = 1.98841e33;
  u.velocity_in_cm_per_s = 1e5;
  { SinkLog log(path("sinks.txt"), false, 0, u); }
  const std::string text = read_text(path("sinks.txt"));
  EXPECT_NE(text.find("L = 1e+16 cm, M = 1.98841e+33 g, T = 1e+11 s"), std::string::npos) << text;
}

class SinkRunLog : public cli_test::CliTest {
 protected:
  SinkRunLog() : CliTest("run") {}
};

TEST_F(SinkRunLog, FinalRowsMatchTheLastSnapshot) {
  // The cold lattice ball (tests/support/cold_ball.hpp) with the sinks of
  // test_integrate's SinkRun (threshold 0.3, r_acc 0.3): `virial run` to
  // t = 0.6 with snapshots every 0.2. The last row of every sink in
  // sinks.txt (written at the final snapshot time) carries the final
  // snapshot's IDs, masses and positions, bit for bit (%.17g). Measured: 10
  // sinks by t = 0.6, some still accreting in the last step. Mutation:
  // removing the run loop's per-step hook leaves only the rows of step 0
  // (none: no sinks in the ICs) and fails.
  ParticleStore<3> ball = test_support::cold_lattice_ball(0);
  for (auto& a : ball.acc) a.setZero();  // not computed yet: an IC's Acceleration must be finite
  io::SnapshotMeta meta;
  io::write_snapshot(path("ball.h5"), ball, Box<3>::open(), meta);
  std::ofstream(path("params.toml"))
      << "[ic]\nfile = \"" << path("ball.h5") << "\"\n[output]\ndir = \"" << path("out")
      << "\"\ninterval = 0.2\n[time]\nt_end = 0.6\n"
         "[hydro]\neos = \"isothermal\"\nsound_speed = 0.03\nkernel = \"cubic\"\n"
         "viscosity = \"balsara\"\n"
         "[gravity]\nsoftening = 0.02\n"
         "[sinks]\nenabled = true\ndensity_threshold = 0.3\n"
         "accretion_radius = 0.3\n";
  std::string out;
  ASSERT_EQ(run(path("params.toml"), out), 0) << out;
  const std::string text = read_text(path("out/sinks.txt"));
  struct Last {
    double time, mass, x;
  };
  std::map<std::uint64_t, Last> last;
  for (const std::string& r : data_rows(text)) {
    std::istringstream in(r);
    std::uint64_t step, id;
    double t, m, x;
    in >> step >> t >> id >> m >> x;
    last[id] = {t, m, x};
  }
  const auto snap = io::read_particles<3>(path("out/snapshot_0003.h5"));
  std::size_t n_sinks = 0;
  for (std::size_t i = 0; i < snap.store.size(); ++i) {
    if (snap.store.type[i] != ParticleType::Sink) continue;
    ++n_sinks;
    const auto it = last.find(snap.store.id[i]);
    ASSERT_NE(it, last.end()) << "sink " << snap.store.id[i] << " has no row\n" << text;
    EXPECT_EQ(it->second.time, snap.meta.time);
    EXPECT_EQ(it->second.mass, snap.store.mass[i]);
    EXPECT_EQ(it->second.x, snap.store.pos[i][0]);
  }
  EXPECT_GE(n_sinks, 1u) << out;
  EXPECT_EQ(last.size(), n_sinks) << text;
}

}  // namespace
}  // namespace virial::driver
