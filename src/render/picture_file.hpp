#pragma once
//! Writing a rendered map: a PNG with colour bar, axis labels and title
//! (Cairo), and the numbers as HDF5 (`--map`), both atomically (temp + rename).
#include <string>
#include <string_view>
#include <vector>

#include "render/display_units.hpp"
#include "render/markers.hpp"
#include "render/render.hpp"

namespace virial::render {

//! Colour scaling of a picture.
struct ColourScale {
  bool log = false;              //!< log10 scaling
  double min = 0, max = 0;       //!< data values at the ends of the bar
  std::string cmap = "viridis";  //!< viridis | magma | inferno
};

//! The valid colour map names, for messages.
inline constexpr std::string_view kColourMaps = "viridis, magma, inferno";

//! The default range of a picture: [min, max] of the pixels; with log,
//! [max(smallest positive, max / 1e4), max]. Throws InputError when the map
//! has no positive pixel and log is asked for, naming `what`.
ColourScale auto_range(const Picture& pic, bool log, const std::string& what);

//! Writes `pic` as a PNG (the map 1:1 in pixels, a colour bar, axis labels
//! with `length_label` as the unit of length, and `title`) to `path`
//! atomically, with `marks` drawn on the map: sinks as a white circle of
//! their accretion radius (at least kMinMarkRadius pixels) on a black rim
//! with a white centre dot, stars as white dots. Throws InputError for an
//! unknown colour map or a missing output folder, RuntimeFailure when Cairo
//! cannot write.
void write_png(const std::string& path, const Picture& pic, const ColourScale& scale,
               const std::string& length_label, const std::string& title,
               const std::vector<Marker>& marks = {});

//! The smallest circle drawn for a sink [pixels], so that sinks whose
//! accretion radius is below a pixel are seen.
inline constexpr double kMinMarkRadius = 5.0;

//! Writes `pic` to `path` as HDF5: dataset `Map` (n x n pixel values in code
//! units, first index along the first image axis), attributes `Extent`
//! (xmin, xmax, ymin, ymax), `Quantity`, `Axes`, `Label`, `Kind`, `Time`,
//! `Redshift`, `Snapshot`, `Units` (the cgs unit of Map x ToCGS, or "code
//! units"), and with physical units `ToCGS` (Map x ToCGS is in Units) and
//! `ExtentToCM` (Extent x ExtentToCM is in physical cm).
void write_map(const std::string& path, const Picture& pic, const std::string& snapshot,
               const ShownUnits& units);

}  // namespace virial::render
