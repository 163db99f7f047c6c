//! `--map MAP.h5`: the rendered numbers as HDF5, written atomically like the
//! snapshots (io::h5::write_file_atomically).
#include <string>
#include <vector>

#include "io/hdf5_util.hpp"
#include "render/picture_file.hpp"

namespace virial::render {

void write_map(const std::string& path, const Picture& pic, const std::string& snapshot,
               const ShownUnits& units) {
  const std::size_t n = static_cast<std::size_t>(pic.n);
  // Map[i][j]: i along the first image axis (the buffer holds j * n + i).
  std::vector<double> data(n * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) data[i * n + j] = pic.values[j * n + i];
  io::h5::write_file_atomically(path, "map", [&](hid_t file) {
    io::h5::Handle ds =
        io::h5::write_dataset(file, "Map", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n, n}, data.data());
    const hid_t d = ds.get();
    io::h5::write_attr(d, "Extent", std::vector<double>(pic.extent.begin(), pic.extent.end()));
    io::h5::write_attr(d, "Quantity", pic.quantity);
    const char* names[3] = {"x", "y", "z"};
    io::h5::write_attr(d, "Axes",
                       std::string(names[pic.axes[0]]) + "," + std::string(names[pic.axes[1]]));
    io::h5::write_attr(d, "Label", pic.label);
    io::h5::write_attr(d, "Kind", std::string(pic.slice ? "slice" : "projection"));
    io::h5::write_attr(d, "Time", pic.time);
    io::h5::write_attr(d, "Redshift", pic.redshift);
    io::h5::write_attr(d, "Snapshot", snapshot);
    io::h5::write_attr(d, "Units", units.physical ? units.value_unit : std::string("code units"));
    if (units.physical) {
      io::h5::write_attr(d, "ToCGS", units.value_factor);
      io::h5::write_attr(d, "ExtentToCM", units.length_to_cm);
    }
  });
}

}  // namespace virial::render
