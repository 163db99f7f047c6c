//! Pictures in physical units (colour bar in cgs, axes in AU/pc/kpc by the
//! window's width, comoving kpc/h in cosmological snapshots, code units
//! without /Units) and the sink marks: their pixel positions and the PNG.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "render/display_units.hpp"
#include "render/markers.hpp"
#include "render/picture_file.hpp"
#include "render/render.hpp"
#include "render_test_util.hpp"

namespace virial::render {
namespace {

const KernelTables& cubic() {
  static const KernelTables k("cubic");
  return k;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

// A 16^3 lattice of rho = 1 in a periodic box of side 0.01 pc, units pc,
// Msun, km/s: Sigma = rho L = 0.01 Msun pc^-2 everywhere. By hand
// 1 Msun pc^-2 = 1.989e33 g / (3.085678e18 cm)^2 = 2.0889766e-4 g cm^-2, so
// Sigma = 2.0889766e-6 g cm^-2; the box is 0.01 pc = 2062.648 AU wide, shown
// in AU. Measured: the factor equal to the hand value to its 8 digits; mean
// map 2.089264e-6 (1.4e-4 above: the lattice's ripple); tolerance 1e-7 on the
// factor, 1 % on the map.
TEST(ShownUnits, ColumnDensityInGramsPerSquareCentimetreAndAxesInAU) {
  GasInput g = test::lattice_box(16, 1.0);
  g.units = UnitSystem{3.085678e18 * 0.01, 1.989e33 * 1e-6, 1e5};  // code length 0.01 pc
  // With code length 0.01 pc and mass 1e-6 Msun, rho L = 1 code unit is
  // 1e-6 Msun / (0.01 pc)^2 = 0.01 Msun pc^-2.
  View v;
  v.pixels = 32;
  const Picture pic = render(g, v, cubic());
  const ShownUnits u = shown_units(g, pic);
  EXPECT_TRUE(u.physical);
  EXPECT_NEAR(u.value_factor / 2.0889766e-6, 1.0, 1e-7);  // hand value rounded to 8 digits
  EXPECT_EQ(u.value_unit, "g cm^-2");
  EXPECT_EQ(u.length_unit, "AU");
  EXPECT_NEAR(u.length_factor, 2062.648342, 1e-5);
  EXPECT_DOUBLE_EQ(u.length_to_cm, 3.085678e16);
  const Picture shown = as_shown(pic, u);
  EXPECT_EQ(shown.label, "column density [g cm^-2]");
  std::printf("lattice Sigma: mean %.6e g cm^-2\n", mean(shown.values));
  EXPECT_NEAR(mean(shown.values) / 2.0889766e-6, 1.0, 0.01);
  EXPECT_NEAR(shown.extent[1] - shown.extent[0], 2062.648342, 1e-5);
  EXPECT_EQ(pic.label, "column density [code units; 1 = 2.08898e-06 g cm^-2]");  // the map's
}

// The unit of the axes follows the window: the largest of Mpc, kpc, pc, AU,
// km, cm that the window holds once.
TEST(ShownUnits, LengthUnitByTheWindowWidth) {
  EXPECT_EQ(length_unit_for(5e24).second, "Mpc");
  EXPECT_EQ(length_unit_for(3.1e21).second, "kpc");
  EXPECT_EQ(length_unit_for(3.0e21).second, "pc");
  EXPECT_EQ(length_unit_for(1e17).second, "AU");
  EXPECT_EQ(length_unit_for(1e12).second, "km");
  EXPECT_EQ(length_unit_for(5e4).second, "cm");
}

// Cosmological snapshot (a = 0.5, h = 0.7, kpc/h and 1e10 Msun/h): the
// density is shown physical, rho_code M L^-3 h^2 a^-3; by hand 1.989e43 /
// 3.085678e21^3 x 0.49 / 0.125 = 2.6538052e-21 g cm^-3 per code unit. The
// axes stay comoving kpc/h. Measured: exact to 1e-16; tolerance 1e-7 (the
// hand value's 8 digits).
TEST(ShownUnits, CosmologicalDensityIsPhysicalOnComovingAxes) {
  GasInput g = test::lattice_box(8, 1.0);
  g.units = UnitSystem{3.085678e21, 1.989e43, 1e5};
  g.cosmological = true;
  g.time = 0.5;
  g.redshift = 1.0;
  g.hubble = 0.7;
  View v;
  v.quantity = "density";
  v.slice = true;
  v.pixels = 8;
  const Picture pic = render(g, v, cubic());
  const ShownUnits u = shown_units(g, pic);
  EXPECT_NEAR(u.value_factor / 2.6538052e-21, 1.0, 1e-7);
  EXPECT_EQ(u.value_unit, "g cm^-3, physical");
  EXPECT_EQ(u.length_unit, "kpc/h, comoving");
  EXPECT_EQ(u.length_factor, 1.0);
  EXPECT_NEAR(u.length_to_cm / (3.085678e21 * 0.5 / 0.7), 1.0, 1e-15);
  EXPECT_EQ(as_shown(pic, u).label, "density [g cm^-3, physical]");
}

// Without /Units the picture keeps its code-unit labels and numbers.
TEST(ShownUnits, CodeUnitsWithoutUnits) {
  const GasInput g = test::lattice_box(8, 1.0);
  for (const char* q : {"column-density", "density"}) {
    View v;
    v.quantity = q;
    v.pixels = 8;
    const Picture pic = render(g, v, cubic());
    const ShownUnits u = shown_units(g, pic);
    EXPECT_FALSE(u.physical);
    EXPECT_EQ(u.length_unit, "code units");
    const Picture shown = as_shown(pic, u);
    EXPECT_EQ(shown.values, pic.values);
    EXPECT_EQ(shown.extent, pic.extent);
    EXPECT_EQ(shown.label, std::string(q) == "density" ? "mass-weighted density [code units]"
                                                       : "column density [code units]");
  }
}

// Marks in pixel coordinates: a 100-pixel view of the unit periodic box.
TEST(Markers, PixelPositionsAlongEachAxisWithImagesAndDepth) {
  const GasInput g = test::lattice_box(8, 1.0);
  PointParticles pts;
  pts.sinks = {Vec<3>(0.25, 0.75, 0.5)};
  pts.accretion_radius = {0.02};
  View v;
  v.pixels = 100;
  {
    const auto m = markers(render(g, v, cubic()), g.box, pts);  // z: (x, y)
    ASSERT_EQ(m.size(), 1u);
    EXPECT_NEAR(m[0].u, 25.0, 1e-12);
    EXPECT_NEAR(m[0].v, 75.0, 1e-12);
    EXPECT_NEAR(m[0].radius, 2.0, 1e-12);
    EXPECT_FALSE(m[0].star);
  }
  v.axis = 0;  // x: (y, z)
  {
    const auto m = markers(render(g, v, cubic()), g.box, pts);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_NEAR(m[0].u, 75.0, 1e-12);
    EXPECT_NEAR(m[0].v, 50.0, 1e-12);
  }
  // A window centred on the x = 0 face: a sink at x = 0.75 shows at its
  // image x - 1 = -0.25, 0.25 from the left edge at -0.5.
  v.axis = 2;
  v.center = std::array<double, 3>{0.0, 0.5, 0.5};
  {
    PointParticles far = pts;
    far.sinks[0].x() = 0.75;
    const auto m = markers(render(g, v, cubic()), g.box, far);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_NEAR(m[0].u, 25.0, 1e-9);
  }
  // Slices and slabs: only within half the depth plus the accretion radius.
  v.center = std::array<double, 3>{0.5, 0.5, 0.53};
  v.slice = true;
  v.quantity = "density";
  EXPECT_EQ(markers(render(g, v, cubic()), g.box, pts).size(), 0u);  // 0.03 > r = 0.02
  pts.accretion_radius = {0.04};
  EXPECT_EQ(markers(render(g, v, cubic()), g.box, pts).size(), 1u);
  v.slice = false;
  v.quantity = "column-density";
  v.center = std::array<double, 3>{0.5, 0.5, 0.9};  // 0.4 away, or 0.6 through the face
  v.depth = 0.6;
  EXPECT_EQ(markers(render(g, v, cubic()), g.box, pts).size(), 0u);  // 0.4 > 0.3 + 0.04
  v.depth = 0.8;
  EXPECT_EQ(markers(render(g, v, cubic()), g.box, pts).size(), 1u);
}

//! The RGB of pixel (x, y) of a PNG.
std::array<int, 3> png_pixel(cairo_surface_t* s, int x, int y) {
  const unsigned char* d = cairo_image_surface_get_data(s);
  const auto p = *reinterpret_cast<const std::uint32_t*>(
      d + static_cast<std::size_t>(y) * cairo_image_surface_get_stride(s) + 4 * x);
  return {int((p >> 16) & 255), int((p >> 8) & 255), int(p & 255)};
}

// The PNG with a sink mark differs from the one without only in a ring
// around the sink's point (left + u, top + n - v; png_file.cpp's layout:
// left = 5.5 fs, top = 2.6 fs, fs = 12 for 100 pixels), and the ring at the
// mark's radius (kMinMarkRadius) is white. The sink sits at u = 25.5, v =
// 74.5, so the ring passes through the middle of pixel (96, 56). Measured:
// 165 changed pixels, all within 7.3 pixels of the centre (bound 8).
TEST(Markers, DrawnAtTheirPixelOnThePicture) {
  const GasInput g = test::lattice_box(8, 1.0);
  View v;
  v.pixels = 100;
  const Picture pic = render(g, v, cubic());
  const std::string dir = std::filesystem::temp_directory_path() / "virial_marks_png";
  std::filesystem::create_directories(dir);
  const ColourScale scale = auto_range(pic, false, "test");
  PointParticles pts;
  pts.sinks = {Vec<3>(0.255, 0.745, 0.5)};
  pts.accretion_radius = {0.0};
  write_png(dir + "/plain.png", pic, scale, "code units", "t");
  write_png(dir + "/marked.png", pic, scale, "code units", "t", markers(pic, g.box, pts));
  cairo_surface_t* a = cairo_image_surface_create_from_png((dir + "/plain.png").c_str());
  cairo_surface_t* b = cairo_image_surface_create_from_png((dir + "/marked.png").c_str());
  ASSERT_EQ(cairo_surface_status(a), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_surface_status(b), CAIRO_STATUS_SUCCESS);
  const double cx = 66 + 25.5, cy = 31 + 100 - 74.5;
  int changed = 0;
  double far = 0;
  for (int y = 0; y < cairo_image_surface_get_height(a); ++y)
    for (int x = 0; x < cairo_image_surface_get_width(a); ++x)
      if (png_pixel(a, x, y) != png_pixel(b, x, y)) {
        ++changed;
        far = std::max(far, std::hypot(x + 0.5 - cx, y + 0.5 - cy));
      }
  std::printf("sink mark: %d changed pixels, farthest %.2f from the centre\n", changed, far);
  EXPECT_GT(changed, 50);
  EXPECT_LT(far, kMinMarkRadius + 3);  // the ring's black rim is 3.5 wide
  const auto ring = png_pixel(b, 96, 56);
  EXPECT_GT(ring[0] + ring[1] + ring[2], 3 * 200) << "white ring";
  cairo_surface_destroy(a);
  cairo_surface_destroy(b);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace virial::render
