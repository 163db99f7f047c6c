//! Checkpoints: every store member bit-identical (1D/2D/3D), state, box,
//! previous checkpoint kept, atomic against a failing write.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>

#include "core/errors.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_util.hpp"
#include "io_test_util.hpp"

namespace virial::io {
namespace {

using test::TempDir;

CheckpointState state(double time, std::uint64_t step) {
  CheckpointState s;
  s.time = time;
  s.step = step;
  s.params_toml = "x";
  return s;
}

// True when every member of a and b holds the same bytes.
template <int Dim>
bool same_store(const ParticleStore<Dim>& a, const ParticleStore<Dim>& b, std::string& which) {
  if (a.size() != b.size() || a.has_gas_fields() != b.has_gas_fields()) {
    which = "size";
    return false;
  }
  bool ok = true;
  a.for_each_field([&](const FieldInfo& info, const auto& va) {
    using Vt = std::decay_t<decltype(va)>;
    b.for_each_field([&](const FieldInfo& ib, const auto& vb) {
      if constexpr (std::is_same_v<std::decay_t<decltype(vb)>, Vt>) {
        if (ib.member != info.member) return;
        if (va.size() != vb.size() ||
            (!va.empty() && std::memcmp(va.data(), vb.data(), va.size() * sizeof(va[0])) != 0)) {
          ok = false;
          which = std::string(info.member);
        }
      }
    });
  });
  return ok;
}

template <int Dim>
void check_round_trip(std::size_t n_gas, std::size_t n_dm) {
  TempDir dir;
  auto s = test::random_store<Dim>(n_gas, n_dm, 99 + Dim, false);
  if (n_gas) s.u[0] = -0.0;
  Box<Dim> box = Box<Dim>::cubic(2.0);
  box.size[0] = 3.5;
  CheckpointState st;
  st.time = 1.25;
  st.step = 1234567890123ull;
  st.next_snapshot = 17;
  st.next_output_time = 1.3;
  st.dt = 1e-3 / 3;
  st.E_tot0 = -0.7071;
  st.params_toml = "[hydro]\nalpha = 1.0\n";
  st.t_begin = 0.25;
  st.sinks_formed = 3;
  st.sink_accretions = 4567;
  write_checkpoint(dir.str(), s, box, st);
  EXPECT_EQ(checkpoint_dimension(dir.str()), Dim);
  ParticleStore<Dim> r;
  Box<Dim> rb;
  const CheckpointState got = read_checkpoint(dir.str(), r, rb);
  std::string which;
  EXPECT_TRUE(same_store(s, r, which)) << "field " << which;
  EXPECT_TRUE(rb.periodic);
  EXPECT_EQ(rb.size[0], 3.5);
  EXPECT_EQ(got.time, st.time);
  EXPECT_EQ(got.step, st.step);
  EXPECT_EQ(got.next_snapshot, 17);
  EXPECT_EQ(got.next_output_time, st.next_output_time);
  EXPECT_EQ(got.dt, st.dt);
  EXPECT_EQ(got.E_tot0, st.E_tot0);
  EXPECT_EQ(got.params_toml, st.params_toml);
  EXPECT_EQ(got.t_begin, 0.25);
  EXPECT_EQ(got.sinks_formed, 3u);  // a restarted run keeps counting from here
  EXPECT_EQ(got.sink_accretions, 4567u);
  // Mixed order is kept exactly (checkpoints do not sort by type).
  EXPECT_EQ(r.type, s.type);
}

TEST(Checkpoint, RoundTripEveryMember1D) {
  check_round_trip<1>(30, 20);
}
TEST(Checkpoint, RoundTripEveryMember2D) {
  check_round_trip<2>(25, 25);
}
TEST(Checkpoint, RoundTripEveryMember3D) {
  check_round_trip<3>(40, 60);
}
TEST(Checkpoint, RoundTripWithSinks) {
  // Sinks keep their type, accretion radius and spin bit for bit.
  TempDir dir;
  auto s = test::random_store<3>(20, 10, 7, false);
  for (std::size_t i = 0; i < s.size(); i += 7) s.type[i] = ParticleType::Sink;
  write_checkpoint(dir.str(), s, Box<3>::open(), state(1.0, 3));
  ParticleStore<3> r;
  Box<3> rb;
  read_checkpoint(dir.str(), r, rb);
  std::string which;
  EXPECT_TRUE(same_store(s, r, which)) << "field " << which;
  EXPECT_EQ(r.count(ParticleType::Sink), 5u);
}
TEST(Checkpoint, RoundTripWithoutGas) {
  check_round_trip<3>(0, 50);
}

TEST(Checkpoint, DetectsAComparisonThatShouldFail) {
  // Guard for the comparison itself: a one-bit change in a derived field is seen.
  auto a = test::random_store<3>(5, 5, 1);
  auto b = a;
  std::uint64_t bits;
  std::memcpy(&bits, &b.grad_h[3], 8);
  bits ^= 1;
  std::memcpy(&b.grad_h[3], &bits, 8);
  std::string which;
  EXPECT_FALSE(same_store(a, b, which));
  EXPECT_EQ(which, "grad_h");
}

TEST(Checkpoint, KeepsPreviousAndFallsBackWhenMainIsDamaged) {
  TempDir dir;
  const auto s1 = test::random_store<3>(5, 5, 1);
  const auto s2 = test::random_store<3>(7, 7, 2);
  write_checkpoint(dir.str(), s1, Box<3>::open(), state(1.0, 1));
  write_checkpoint(dir.str(), s2, Box<3>::open(), state(2.0, 2));
  EXPECT_TRUE(std::filesystem::exists(dir.file("restart/checkpoint.prev.h5")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("restart/checkpoint.h5.tmp")));
  ParticleStore<3> r;
  Box<3> b;
  EXPECT_EQ(read_checkpoint(dir.str(), r, b).time, 2.0);
  EXPECT_EQ(r.size(), 14u);
  std::string warning = "(not cleared)";
  read_checkpoint(dir.str(), r, b, &warning);
  EXPECT_EQ(warning, "") << "a readable main file is no fallback";
  // Damage the main file: the previous one is used, with a warning that
  // names both files and their steps (the main's header is lost with the
  // truncation: "step unreadable").
  auto bytes = test::read_bytes(dir.file("restart/checkpoint.h5"));
  bytes.resize(bytes.size() / 3);
  test::write_bytes(dir.file("restart/checkpoint.h5"), bytes);
  EXPECT_EQ(read_checkpoint(dir.str(), r, b, &warning).time, 1.0);
  EXPECT_EQ(r.size(), 10u);
  EXPECT_NE(warning.find("warning"), std::string::npos) << warning;
  EXPECT_NE(warning.find(dir.file("restart/checkpoint.h5") + "' (step"), std::string::npos)
      << warning;
  EXPECT_NE(warning.find(dir.file("restart/checkpoint.prev.h5") + "' (step 1)"), std::string::npos)
      << warning;
  EXPECT_NE(warning.find("damaged"), std::string::npos) << warning;
}

// The main file's step, when its header is readable, goes into the warning.
TEST(Checkpoint, FallbackWarningNamesTheMainFilesStep) {
  TempDir dir;
  write_checkpoint(dir.str(), test::random_store<3>(5, 5, 1), Box<3>::open(), state(1.0, 1));
  write_checkpoint(dir.str(), test::random_store<3>(7, 7, 2), Box<3>::open(), state(2.0, 2));
  EXPECT_EQ(checkpoint_step(dir.file("restart/checkpoint.h5")), std::optional<std::uint64_t>(2));
  EXPECT_EQ(checkpoint_step(dir.file("restart/missing.h5")), std::nullopt);
  const std::string w = fallback_warning("it is damaged", "'main'", 2, "'prev'", 1);
  EXPECT_EQ(w,
            "virial: warning: it is damaged; continuing from 'prev' (step 1) instead of 'main' "
            "(step 2): the steps after 1 are run again");
}

TEST(Checkpoint, MissingOrWrongDimensionIsInputError) {
  TempDir dir;
  ParticleStore<3> r;
  Box<3> b;
  EXPECT_THROW(read_checkpoint(dir.str(), r, b), InputError);
  EXPECT_THROW(checkpoint_dimension(dir.str()), InputError);
  write_checkpoint(dir.str(), test::random_store<2>(3, 3, 1), Box<2>::open(), {});
  try {
    read_checkpoint(dir.str(), r, b);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2-dimensional"), std::string::npos) << e.what();
  }
}

// Format 4 (before force_cost, the decomposition's measured costs) still
// restarts, with every cost 0 (never measured: unit weights until the next
// force evaluation); formats before 4 and after the current 11 are refused.
TEST(Checkpoint, FormatFourRestartsWithoutCosts) {
  TempDir dir;
  const auto s = test::random_store<3>(6, 4, 3);
  ASSERT_GT(s.force_cost[0], 0.0);  // random_store sets every field
  write_checkpoint(dir.str(), s, Box<3>::open(), state(1.0, 1));
  const std::string path = dir.file("restart/checkpoint.h5");
  auto set_version = [&](std::int64_t v, bool drop_costs) {
    h5::QuietErrors q;
    h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    ASSERT_TRUE(f.valid());
    if (drop_costs) {
      ASSERT_GE(H5Ldelete(f.get(), "Store/force_cost", H5P_DEFAULT), 0);
    }
    h5::Handle hdr(H5Gopen2(f.get(), "Header", H5P_DEFAULT));
    ASSERT_GE(H5Adelete(hdr.get(), "FormatVersion"), 0);
    h5::write_attr(hdr.get(), "FormatVersion", v);
  };
  set_version(4, true);
  ParticleStore<3> r;
  Box<3> b;
  EXPECT_EQ(read_checkpoint(dir.str(), r, b).time, 1.0);
  ASSERT_EQ(r.force_cost.size(), s.size());
  for (const double c : r.force_cost) EXPECT_EQ(c, 0.0);
  EXPECT_EQ(r.mass, s.mass);
  // Only format 4 may lack the costs: a format-5 file without them is damaged.
  set_version(5, false);
  EXPECT_THROW(read_checkpoint(dir.str(), r, b), InputError);
  for (const std::int64_t v : {3, 12}) {
    set_version(v, false);
    try {
      read_checkpoint(dir.str(), r, b);
      FAIL() << "format " << v;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("incompatible version"), std::string::npos) << e.what();
    }
  }
}

//! Deletes the header attribute `name` of the checkpoint in `dir` and
//! labels the file format `version`: a file of a format before `name`.
void as_older_format(const TempDir& dir, const char* name, std::int64_t version) {
  h5::QuietErrors q;
  const std::string path = dir.file("restart/checkpoint.h5");
  h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
  h5::Handle hdr(H5Gopen2(f.get(), "Header", H5P_DEFAULT));
  ASSERT_GE(H5Adelete(hdr.get(), name), 0);
  ASSERT_GE(H5Adelete(hdr.get(), "FormatVersion"), 0);
  h5::write_attr(hdr.get(), "FormatVersion", version);
}

TEST(Checkpoint, TheEnergyAccountsRoundTripAndOlderFormatsHaveNone) {
  // Format 7 carries the energy radiated by cooling (statistics.txt's
  // E_radiated), format 9 the energy stellar feedback gave the gas
  // (E_feedback); formats 6 and 8 predate them: 0. Mutation: not writing
  // or not reading ERadiated or EFeedback fails the first expectations.
  TempDir dir;
  CheckpointState st = state(1.0, 1);
  st.E_radiated = 0.1 + 0.2;  // inexact doubles, bit for bit
  st.E_feedback = 0.7 + 0.1;
  write_checkpoint(dir.str(), test::random_store<3>(6, 4, 7), Box<3>::open(), st);
  ParticleStore<3> r;
  Box<3> b;
  const CheckpointState back = read_checkpoint(dir.str(), r, b);
  EXPECT_EQ(back.E_radiated, 0.1 + 0.2);
  EXPECT_EQ(back.E_feedback, 0.7 + 0.1);
  as_older_format(dir, "EFeedback", 8);
  EXPECT_EQ(read_checkpoint(dir.str(), r, b).E_feedback, 0.0);
  as_older_format(dir, "ERadiated", 6);
  EXPECT_EQ(read_checkpoint(dir.str(), r, b).E_radiated, 0.0);
}

TEST(Checkpoint, StarsRoundTripAndFormatSevenRestartsWithoutThem) {
  // Format 8 carries stars (type 4) and the star-formation fields
  // formation_time, initial_mass and sfr bit for bit; format 7 predates
  // them: they read as 0; a format-8 file without them is damaged.
  TempDir dir;
  auto s = test::random_store<3>(6, 4, 8);
  s.type[7] = ParticleType::Star;
  ASSERT_GT(s.initial_mass[7], 0.0);  // random_store sets every field
  write_checkpoint(dir.str(), s, Box<3>::open(), state(1.0, 1));
  ParticleStore<3> r;
  Box<3> b;
  read_checkpoint(dir.str(), r, b);
  EXPECT_EQ(r.type, s.type);
  EXPECT_EQ(r.formation_time, s.formation_time);
  EXPECT_EQ(r.initial_mass, s.initial_mass);
  EXPECT_EQ(r.sfr, s.sfr);
  const std::string path = dir.file("restart/checkpoint.h5");
  {
    h5::QuietErrors q;
    h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    ASSERT_TRUE(f.valid());
    for (const char* name : {"Store/formation_time", "Store/initial_mass", "Store/sfr"})
      ASSERT_GE(H5Ldelete(f.get(), name, H5P_DEFAULT), 0);
  }
  EXPECT_THROW(read_checkpoint(dir.str(), r, b), InputError);
  {
    h5::QuietErrors q;
    h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    h5::Handle hdr(H5Gopen2(f.get(), "Header", H5P_DEFAULT));
    ASSERT_GE(H5Adelete(hdr.get(), "FormatVersion"), 0);
    h5::write_attr(hdr.get(), "FormatVersion", std::int64_t{7});
  }
  read_checkpoint(dir.str(), r, b);
  // Without the star fields the store holds no star group (a run with star
  // formation gains it as zeros); sfr, a gas field, reads as 0.
  EXPECT_FALSE(r.holds(FieldGroup::Stars));
  EXPECT_TRUE(r.formation_time.empty());
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(r.sfr[i], 0.0);
  EXPECT_EQ(r.mass, s.mass);
}

TEST(Checkpoint, FieldGroupsTheRunDidNotHoldHaveNoRows) {
  // Format 10: a store without sinks, stars or the long-range field writes
  // those fields with no rows and reads back without them; the groups it
  // held come back with their values. Mutation: resizing every group on
  // read (or writing rows for unheld groups) fails the holds() checks; a
  // star group with one of its fields deleted must still be damaged.
  TempDir dir;
  auto s = test::random_store<3>(6, 4, 11);
  s.set_groups(FieldGroups{FieldGroup::Gas, FieldGroup::Sinks});
  write_checkpoint(dir.str(), s, Box<3>::open(), state(1.0, 1));
  ParticleStore<3> r;
  Box<3> b;
  read_checkpoint(dir.str(), r, b);
  EXPECT_EQ(r.groups(), s.groups());
  EXPECT_TRUE(r.acc_long.empty());
  EXPECT_TRUE(r.initial_mass.empty());
  EXPECT_EQ(r.accretion_radius, s.accretion_radius);
  EXPECT_EQ(r.spin, s.spin);
  EXPECT_EQ(r.pos, s.pos);

  TempDir dir2;                              // one checkpoint only: no previous one to fall back to
  auto t = test::random_store<3>(6, 4, 12);  // every group held
  write_checkpoint(dir2.str(), t, Box<3>::open(), state(1.0, 1));
  {
    h5::QuietErrors q;
    h5::Handle f(H5Fopen(dir2.file("restart/checkpoint.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    ASSERT_GE(H5Ldelete(f.get(), "Store/initial_mass", H5P_DEFAULT), 0);
  }
  EXPECT_THROW(read_checkpoint(dir2.str(), r, b), InputError);
}

TEST(Checkpoint, FormatFiveRestartsWithoutTheConductionSwitch) {
  // Format 5 predates alpha_cond and its source (conduction): they read as
  // 0; a format-6 file without them is damaged.
  TempDir dir;
  const auto s = test::random_store<3>(6, 4, 5);
  ASSERT_GT(s.alpha_cond[0], 0.0);  // random_store sets every field
  write_checkpoint(dir.str(), s, Box<3>::open(), state(1.0, 1));
  const std::string path = dir.file("restart/checkpoint.h5");
  {
    h5::QuietErrors q;
    h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    ASSERT_TRUE(f.valid());
    for (const char* name : {"Store/alpha_cond", "Store/alpha_cond_source"})
      ASSERT_GE(H5Ldelete(f.get(), name, H5P_DEFAULT), 0);
  }
  ParticleStore<3> r;
  Box<3> b;
  EXPECT_THROW(read_checkpoint(dir.str(), r, b), InputError);
  {
    h5::QuietErrors q;
    h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    h5::Handle hdr(H5Gopen2(f.get(), "Header", H5P_DEFAULT));
    ASSERT_GE(H5Adelete(hdr.get(), "FormatVersion"), 0);
    h5::write_attr(hdr.get(), "FormatVersion", std::int64_t{5});
  }
  EXPECT_EQ(read_checkpoint(dir.str(), r, b).time, 1.0);
  ASSERT_EQ(r.alpha_cond.size(), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(r.alpha_cond[i], 0.0);
    EXPECT_EQ(r.alpha_cond_source[i], 0.0);
  }
  EXPECT_EQ(r.h, s.h);
}

TEST(Atomicity, FailedCheckpointWriteKeepsEarlierCheckpoint) {
  TempDir dir;
  const auto small = test::random_store<3>(10, 10, 1);
  write_checkpoint(dir.str(), small, Box<3>::open(), state(0.5, 5));
  const auto before = test::read_bytes(dir.file("restart/checkpoint.h5"));
  const auto big = test::random_store<3>(20000, 20000, 2);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{256 * 1024, 256 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    int code = 3;
    try {
      write_checkpoint(dir.str(), big, Box<3>::open(), {});
      code = 4;
    } catch (const RuntimeFailure&) {
      code = 0;
    } catch (...) {
      code = 5;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: no exit, 4: write succeeded, 5: wrong exception";
  EXPECT_EQ(test::read_bytes(dir.file("restart/checkpoint.h5")), before);
  EXPECT_FALSE(std::filesystem::exists(dir.file("restart/checkpoint.h5.tmp")));
  ParticleStore<3> r;
  Box<3> b;
  EXPECT_EQ(read_checkpoint(dir.str(), r, b).step, 5u);
  std::string which;
  EXPECT_TRUE(same_store(small, r, which)) << which;
}

}  // namespace
}  // namespace virial::io
