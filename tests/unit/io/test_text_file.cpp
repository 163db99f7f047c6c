//! io::write_text_atomically: the whole new text or the old file, and the
//! run's error type (naming the file) when the replacement fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "io/file_util.hpp"
#include "io_test_util.hpp"

namespace virial::io {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TextFile, ReplacesTheFileAndLeavesNoTemporary) {
  test::TempDir dir;
  const std::string path = dir.file("params-used.toml");
  write_text_atomically(path, "a = 1\n");
  write_text_atomically(path, "b = 2\n");
  EXPECT_EQ(read_text(path), "b = 2\n");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

// A rename that fails (here: a non-empty folder of the file's name) is a
// RuntimeFailure naming the file, not std::filesystem's filesystem_error,
// and removes the temporary file.
TEST(TextFile, AFailedRenameIsARuntimeFailureNamingTheFile) {
  test::TempDir dir;
  const std::string path = dir.file("statistics.txt");
  std::filesystem::create_directories(path + "/inside");
  try {
    write_text_atomically(path, "x\n");
    FAIL() << "the write into a folder's name succeeded";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("'" + path + "'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(TextFile, AnUnwritableFolderIsARuntimeFailure) {
  test::TempDir dir;
  EXPECT_THROW(write_text_atomically(dir.file("no/such/folder/x.txt"), "x\n"), RuntimeFailure);
}

}  // namespace
}  // namespace virial::io
