//! Sink and star marks: reading them from the snapshot and placing them on
//! the pixel grid.
#include "render/markers.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "io/hdf5_util.hpp"
#include "io/snapshot_files.hpp"

namespace virial::render {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& msg) {
  throw InputError("render: snapshot '" + path + "': " + msg +
                   "; repair the file or draw the gas alone with --no-sinks");
}

std::vector<Vec<3>> read_positions(hid_t file, const std::string& path, const std::string& group) {
  const std::string ds = group + "/Coordinates";
  if (!io::h5::exists(file, ds)) fail(path, group + " has no Coordinates");
  try {
    const auto info = io::h5::dataset_info(file, ds);
    if (info.dims.size() != 2 || info.dims[1] != 3 ||
        (info.type_class != H5T_FLOAT && info.type_class != H5T_INTEGER))
      fail(path, ds + " is not N x 3 numbers");
    std::vector<Vec<3>> pos(info.dims[0]);
    if (!pos.empty()) io::h5::read_dataset(file, ds, H5T_NATIVE_DOUBLE, pos.data());
    for (const auto& x : pos)
      if (!x.allFinite()) fail(path, ds + " holds NaN or infinite values");
    return pos;
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    fail(path, "cannot read " + ds + ": " + e.what());
  }
}

//! Images x + k L of coordinate x inside [lo, hi] (x itself for open axes).
std::vector<double> images(double x, double lo, double hi, double period) {
  if (!(period > 0)) return {x};
  std::vector<double> out;
  for (double y = x + period * std::ceil((lo - x) / period); y <= hi; y += period) out.push_back(y);
  return out;
}

}  // namespace

namespace {

//! The sinks and stars of one HDF5 file, appended to p.
void append_point_particles(const std::string& path, PointParticles& p) {
  io::h5::QuietErrors quiet;
  if (H5Fis_hdf5(path.c_str()) <= 0) return;  // GADGET binaries carry no sinks
  io::h5::Handle file = io::h5::open_readonly(path);
  if (!file.valid()) return;
  if (io::h5::exists(file.get(), "PartType3")) {
    const std::vector<Vec<3>> sinks = read_positions(file.get(), path, "PartType3");
    std::vector<double> radius(sinks.size(), 0.0);
    if (io::h5::exists(file.get(), "PartType3/AccretionRadius")) {
      const auto info = io::h5::dataset_info(file.get(), "PartType3/AccretionRadius");
      if (info.dims.empty() || info.dims[0] != sinks.size())
        fail(path, "PartType3/AccretionRadius does not have one value per sink");
      if (!sinks.empty())
        io::h5::read_dataset(file.get(), "PartType3/AccretionRadius", H5T_NATIVE_DOUBLE,
                             radius.data());
      for (double& r : radius)
        if (!(r >= 0 && std::isfinite(r))) r = 0;  // drawn as the smallest mark
    }
    p.sinks.insert(p.sinks.end(), sinks.begin(), sinks.end());
    p.accretion_radius.insert(p.accretion_radius.end(), radius.begin(), radius.end());
  }
  if (io::h5::exists(file.get(), "PartType4")) {
    const std::vector<Vec<3>> stars = read_positions(file.get(), path, "PartType4");
    p.stars.insert(p.stars.end(), stars.begin(), stars.end());
  }
}

}  // namespace

PointParticles read_point_particles(const std::string& path) {
  PointParticles p;
  for (const std::string& piece : io::find_snapshot_files(path).paths)  // every piece of a set
    append_point_particles(piece, p);
  return p;
}

std::vector<Marker> markers(const Picture& pic, const Box<3>& box, const PointParticles& pts) {
  std::vector<Marker> out;
  const int los = 3 - pic.axes[0] - pic.axes[1];
  const double dx = (pic.extent[1] - pic.extent[0]) / pic.n;
  auto place = [&](const Vec<3>& x, double r, bool star) {
    double dz = x[los] - pic.los_center;
    if (box.periodic) dz -= box.size[los] * std::round(dz / box.size[los]);
    const double reach = star ? (pic.slice ? dx : pic.half_depth) : pic.half_depth + r;
    if (!(std::abs(dz) <= reach)) return;
    const int a = pic.axes[0], b = pic.axes[1];
    const double Lx = box.periodic ? box.size[a] : 0, Ly = box.periodic ? box.size[b] : 0;
    for (double xa : images(x[a], pic.extent[0] - r, pic.extent[1] + r, Lx))
      for (double xb : images(x[b], pic.extent[2] - r, pic.extent[3] + r, Ly)) {
        if (xa < pic.extent[0] - r || xa > pic.extent[1] + r || xb < pic.extent[2] - r ||
            xb > pic.extent[3] + r)
          continue;
        out.push_back({(xa - pic.extent[0]) / dx, (xb - pic.extent[2]) / dx, r / dx, star});
      }
  };
  for (std::size_t k = 0; k < pts.sinks.size(); ++k)
    place(pts.sinks[k], pts.accretion_radius[k], false);
  for (const auto& x : pts.stars) place(x, 0.0, true);
  return out;
}

}  // namespace virial::render
