#pragma once
//! What the snapshot readers share (io/snapshot_read.cpp reads particles,
//! io/snapshot_inspect.cpp summarises files): format detection, the checked
//! HDF5 header, error messages that name the file.
#include <array>
#include <cstdint>
#include <string>

#include "core/units.hpp"
#include "io/hdf5_util.hpp"

namespace virial::io::read_detail {

//! 'path' in quotes, for messages.
std::string quoted(const std::string& path);
//! Throws InputError with the file name in front.
[[noreturn]] void fail(const std::string& path, const std::string& msg);

enum class Format { Hdf5, Gadget, Unknown };
//! The file's format from its first bytes (HDF5 also after a user block).
Format detect(const std::string& path);
//! Opens an HDF5 file for reading; fails naming it if it cannot.
h5::Handle open_hdf5(const std::string& path);

//! The GADGET/SWIFT /Header of a file.
struct Header {
  std::array<std::uint64_t, 6> count{};  // NumPart_ThisFile
  std::array<std::uint64_t, 6> total{};  // NumPart_Total (with the high words)
  std::array<double, 6> mass_table{};
  double time = 0, redshift = 0, softening = 0;
  double omega0 = 0, omega_lambda = 0, hubble_param = 1;
  std::array<double, 3> box{};
  bool box_vector = false;
  int num_files = 1;
  int dimension = 3;
  UnitSystem units;
};

//! Reads and checks /Header; allow_pieces: a file of a multi-file snapshot
//! is fine (read_particle_parts, inspect_piece).
Header read_header(hid_t file, const std::string& path, bool allow_pieces = false);
//! "float64", "int32", ... (messages, `virial info`).
std::string type_name(const h5::DatasetInfo& d);

}  // namespace virial::io::read_detail
