//! Finding the files of a snapshot set (io/snapshot_files.hpp).
#include "io/snapshot_files.hpp"

#include <cstring>
#include <filesystem>
#include <utility>

#include "core/errors.hpp"
#include "io/file_util.hpp"
#include "io/snapshot.hpp"
#include "io/snapshot_read_detail.hpp"

namespace virial::io {

namespace {

// "NAME.h5" -> ("NAME", ".h5"), also .hdf5; other names keep no extension.
std::pair<std::string, std::string> split_extension(const std::string& path) {
  for (const char* ext : {".h5", ".hdf5"}) {
    const std::size_t n = std::strlen(ext);
    if (path.size() > n && path.compare(path.size() - n, n, ext) == 0)
      return {path.substr(0, path.size() - n), ext};
  }
  return {path, ""};
}

// "NAME.i.h5" -> "NAME.h5", "NAME.i" -> "NAME" (the set's name), or "" when
// path is not a piece name.
std::string set_name_of_piece(const std::string& path) {
  const auto [stem, ext] = split_extension(path);
  const std::size_t dot = stem.find_last_of('.');
  if (dot == std::string::npos || dot + 1 == stem.size()) return "";
  for (std::size_t k = dot + 1; k < stem.size(); ++k)
    if (stem[k] < '0' || stem[k] > '9') return "";
  return stem.substr(0, dot) + ext;
}

std::string in_quotes(const std::string& s) {
  return "'" + s + "'";
}

bool is_hdf5(const FileSummary& f) {
  return f.format.rfind("HDF5", 0) == 0;
}

}  // namespace

std::string piece_path(const std::string& path, int i, int n) {
  if (n == 1) return path;
  const auto [stem, ext] = split_extension(path);
  return stem + "." + std::to_string(i) + ext;
}

std::string written_piece_path(const std::string& path, int i, int n) {
  if (n == 1) return path;
  return split_extension(path).first + "." + std::to_string(i) + ".hdf5";
}

SnapshotFiles find_snapshot_files(const std::string& path) {
  SnapshotFiles out;
  std::string set;  // the set's name, whose pieces piece_path gives
  FileSummary first;
  if (file_exists(path)) {
    first = inspect_piece(path);
    if (first.num_files == 1) {
      out.paths = {path};
      out.counts = {first.count};
      out.total = first.count;
      out.hdf5 = is_hdf5(first);
      return out;
    }
    set = set_name_of_piece(path);
    if (set.empty())
      throw InputError("file " + in_quotes(path) + " is one of " + std::to_string(first.num_files) +
                       " files of a snapshot (NumFilesPerSnapshot) but its name is not "
                       "NAME.<i>.hdf5, NAME.<i>.h5 or NAME.<i>; rename the files NAME.0.hdf5 "
                       "... NAME." +
                       std::to_string(first.num_files - 1) + ".hdf5");
  } else {
    if (std::filesystem::exists(path)) read_detail::detect(path);  // a folder: its error
    // A set by its stem: NAME, NAME.hdf5 or NAME.h5 stand for NAME.0.hdf5 ...
    const auto [stem, ext] = split_extension(path);
    std::vector<std::string> names = {stem + ".hdf5", stem + ".h5"};
    if (ext.empty()) names.push_back(stem);  // N-GenIC's GADGET binaries NAME.0 ...
    std::string tried;
    for (const std::string& name : names) {
      const std::string zero = piece_path(name, 0, 2);
      tried += (tried.empty() ? "" : ", ") + in_quotes(zero);
      if (file_exists(zero)) {
        set = name;
        break;
      }
    }
    if (set.empty())
      throw InputError("cannot open " + in_quotes(path) +
                       ": no such file, nor the first file of a multi-file snapshot (" + tried +
                       "); check the path");
    first = inspect_piece(piece_path(set, 0, 2));
    if (first.num_files == 1) {
      // A lone NAME.0.hdf5 that says it is the whole snapshot.
      out.paths = {piece_path(set, 0, 2)};
      out.counts = {first.count};
      out.total = first.count;
      out.hdf5 = is_hdf5(first);
      return out;
    }
  }
  const int n = first.num_files;
  const std::string zero = piece_path(set, 0, n);
  if (path != zero && file_exists(zero)) first = inspect_piece(zero);  // named by a later piece
  out.hdf5 = is_hdf5(first);
  out.total = first.count_total;
  for (int i = 0; i < n; ++i) {
    const std::string p = piece_path(set, i, n);
    if (!file_exists(p))
      throw InputError("snapshot " + in_quotes(set) + " has " + std::to_string(n) +
                       " files (NumFilesPerSnapshot) but " + in_quotes(p) +
                       " is missing (copy every file of the snapshot)");
    const FileSummary f = i == 0 ? first : inspect_piece(p);
    const auto differs = [&](const std::string& what) {
      throw InputError("file " + in_quotes(p) + " of snapshot " + in_quotes(set) +
                       " differs from " + in_quotes(zero) + " in " + what +
                       " (files of different snapshots?)");
    };
    if (is_hdf5(f) != out.hdf5) differs("format (HDF5 and GADGET binary)");
    if (f.num_files != n)
      differs("NumFilesPerSnapshot (" + std::to_string(f.num_files) + " vs " + std::to_string(n) +
              ")");
    if (f.time != first.time) differs("Time");
    if (f.box_sides != first.box_sides) differs("BoxSize");
    if (f.dimension != first.dimension) differs("Dimension");
    if (f.count_total != first.count_total) differs("NumPart_Total");
    out.paths.push_back(p);
    out.counts.push_back(f.count);
  }
  for (int t = 0; t < 6; ++t) {
    std::uint64_t sum = 0;
    for (const auto& c : out.counts) sum += c[t];
    if (sum != out.total[t])
      throw InputError("snapshot " + in_quotes(set) + ": its " + std::to_string(n) +
                       " files hold " + std::to_string(sum) + " particles of type " +
                       std::to_string(t) + " but NumPart_Total in " + in_quotes(zero) + " says " +
                       std::to_string(out.total[t]) + " (a file is from another snapshot)");
  }
  return out;
}

}  // namespace virial::io
