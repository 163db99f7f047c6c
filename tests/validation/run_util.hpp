#pragma once
//! Functions for validation problems that drive the built `virial` binary the
//! way a user does: make ICs, run a parameter file, read the outputs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace virial::validation {

//! A fresh folder under the build tree for one problem (removed first).
inline std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::current_path() / "validation-runs" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

//! Runs `virial ARGS`, echoing the command; returns the exit status.
inline int virial(const std::string& args) {
  const std::string cmd = std::string(VIRIAL_BINARY) + " " + args;
  std::printf("+ %s\n", cmd.c_str());
  std::fflush(stdout);
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

//! Path of a file in the source tree.
inline std::string source_path(const std::string& rel) {
  return (std::filesystem::path(VIRIAL_SOURCE_DIR) / rel).string();
}

//! statistics.txt as columns by name.
inline std::map<std::string, std::vector<double>> read_statistics(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, std::vector<double>> cols;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::istringstream h(line.substr(1));
    for (std::string n; h >> n;) names.push_back(n);
  }
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;  // the units line
    std::istringstream row(line);
    for (const auto& n : names) {
      double v;
      row >> v;
      cols[n].push_back(v);
    }
  }
  return cols;
}

}  // namespace virial::validation
