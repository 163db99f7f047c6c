//! Uniform spheres of equal-mass points (ics/uniform_sphere.hpp).
#include "ics/uniform_sphere.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/box.hpp"
#include "ics/glass.hpp"

namespace virial::ics {

std::vector<Vec<3>> uniform_sphere_points(std::size_t n, double radius, bool glass,
                                          std::uint64_t seed, double n_ngb, std::string& how) {
  std::vector<Vec<3>> pts;
  std::ostringstream o;
  if (glass) {
    const auto n_cube = static_cast<std::size_t>(std::llround(n * 6.0 / std::numbers::pi));
    GlassParams gp;
    gp.n_ngb = n_ngb;
    const Glass<3> g = make_glass<3>(n_cube, Box<3>::cubic(2.0 * radius), seed, gp);
    for (const auto& x : g.pos) {
      const Vec<3> y = x - Vec<3>::Constant(radius);
      if (y.squaredNorm() < radius * radius) pts.push_back(y);
    }
    o << "glass cube of " << n_cube << " (seed " << seed << ", density scatter " << g.scatter
      << ") cut to r < " << radius;
  } else {
    const double a = radius * std::cbrt(4.0 * std::numbers::pi / (3.0 * static_cast<double>(n)));
    const int k = static_cast<int>(std::ceil(radius / a)) + 1;
    for (int iz = -k; iz < k; ++iz)
      for (int iy = -k; iy < k; ++iy)
        for (int ix = -k; ix < k; ++ix) {
          const Vec<3> x = a * Vec<3>(ix + 0.5, iy + 0.5, iz + 0.5);
          if (x.squaredNorm() < radius * radius) pts.push_back(x);
        }
    o << "cubic lattice, spacing " << a << ", cut to r < " << radius;
  }
  how = o.str();
  return pts;
}

}  // namespace virial::ics
