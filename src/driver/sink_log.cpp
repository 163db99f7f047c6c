//! The sinks.txt log (driver/sink_log.hpp).
#include "driver/sink_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "parallel/exchange.hpp"

namespace virial::driver {
namespace fs = std::filesystem;
namespace {

constexpr const char* kColumns = "# step time ID mass x y z vx vy vz dM_dt\n";

//! One parsed data row: step, time, ID, mass (the rest is not needed back).
struct Row {
  std::uint64_t step;
  double time;
  std::uint64_t id;
  double mass;
};

//! Parses a data row; false for a garbled one (a run killed mid-write).
bool parse_row(const std::string& line, Row& r) {
  std::istringstream in(line);
  double rest[7];
  if (!(in >> r.step >> r.time >> r.id >> r.mass)) return false;
  for (double& v : rest)
    if (!(in >> v)) return false;
  return true;
}

std::string header(const std::optional<UnitSystem>& units) {
  std::string h =
      "# sinks.txt: one row per sink at each step in which a sink formed or its mass changed, "
      "and at each snapshot time; dM_dt = mass change since the sink's previous row / the time "
      "between them (0 in its first row)\n";
  h += kColumns;
  char buf[256];
  if (units)
    std::snprintf(buf, sizeof buf,
                  "# units: code units: time T, mass M, x y z L, vx vy vz L/T, dM_dt M/T with "
                  "L = %.10g cm, M = %.10g g, T = %.10g s\n",
                  units->length_in_cm, units->mass_in_g, units->time_in_s());
  else
    std::snprintf(buf, sizeof buf,
                  "# units: code units: time T, mass M, x y z L, vx vy vz L/T, dM_dt M/T (no "
                  "physical units: no [units] and none in the IC file)\n");
  return h + buf;
}

}  // namespace

std::vector<SinkState> gather_sinks(const ParticleStore<3>& s, const parallel::Communicator* comm) {
  std::vector<SinkState> mine;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == ParticleType::Sink)
      mine.push_back({s.id[i],
                      s.mass[i],
                      {s.pos[i][0], s.pos[i][1], s.pos[i][2]},
                      {s.vel[i][0], s.vel[i][1], s.vel[i][2]}});
  std::vector<SinkState> all =
      comm && comm->size() > 1
          ? parallel::exchange_values<SinkState>(*comm, std::span<const SinkState>(mine),
                                                 std::vector<int>(mine.size(), 0))
          : std::move(mine);
  std::sort(all.begin(), all.end(),
            [](const SinkState& a, const SinkState& b) { return a.id < b.id; });
  return all;
}

SinkLog::SinkLog(const std::string& path, bool append, std::uint64_t step,
                 const std::optional<UnitSystem>& units)
    : path_(path) {
  const bool resume = append && fs::exists(path);
  if (resume) read_back(step);
  file_ = std::fopen(path.c_str(), resume ? "a" : "w");
  if (!file_)
    throw RuntimeFailure("cannot open '" + path + "' for writing: " + std::strerror(errno) +
                         " (check that the output directory is writable)");
  if (!resume) {
    std::fputs(header(units).c_str(), file_);
    std::fflush(file_);
  }
}

SinkLog::~SinkLog() {
  if (file_) std::fclose(file_);
}

void SinkLog::read_back(std::uint64_t step) {
  std::ifstream in(path_);
  std::string kept, line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      kept += line + "\n";
      continue;
    }
    Row r;
    if (!parse_row(line, r) || r.step > step) break;
    last_[r.id] = {r.time, r.mass};
    kept += line + "\n";
  }
  in.close();
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << kept;
    out.flush();
    if (!out)
      throw RuntimeFailure("cannot rewrite '" + path_ +
                           "' for the restart (is the disk full or the folder read-only?)");
  }
  std::error_code ec;
  fs::rename(tmp, path_, ec);
  if (ec) throw RuntimeFailure("cannot replace '" + path_ + "' for the restart: " + ec.message());
}

void SinkLog::record(std::uint64_t step, double time, std::span<const SinkState> sinks, bool due) {
  bool changed = false;
  for (const SinkState& k : sinks) {
    const auto it = last_.find(k.id);
    changed = changed || it == last_.end() || it->second.mass != k.mass;
  }
  if (!(due || changed) || sinks.empty()) return;
  int n = 0;
  for (const SinkState& k : sinks) {
    const auto it = last_.find(k.id);
    double rate = 0;
    if (it != last_.end() && time > it->second.time)
      rate = (k.mass - it->second.mass) / (time - it->second.time);
    n = std::fprintf(file_, "%llu %.17g %llu %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.10e\n",
                     static_cast<unsigned long long>(step), time,
                     static_cast<unsigned long long>(k.id), k.mass, k.x[0], k.x[1], k.x[2], k.v[0],
                     k.v[1], k.v[2], rate);
    if (n < 0) break;
    last_[k.id] = {time, k.mass};
  }
  if (n < 0 || std::fflush(file_) != 0)
    throw RuntimeFailure("writing '" + path_ + "' failed: " + std::strerror(errno) +
                         " (is the disk full?)");
}

}  // namespace virial::driver
