//! Reading HDF5 files written by other codes, and every bad-input case of
//! docs/interface.md §5: each an InputError whose message names the problem.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <limits>

#include "core/errors.hpp"
#include "foreign_hdf5.hpp"
#include "io/snapshot.hpp"
#include "io_test_util.hpp"

namespace virial::io {
namespace {

using test::ForeignFile;
using test::TempDir;

// Expects read_particles<Dim>(path) to throw InputError containing every substring.
template <int Dim = 3>
void expect_input_error(const std::string& path, std::initializer_list<std::string> parts) {
  try {
    read_particles<Dim>(path);
    ADD_FAILURE() << "no error reading " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

TEST(ForeignHdf5, MassTableFloat32Ids32NoOptionalFields) {
  TempDir dir;
  ForeignFile f;
  f.fill_valid();
  f.write(dir.file("ic.h5"));
  const auto in = read_particles<3>(dir.file("ic.h5"));
  ASSERT_EQ(in.store.size(), 7u);
  EXPECT_EQ(in.meta.time, 0.75);
  EXPECT_FALSE(in.box.periodic);
  EXPECT_EQ(in.meta.softening, 0.0);
  // Gas: per-particle masses and energies (float32 values exactly representable).
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(in.store.type[i], ParticleType::Gas);
    EXPECT_EQ(in.store.mass[i], 0.5 + 0.125 * i);
    EXPECT_EQ(in.store.u[i], 1.5 + i);
    EXPECT_EQ(in.store.h[i], 0.0);    // SmoothingLength absent: 0 = no first guess
    EXPECT_EQ(in.store.rho[i], 0.0);  // Density absent
    EXPECT_EQ(in.store.pos[i][1], 0.125 * (i + 1) + 0.5);
    EXPECT_EQ(in.store.id[i], static_cast<std::uint64_t>(i + 1));
  }
  // Type 1: masses from MassTable.
  for (int i = 4; i < 7; ++i) {
    EXPECT_EQ(in.store.type[i], ParticleType::Collisionless);
    EXPECT_EQ(in.store.mass[i], 0.25);
    EXPECT_EQ(in.store.vel[i][2], -0.25 * (i - 4) + 2);
  }
  const auto s = inspect(dir.file("ic.h5"));
  EXPECT_EQ(s.format, "HDF5 (GADGET/SWIFT layout)");
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.mass_table[1], 0.25);
}

TEST(ForeignHdf5, DoubleCoordinates64BitIdsAndOtherTypes) {
  TempDir dir;
  ForeignFile f;
  f.npart = {0, 2, 3, 0, 1, 0};
  f.mass_table = {0, 0, 0.5, 0, 0, 0};
  f.float_coords = false;
  f.ids32 = false;
  f.fill_valid();
  f.data["PartType1"]["ParticleIDs"].second = {1e15, 2e15};
  f.write(dir.file("ic.h5"));
  const auto in = read_particles<3>(dir.file("ic.h5"));
  ASSERT_EQ(in.store.size(), 6u);
  EXPECT_FALSE(in.store.has_gas_fields());
  EXPECT_EQ(in.store.id[1], 2000000000000000u);
  // Types 1 and 2 collisionless, type 4 stars (GADGET's new stars).
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(in.store.type[i], ParticleType::Collisionless);
  EXPECT_EQ(in.store.type[5], ParticleType::Star);
  EXPECT_EQ(in.store.mass[3], 0.5);  // type 2 from MassTable
  EXPECT_EQ(in.store.mass[5], 0.5);  // type 4 per particle
  EXPECT_EQ(in.store.pos[0][0], 0.125 + 0.0625);
}

TEST(ForeignHdf5, HighWordZeroAcceptedNonzeroRejected) {
  TempDir dir;
  ForeignFile f;
  f.fill_valid();
  f.write(dir.file("ok.h5"));
  EXPECT_NO_THROW(read_particles<3>(dir.file("ok.h5")));
  f.high_word[1] = 1;
  f.write(dir.file("bad.h5"));
  expect_input_error(dir.file("bad.h5"), {"NumPart_Total[1]", "4294967299", "NumPart_ThisFile"});
}

TEST(ForeignHdf5, PeriodicBoxAndDimensionAttribute) {
  TempDir dir;
  ForeignFile f;
  f.box = 4.0;
  f.dimension = 3;
  f.fill_valid();
  f.write(dir.file("ic.h5"));
  const auto in = read_particles<3>(dir.file("ic.h5"));
  EXPECT_TRUE(in.box.periodic);
  EXPECT_EQ(in.box.size[2], 4.0);
  expect_input_error<2>(dir.file("ic.h5"), {"3-dimensional", "Dimension"});
}

TEST(BadInput, MissingFile) {
  TempDir dir;
  expect_input_error(dir.file("nope.h5"), {"nope.h5", "no such file"});
  EXPECT_THROW(inspect(dir.file("nope.h5")), InputError);
}

TEST(BadInput, NotHdf5NorGadget) {
  TempDir dir;
  test::write_bytes(dir.file("x.h5"), {'h', 'e', 'l', 'l', 'o', '\n'});
  expect_input_error(dir.file("x.h5"), {"x.h5", "neither HDF5 nor"});
  test::write_bytes(dir.file("empty.h5"), {});
  expect_input_error(dir.file("empty.h5"), {"empty.h5"});
}

TEST(BadInput, TruncatedHdf5) {
  TempDir dir;
  write_snapshot(dir.file("a.h5"), test::random_store<3>(50, 50, 4), Box<3>::open(), {});
  auto b = test::read_bytes(dir.file("a.h5"));
  for (double frac : {0.9, 0.5, 0.1}) {
    auto c = b;
    c.resize(static_cast<std::size_t>(frac * b.size()));
    test::write_bytes(dir.file("t.h5"), c);
    expect_input_error(dir.file("t.h5"), {"t.h5"});
  }
}

TEST(BadInput, MissingRequiredDatasets) {
  TempDir dir;
  for (std::string name : {"Coordinates", "Velocities", "ParticleIDs", "InternalEnergy"}) {
    ForeignFile f;
    f.fill_valid();
    f.data["PartType0"].erase(name);
    f.write(dir.file("ic.h5"));
    expect_input_error(dir.file("ic.h5"), {"/PartType0/" + name, "missing"});
  }
  ForeignFile f;
  f.mass_table[1] = 0;  // no MassTable mass and no Masses dataset
  f.fill_valid();
  f.data["PartType1"].erase("Masses");
  f.write(dir.file("ic.h5"));
  expect_input_error(dir.file("ic.h5"), {"/PartType1/Masses", "missing", "MassTable[1]"});
  f.fill_valid();
  f.data.erase("PartType1");
  f.write(dir.file("ic.h5"));
  expect_input_error(dir.file("ic.h5"), {"no group /PartType1", "3 particles"});
}

TEST(BadInput, WrongShapeOrCount) {
  TempDir dir;
  ForeignFile f;
  f.fill_valid();
  f.data["PartType0"]["Coordinates"].first = 2;  // 6 x 2 instead of 4 x 3
  f.write(dir.file("ic.h5"));
  expect_input_error(dir.file("ic.h5"), {"/PartType0/Coordinates", "shape 6 x 2", "4 x 3"});
  f.fill_valid();
  f.data["PartType1"]["Velocities"].second.resize(6);  // 2 rows for 3 particles
  f.write(dir.file("ic.h5"));
  expect_input_error(dir.file("ic.h5"), {"/PartType1/Velocities", "shape 2 x 3", "3 particles"});
  f.fill_valid();
  f.data["PartType0"]["Masses"].second.push_back(1.0);
  f.write(dir.file("ic.h5"));
  expect_input_error(dir.file("ic.h5"), {"/PartType0/Masses", "shape 5"});
}

TEST(BadInput, NanAndInf) {
  TempDir dir;
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    ForeignFile f;
    f.fill_valid();
    f.data["PartType1"]["Coordinates"].second[4] = bad;
    f.write(dir.file("ic.h5"));
    expect_input_error(dir.file("ic.h5"), {"Coordinates", "NaN or infinite", "PartType1 index 1"});
    f.fill_valid();
    f.data["PartType0"]["InternalEnergy"].second[2] = -bad;
    f.write(dir.file("ic.h5"));
    expect_input_error(dir.file("ic.h5"),
                       {"InternalEnergy", "NaN or infinite", "PartType0 index 2"});
  }
}

TEST(BadInput, NonPositiveMassesAndNegativeEnergy) {
  TempDir dir;
  for (double m : {0.0, -1.0}) {
    ForeignFile f;
    f.fill_valid();
    f.data["PartType0"]["Masses"].second[3] = m;
    f.write(dir.file("ic.h5"));
    expect_input_error(dir.file("ic.h5"), {"Masses", "<= 0", "ID 4", "positive"});
  }
  ForeignFile f;
  f.mass_table[1] = -0.5;
  f.fill_valid();
  f.write(dir.file("ic.h5"));
  expect_input_error(dir.file("ic.h5"), {"MassTable[1]", "negative"});
  f.mass_table[1] = 0.25;
  f.fill_valid();
  f.data["PartType0"]["InternalEnergy"].second[0] = -1e-3;
  f.write(dir.file("ic.h5"));
  expect_input_error(dir.file("ic.h5"), {"InternalEnergy", "negative", ">= 0"});
  f.fill_valid();
  f.data["PartType0"]["InternalEnergy"].second[0] = 0.0;  // cold gas is allowed
  f.write(dir.file("ic.h5"));
  EXPECT_NO_THROW(read_particles<3>(dir.file("ic.h5")));
}

TEST(BadInput, DuplicateIds) {
  TempDir dir;
  ForeignFile f;
  f.fill_valid();
  f.data["PartType1"]["ParticleIDs"].second[2] = 2;  // same as gas particle 1
  f.write(dir.file("ic.h5"));
  expect_input_error(dir.file("ic.h5"), {"ParticleIDs are not unique", "ID 2", "renumber"});
}

TEST(BadInput, MultiFileAndMissingHeader) {
  TempDir dir;
  ForeignFile f;
  f.num_files = 4;
  f.fill_valid();
  f.write(dir.file("snap.0.h5"));
  // The first of 4 pieces alone: the set is incomplete, naming the next piece.
  expect_input_error(dir.file("snap.0.h5"), {"has 4 files", "snap.1.h5' is missing"});
  hid_t h = H5Fcreate(dir.file("nohdr.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(h);
  expect_input_error(dir.file("nohdr.h5"), {"no /Header"});
}

TEST(BadOutput, MissingFolderLeavesNoFile) {
  TempDir dir;
  const auto s = test::random_store<3>(5, 5, 1);
  try {
    write_snapshot(dir.file("no/such/dir/a.h5"), s, Box<3>::open(), {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir.listing().empty());
  std::filesystem::create_directory(dir.file("sub"));
  EXPECT_THROW(write_snapshot(dir.file("sub"), s, Box<3>::open(), {}), InputError);
}

TEST(BadOutput, ReadOnlyFolderLeavesNoFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  TempDir dir;
  const auto s = test::random_store<3>(5, 5, 1);
  std::filesystem::create_directory(dir.file("ro"));
  ::chmod(dir.file("ro").c_str(), 0555);
  try {
    write_snapshot(dir.file("ro/a.h5"), s, Box<3>::open(), {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not writable"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.file("ro")));
}

// A write that fails half-way (file-size limit, as on a full disk) must leave
// the earlier snapshot of the same name intact and no temporary file.
TEST(Atomicity, FailedSnapshotWriteKeepsEarlierFile) {
  TempDir dir;
  const std::string path = dir.file("snap.h5");
  const auto small = test::random_store<3>(10, 10, 1);
  write_snapshot(path, small, Box<3>::open(), {});
  const auto before = test::read_bytes(path);
  const auto big = test::random_store<3>(20000, 20000, 2);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{256 * 1024, 256 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    int code = 3;
    try {
      write_snapshot(path, big, Box<3>::open(), {});
      code = 4;  // the write should not have succeeded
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
  EXPECT_EQ(test::read_bytes(path), before);
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"snap.h5"});
  EXPECT_EQ(read_particles<3>(path).store.size(), 20u);
}

}  // namespace
}  // namespace virial::io
