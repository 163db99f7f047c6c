//! Reading a run back for `virial restart` (driver/resume.hpp).
#include "driver/resume.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "io/file_util.hpp"
#include "parallel/collective.hpp"

namespace virial::driver {
namespace fs = std::filesystem;

std::string checkpoint_piece(const std::string& dir, int r, int P) {
  return (fs::path(dir) / "restart" / ("process-" + std::to_string(r) + "-of-" + std::to_string(P)))
      .string();
}

namespace {

//! Several processes: each reads its piece's main file; when any cannot, all
//! read their previous file, so that the pieces stay of one step.
template <int Dim>
io::CheckpointState read_pieces(const std::string& dir, const parallel::Communicator& comm,
                                ParticleStore<Dim>& store, Box<Dim>& box) {
  const std::string piece = checkpoint_piece(dir, comm.rank(), comm.size());
  io::CheckpointState cs;
  try {
    parallel::run_collectively(
        comm, [&] { cs = io::read_checkpoint_file(piece, io::CheckpointFile::Main, store, box); });
  } catch (const InputError& e) {  // thrown on every process
    const std::string prev = io::checkpoint_path(piece, io::CheckpointFile::Previous);
    if (io::is_dimension_mismatch(e) || !parallel::all_true(comm, io::file_exists(prev))) throw;
    // The newest step among the main files that can still be read.
    const auto mine = io::checkpoint_step(io::checkpoint_path(piece, io::CheckpointFile::Main));
    const std::int64_t newest =
        comm.allreduce(mine ? static_cast<std::int64_t>(*mine) : -1, parallel::Op::Max);
    parallel::run_collectively(comm, [&] {
      cs = io::read_checkpoint_file(piece, io::CheckpointFile::Previous, store, box);
    });
    const std::string pieces = "'" + dir + "/restart/process-R-of-" + std::to_string(comm.size());
    if (comm.is_root())
      std::cerr << io::fallback_warning(
                       e.what(), "the checkpoint.h5 files",
                       newest >= 0 ? std::optional<std::uint64_t>(newest) : std::nullopt,
                       "every process's checkpoint.prev.h5 in " + pieces + "/restart'", cs.step)
                << std::endl;
  }
  // The pieces must be of one moment (a crash between two processes'
  // writes could leave one a step behind).
  const std::uint64_t lo = comm.allreduce(std::uint64_t{cs.step}, parallel::Op::Min);
  const std::uint64_t hi = comm.allreduce(std::uint64_t{cs.step}, parallel::Op::Max);
  if (lo != hi)
    throw InputError("the checkpoint pieces in '" + dir + "/restart' are from different steps (" +
                     std::to_string(lo) + " to " + std::to_string(hi) +
                     "): a process's last write failed; the run cannot continue from them");
  return cs;
}

//! The number of columns the header line "# step time ..." names (0 when there is none).
std::size_t header_columns(const std::string& line) {
  std::istringstream in(line.substr(1));
  std::vector<std::string> names;
  for (std::string w; in >> w;) names.push_back(w);
  return !names.empty() && names[0] == "step" ? names.size() : 0;
}

//! The step of a whole row (`columns` fields, the first a step number), or
//! nothing when the row is not one.
std::optional<std::uint64_t> row_step(const std::string& line, std::size_t columns) {
  std::istringstream in(line);
  std::vector<std::string> fields;
  for (std::string w; in >> w;) fields.push_back(w);
  if (fields.empty() || (columns > 0 && fields.size() != columns)) return std::nullopt;
  const std::string& s = fields[0];
  if (s.empty() || s.size() > 19 || s.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return std::stoull(s);
}

}  // namespace

template <int Dim>
io::CheckpointState read_run_checkpoint(const std::string& dir, const parallel::Communicator& comm,
                                        ParticleStore<Dim>& store, Box<Dim>& box) {
  if (comm.size() > 1) return read_pieces(dir, comm, store, box);
  std::string warning;
  io::CheckpointState cs = io::read_checkpoint(dir, store, box, &warning);
  if (!warning.empty()) std::cerr << warning << std::endl;
  return cs;
}

void truncate_statistics(const std::string& path, std::uint64_t step) {
  std::ifstream in(path);
  if (!in) return;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  in.close();
  std::string text;
  std::size_t columns = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (columns == 0) columns = header_columns(line);
      text += line + "\n";
      continue;
    }
    const auto s = row_step(line, columns);
    if (!s && k + 1 == lines.size()) {
      std::cerr << "virial: warning: '" << path << "' line " << k + 1
                << " is not a whole row (the run was stopped while writing it); dropped"
                << std::endl;
      break;
    }
    if (!s)
      throw InputError("'" + path + "' line " + std::to_string(k + 1) +
                       " is not a row of statistics (step number and " + std::to_string(columns) +
                       " columns expected): repair or remove the line, then restart");
    if (*s > step) break;
    text += line + "\n";
  }
  io::write_text_atomically(path, text);
}

#define VIRIAL_INSTANTIATE(D)                          \
  template io::CheckpointState read_run_checkpoint<D>( \
      const std::string&, const parallel::Communicator&, ParticleStore<D>&, Box<D>&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::driver
