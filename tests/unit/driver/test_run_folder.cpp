//! The files of a run's folder: which are a run's outputs (refused without
//! --overwrite, deleted with it) and the statistics rows a restart keeps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "driver/output_dir.hpp"
#include "driver/resume.hpp"

namespace virial::driver {
namespace {
namespace fs = std::filesystem;

class RunFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("virial_run_folder_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& rel) const { return (dir_ / rel).string(); }
  void touch(const std::string& rel, const std::string& text = "x") const {
    fs::create_directories(fs::path(path(rel)).parent_path());
    std::ofstream(path(rel)) << text;
  }
  std::string read(const std::string& rel) const {
    std::ifstream in(path(rel));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(RunFolder, AFreshOrForeignFolderIsUnused) {
  EXPECT_NO_THROW(check_output_dir_unused(path("missing"), false));
  touch("ics.h5");
  touch("notes.txt");
  touch("snapshot_12.h5");  // not four digits: not a name a run writes
  touch("restart/README");
  EXPECT_TRUE(run_outputs(dir_.string()).empty());
  EXPECT_NO_THROW(check_output_dir_unused(dir_.string(), false));
}

TEST_F(RunFolder, AnotherRunsOutputsAreRefusedWithoutOverwrite) {
  touch("snapshot_0000.h5");
  touch("snapshot_0003.1.h5");
  touch("snapshot_0004.1.hdf5");  // the pieces' names of runs on several processes
  touch("statistics.txt");
  touch("restart/checkpoint.h5");
  touch("restart/process-1-of-2/restart/checkpoint.prev.h5");
  const std::vector<std::string> want{
      "restart/checkpoint.h5", "restart/process-1-of-2/restart/checkpoint.prev.h5",
      "snapshot_0000.h5",      "snapshot_0003.1.h5",
      "snapshot_0004.1.hdf5",  "statistics.txt"};
  EXPECT_EQ(run_outputs(dir_.string()), want);
  try {
    check_output_dir_unused(dir_.string(), false);
    FAIL() << "a folder with another run's outputs was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'" + dir_.string() + "'"), std::string::npos) << m;
    EXPECT_NE(m.find("--overwrite"), std::string::npos) << m;
    EXPECT_NE(m.find("restart/checkpoint.h5"), std::string::npos) << m;
    EXPECT_NE(m.find("and 3 more"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(check_output_dir_unused(dir_.string(), true));
  // One file of them is enough.
  fs::remove_all(dir_);
  touch("params-used.toml");
  EXPECT_THROW(check_output_dir_unused(dir_.string(), false), InputError);
}

TEST_F(RunFolder, OverwriteDeletesOnlyTheRunsFiles) {
  for (const char* f :
       {"snapshot_0000.h5", "snapshot_0001.h5.tmp", "snapshot_0002.0.h5", "statistics.txt",
        "sinks.txt", "params-used.toml", "restart/checkpoint.h5", "restart/checkpoint.prev.h5",
        "restart/process-0-of-2/restart/checkpoint.h5"})
    touch(f);
  touch("snapshot_0005.h5");      // the new run's IC file: kept
  touch("snapshot_0006.0.h5");    // a piece of another run's IC set: kept
  touch("snapshot_0007.0.hdf5");  // a set named by its stem: kept
  touch("snapshot_0007.1.hdf5");
  touch("snapshot_0002.1.hdf5");  // a piece of an old output: deleted
  touch("ics.h5");
  touch("evrard.png");
  clear_run_outputs(dir_.string(),
                    {path("snapshot_0005.h5"), path("snapshot_0006.h5"), path("snapshot_0007")});
  std::vector<std::string> left;
  for (const auto& e : fs::recursive_directory_iterator(dir_))
    left.push_back(fs::relative(e.path(), dir_).string());
  std::sort(left.begin(), left.end());
  const std::vector<std::string> want{"evrard.png",           "ics.h5",
                                      "snapshot_0005.h5",     "snapshot_0006.0.h5",
                                      "snapshot_0007.0.hdf5", "snapshot_0007.1.hdf5"};
  EXPECT_EQ(left, want);
  // A folder under restart/ that holds something else stays, with it.
  touch("restart/checkpoint.h5");
  touch("restart/mine.txt");
  clear_run_outputs(dir_.string(), {});
  EXPECT_TRUE(fs::exists(path("restart/mine.txt")));
  EXPECT_FALSE(fs::exists(path("restart/checkpoint.h5")));
}

const std::string kHeader = "# step time dt\n";

TEST_F(RunFolder, StatisticsKeepTheRowsUpToTheCheckpoint) {
  touch("statistics.txt", kHeader + "0 0 0\n1 0.1 0.1\n2 0.2 0.1\n3 0.3 0.1\n");
  truncate_statistics(path("statistics.txt"), 2);
  EXPECT_EQ(read("statistics.txt"), kHeader + "0 0 0\n1 0.1 0.1\n2 0.2 0.1\n");
  EXPECT_FALSE(fs::exists(path("statistics.txt.tmp")));
  EXPECT_NO_THROW(truncate_statistics(path("missing.txt"), 2));
  EXPECT_FALSE(fs::exists(path("missing.txt")));
}

// A run killed while writing a row leaves part of it: the restart drops it
// with a warning, whether or not the part begins with a step number.
TEST_F(RunFolder, StatisticsDropAPartialLastRowWithAWarning) {
  for (const std::string tail : {"2 0.2", "2 0.2 0.1 0.7", "x7 ", "1e3 0.2 0.1"}) {
    touch("statistics.txt", kHeader + "0 0 0\n1 0.1 0.1\n" + tail);
    ::testing::internal::CaptureStderr();
    ASSERT_NO_THROW(truncate_statistics(path("statistics.txt"), 5)) << tail;
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(read("statistics.txt"), kHeader + "0 0 0\n1 0.1 0.1\n") << tail;
    EXPECT_NE(err.find("warning"), std::string::npos) << err;
    EXPECT_NE(err.find(path("statistics.txt") + "' line 4"), std::string::npos) << err;
  }
}

TEST_F(RunFolder, StatisticsWithAGarbledRowBeforeTheLastAreAnInputError) {
  const std::string text = kHeader + "0 0 0\nabc\n2 0.2 0.1\n";
  touch("statistics.txt", text);
  try {
    truncate_statistics(path("statistics.txt"), 5);
    FAIL() << "a garbled row was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path("statistics.txt") + "' line 3"), std::string::npos) << m;
  }
  EXPECT_EQ(read("statistics.txt"), text) << "the file is left as it was";
}

}  // namespace
}  // namespace virial::driver
