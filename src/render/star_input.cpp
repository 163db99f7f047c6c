//! Reading the stars of a snapshot for stellar-mass maps and giving each an
//! adaptive smoothing length from its neighbours.
#include "render/star_input.hpp"

#include <algorithm>
#include <cmath>

#include "io/hdf5_util.hpp"
#include "io/snapshot.hpp"
#include "io/snapshot_files.hpp"
#include "render/neighbour_distance.hpp"
#include "render/snapshot_datasets.hpp"

namespace virial::render {
namespace {

const char* const kStars = "PartType4";
const char* const kStar = "star";

//! Appends the stars of one file (a whole snapshot or one piece of a set).
void append_stars(const std::string& piece, const io::FileSummary& f, GasInput& g) {
  const std::size_t n = f.count[4];
  if (n == 0) return;
  io::h5::QuietErrors quiet;
  io::h5::Handle file = io::h5::open_readonly(piece);
  if (!file.valid()) fail_snapshot(piece, "cannot be opened as HDF5");
  const auto pos = read_group_positions(file.get(), piece, kStars, n, kStar);
  const auto mass = read_group_masses(file.get(), piece, f, 4, n, kStar);
  check_each(
      piece, pos, "PartType4/Coordinates", [](const Vec<3>& x) { return x.allFinite(); },
      "is NaN or infinite");
  check_each(
      piece, mass, "PartType4/Masses", [](double m) { return m > 0 && std::isfinite(m); },
      "is not a positive number");
  g.pos.insert(g.pos.end(), pos.begin(), pos.end());
  g.mass.insert(g.mass.end(), mass.begin(), mass.end());
}

}  // namespace

GasInput read_stars(const std::string& path, const std::string& kernel) {
  const io::FileSummary f = io::inspect(path);
  if (f.dimension != 3)
    fail_snapshot(path, "is " + std::to_string(f.dimension) +
                            "D; render draws projections and slices of 3D snapshots");
  if (f.format.rfind("HDF5", 0) != 0)
    fail_snapshot(path, "is " + f.format +
                            "; --quantity stellar-mass reads the stars (PartType4) of HDF5 "
                            "snapshots only (write the snapshot as HDF5)");
  const io::SnapshotFiles files = io::find_snapshot_files(path);
  const std::uint64_t total = files.total[4];
  if (total == 0)
    fail_snapshot(path,
                  "has no stars (PartType4), which --quantity stellar-mass maps; render a "
                  "snapshot of a run that has formed stars ([star_formation]), or map the gas "
                  "with --quantity column-density");
  if (total < 2)
    fail_snapshot(path,
                  "has a single star (PartType4); --quantity stellar-mass smooths each star over "
                  "the distance to its nearest stars and needs at least 2; render a later "
                  "snapshot, or see the star as a dot on a gas map");

  GasInput g;
  g.path = path;
  g.particles = "stars";
  for (std::size_t i = 0; i < files.paths.size(); ++i) {
    const io::FileSummary piece = files.paths.size() > 1 ? io::inspect_piece(files.paths[i]) : f;
    if (i == 0) read_header(files.paths[i], piece, g);
    append_stars(files.paths[i], piece, g);
  }
  if (g.box.periodic)
    for (auto& x : g.pos) x = g.box.wrap(x);

  const int k = static_cast<int>(std::min<std::uint64_t>(kStarNeighbours, g.pos.size()));
  g.h = kth_nearest_distance(g.pos, g.box, k);
  for (std::size_t i = 0; i < g.h.size(); ++i)
    if (!(g.h[i] > 0))
      fail_snapshot(path, "star " + std::to_string(i) + " shares its position with " +
                              std::to_string(k - 1) +
                              " other stars (PartType4/Coordinates), so no smoothing length "
                              "holds " +
                              std::to_string(k) + " stars; give the stars distinct positions");
  read_run_extras(files.paths.front(), kernel, g);
  return g;
}

}  // namespace virial::render
