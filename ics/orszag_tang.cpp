//! The Orszag-Tang vortex (ics/orszag_tang.hpp).
#include "ics/orszag_tang.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "ics/lattice.hpp"
#include "ics/lattice_box.hpp"

namespace virial::ics {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
}  // namespace

double orszag_tang_b0() {
  return 1 / std::sqrt(4 * std::numbers::pi);
}

Vec<2> orszag_tang_velocity(const Vec<2>& x) {
  return Vec<2>(-std::sin(kTwoPi * x[1]), std::sin(kTwoPi * x[0]));
}

Vec<2> orszag_tang_field(const Vec<2>& x) {
  return orszag_tang_b0() * Vec<2>(-std::sin(kTwoPi * x[1]), std::sin(2 * kTwoPi * x[0]));
}

InitialConditions<2> orszag_tang(const OrszagTangOptions& opt) {
  // k >= 5: lattices of k = 2 or 4 columns sample sin 4 pi x only at its zeros or extrema.
  check_lattice_options("orszag-tang", opt.n, 25, "a 5 x 5 lattice", opt.gamma, opt.n_ngb);
  const int k = nearest_lattice_side(static_cast<double>(opt.n), 2);
  const double rho = 25 / (36 * std::numbers::pi);
  const double pressure = 5 / (12 * std::numbers::pi);
  InitialConditions<2> ic = magnetised_lattice_box<2>(
      Vec<2>(1.0, 1.0), {k, k}, 1.0 / k, rho, pressure, opt.gamma, opt.n_ngb,
      [](const Vec<2>& x) { return to_vec3<2>(orszag_tang_velocity(x)); },
      [](const Vec<2>& x) { return to_vec3<2>(orszag_tang_field(x)); });
  std::ostringstream d;
  d << "orszag-tang 2D, gamma " << opt.gamma
    << ", code units (mu_0 = 1): periodic unit box, rho = 25/(36 pi), P = 5/(12 pi), "
    << "v = (-sin 2 pi y, sin 2 pi x), B = B0 (-sin 2 pi y, sin 4 pi x), B0 = 1/sqrt(4 pi); "
    << "square lattice " << k << "^2, spacing " << 1.0 / k;
  ic.description = d.str();
  return ic;
}

}  // namespace virial::ics
