#pragma once
//! Sinks (PartType3) and stars (PartType4) marked on gas pictures: where each
//! one inside the view falls on the pixel grid.
#include <string>
#include <vector>

#include "core/box.hpp"
#include "core/vec.hpp"
#include "render/render.hpp"

namespace virial::render {

//! Point particles of a snapshot drawn on top of the gas.
struct PointParticles {
  std::vector<Vec<3>> sinks;             //!< sink positions [L]
  std::vector<double> accretion_radius;  //!< per sink [L] (0 when the file has none)
  std::vector<Vec<3>> stars;             //!< star positions [L]
};

//! PartType3 Coordinates and AccretionRadius, PartType4 Coordinates of the
//! HDF5 snapshot `path` (empty for other formats and for types it does not
//! have). Throws InputError naming the file and dataset when a present group
//! has no readable Coordinates, or the shapes do not match the header, with
//! --no-sinks as the way round.
PointParticles read_point_particles(const std::string& path);

//! One mark on a picture, in map pixel coordinates: u along the first image
//! axis from the window's left edge, v along the second from its bottom edge
//! (pixel (i, j) spans [i, i + 1) x [j, j + 1)).
struct Marker {
  double u = 0, v = 0;
  double radius = 0;  //!< the accretion radius in pixels (0 for stars)
  bool star = false;
};

//! The marks of `pts` on `pic`: every sink (and star) whose projection falls
//! inside the window (within its accretion radius of an edge), along the
//! line of sight within pic.half_depth of the centre plus its accretion
//! radius (slices: the plane cuts its accretion sphere; stars: within one
//! pixel of the plane). Periodic boxes: every image along the image axes
//! that falls inside the window, the separation along the line of sight taken
//! to the nearest image.
std::vector<Marker> markers(const Picture& pic, const Box<3>& box, const PointParticles& pts);

}  // namespace virial::render
