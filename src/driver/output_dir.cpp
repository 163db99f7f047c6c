//! A new run's output folder (driver/output_dir.hpp).
#include "driver/output_dir.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "core/errors.hpp"

namespace virial::driver {
namespace fs = std::filesystem;
namespace {

//! A file name a run writes in its output folder (a .tmp is one being written).
bool is_run_file(const std::string& name) {
  static const std::regex pattern(
      R"((snapshot_[0-9]{4,}(\.[0-9]+)?\.(h5|hdf5)|statistics\.txt|sinks\.txt|params-used\.toml)(\.tmp)?)");
  return std::regex_match(name, pattern);
}

//! A file name of the checkpoints (restart/ and its process-R-of-P/restart/).
bool is_checkpoint_file(const std::string& name) {
  static const std::regex pattern(R"(checkpoint(\.prev)?\.h5(\.tmp)?)");
  return std::regex_match(name, pattern);
}

//! The process pieces' folders under restart/ ("process-R-of-P").
bool is_piece_folder(const std::string& name) {
  static const std::regex pattern(R"(process-[0-9]+-of-[0-9]+)");
  return std::regex_match(name, pattern);
}

void add_checkpoints(const fs::path& base, const fs::path& rel, std::vector<std::string>& out) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(base / rel, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file(ec) && is_checkpoint_file(name)) out.push_back((rel / name).string());
  }
}

}  // namespace

std::vector<std::string> run_outputs(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path base(dir);
  for (const auto& e : fs::directory_iterator(base, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file(ec) && is_run_file(name)) out.push_back(name);
  }
  const fs::path restart("restart");
  add_checkpoints(base, restart, out);
  for (const auto& e : fs::directory_iterator(base / restart, ec))
    if (e.is_directory(ec) && is_piece_folder(e.path().filename().string()))
      add_checkpoints(base, restart / e.path().filename() / "restart", out);
  std::sort(out.begin(), out.end());
  return out;
}

void check_output_dir_unused(const std::string& dir, bool overwrite) {
  if (overwrite) return;
  const std::vector<std::string> found = run_outputs(dir);
  if (found.empty()) return;
  std::string names;
  const std::size_t shown = std::min<std::size_t>(found.size(), 3);
  for (std::size_t k = 0; k < shown; ++k) names += (k ? ", " : "") + found[k];
  if (found.size() > shown) names += " and " + std::to_string(found.size() - shown) + " more";
  throw InputError("output directory '" + dir + "' holds another run's outputs (" + names +
                   "): a new run would mix with them. Choose another folder ([output] dir or "
                   "--out), continue that run with `virial restart " +
                   dir +
                   "`, or pass --overwrite to delete its outputs first (other files are kept)");
}

void clear_run_outputs(const std::string& dir, const std::vector<std::string>& keep) {
  const fs::path base(dir);
  // A kept file, or any file of a kept snapshot: the pieces NAME.K.hdf5 (or
  // NAME.K.h5) of a set kept by its stem NAME, NAME.h5 or one of its pieces.
  static const std::regex suffix(R"((\.[0-9]+)?\.(h5|hdf5)$)");
  auto snapshot_of = [](const fs::path& p) { return std::regex_replace(p.string(), suffix, ""); };
  auto kept = [&](const fs::path& p) {
    std::error_code ec;
    const fs::path file = fs::weakly_canonical(p, ec);
    for (const std::string& k : keep) {
      const fs::path want = fs::weakly_canonical(k, ec);
      if (want == file || snapshot_of(want) == snapshot_of(file)) return true;
    }
    return false;
  };
  for (const std::string& rel : run_outputs(dir)) {
    const fs::path p = base / rel;
    if (kept(p)) continue;
    std::error_code ec;
    if (!fs::remove(p, ec) && ec)
      throw RuntimeFailure("--overwrite: cannot delete '" + p.string() + "': " + ec.message() +
                           " (fix the folder's permissions or choose another folder)");
  }
  // The checkpoint folders, when nothing else is in them (never recursive).
  std::error_code ec;
  const fs::path restart = base / "restart";
  for (const auto& e : fs::directory_iterator(restart, ec))
    if (e.is_directory(ec) && is_piece_folder(e.path().filename().string())) {
      fs::remove(e.path() / "restart", ec);
      fs::remove(e.path(), ec);
    }
  fs::remove(restart, ec);
}

void make_output_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("output directory '" + dir + "' cannot be created: " + ec.message() +
                     " (set [output] dir or --out to a writable folder)");
  }
  const std::string probe = (fs::path(dir) / ".virial-write-test").string();
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) {
    throw InputError("output directory '" + dir +
                     "' is not writable (set [output] dir or --out to a writable folder)");
  }
  std::fclose(f);
  fs::remove(probe, ec);
}

}  // namespace virial::driver
