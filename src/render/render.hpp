#pragma once
//! `virial render`: column density, mass-weighted projections and slices of
//! SPH gas, and the projected mass of stars, on a square pixel grid (Price
//! 2007, PASA 24, 159).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "render/column_kernel.hpp"
#include "render/gas_input.hpp"

namespace virial::render {

//! Where to look and what to show (the command's options).
struct View {
  //! column-density | stellar-mass | density | temperature | FIELD
  std::string quantity = "column-density";
  bool slice = false;  //!< slice through the centre instead of a projection
  int axis = 2;        //!< line of sight: 0 = x, 1 = y, 2 = z
  std::optional<std::array<double, 3>> center;  //!< window centre [L]; default: box / particles
  std::optional<double> width;                  //!< window side [L]; default: box / particles
  std::optional<double> depth;  //!< slab thickness along the line of sight [L]; none = all
  int pixels = 800;             //!< pixels per side
};

//! The two image axes for a line of sight (z shows (x, y), y shows (x, z), x shows (y, z)).
std::array<int, 2> image_axes(int axis);

//! A rendered map with what the picture needs to label it.
struct Picture {
  int n = 0;                       //!< pixels per side
  std::array<double, 4> extent{};  //!< outer pixel edges: xmin, xmax, ymin, ymax [L]
  std::vector<double> values;      //!< pixel (i, j) at j * n + i; i along the first image axis
  std::string quantity;            //!< the --quantity name
  std::string label;               //!< colour-bar label with units (code units)
  std::string name;                //!< the label without its units, e.g. "column density"
  std::array<int, 2> axes{};       //!< image axes (0, 1, 2 = x, y, z)
  bool slice = false;
  double los_center = 0;  //!< the window centre along the line of sight [L]
  //! Half the thickness of what is shown along the line of sight [L]: 0 for
  //! slices, depth / 2 for slabs, infinite for whole projections.
  double half_depth = 0;
  double time = 0, redshift = 0;
  bool cosmological = false;
};

//! Renders `gas` as `view` asks. Projections: pixel averages of the column
//! density (stellar-mass: of the stars' mass, `gas` from read_stars; else of
//! the mass-weighted line-of-sight mean of the field) over the
//! whole line of sight (periodic images wrapped) or the slab |dz| < depth / 2;
//! slices: the SPH interpolant at pixel centres in the plane through the
//! centre (density: sum m W; other fields normalised by sum (m / rho) W).
//! Throws InputError for a window outside the box or away from every
//! particle, a non-positive width, depth or pixel count, column-density or
//! stellar-mass with --slice, and stellar-mass of gas or another quantity of
//! stars.
Picture render(const GasInput& gas, const View& view, const KernelTables& kernel);

}  // namespace virial::render
