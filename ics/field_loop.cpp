//! The field-loop advection test (ics/field_loop.hpp).
#include "ics/field_loop.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "ics/lattice.hpp"
#include "ics/lattice_box.hpp"

namespace virial::ics {

Vec<2> field_loop_b(const Vec<2>& x) {
  const Vec<2> d = x - Vec<2>(1.0, 0.5);
  const double r = d.norm();
  if (!(r < kFieldLoopRadius) || r == 0) return Vec<2>::Zero();
  // B = (dA_z/dy, -dA_z/dx) with A_z = A0 (R - r).
  return kFieldLoopA0 * Vec<2>(-d[1] / r, d[0] / r);
}

template <int Dim>
InitialConditions<Dim> field_loop(const FieldLoopOptions& opt) {
  if constexpr (Dim == 1) {
    throw InputError(
        "field-loop: --dim 1 is not supported (allowed: 2, 3): the loop is a 2D field");
  } else {
    constexpr int layers = Dim == 3 ? kFieldLoopLayers : 1;
    check_lattice_options("field-loop", opt.n, 8 * layers,
                          Dim == 3 ? "a 4 x 2 x 6 lattice" : "a 4 x 2 lattice", opt.gamma,
                          opt.n_ngb);
    const int k = nearest_lattice_side(static_cast<double>(opt.n) / (2 * layers), 2);
    const double a = 1.0 / k;
    constexpr double kRho = 1.0, kPressure = 1.0;
    Vec<Dim> size = Vec<Dim>::Zero();
    std::array<int, Dim> counts{};
    size[0] = 2.0, size[1] = 1.0, counts[0] = 2 * k, counts[1] = k;
    if constexpr (Dim == 3) size[2] = static_cast<double>(layers) / k, counts[2] = layers;
    const auto advection = [](const Vec<Dim>&) { return Vec3(kFieldLoopVx, kFieldLoopVy, 0); };
    const auto loop = [](const Vec<Dim>& x) {
      const Vec<2> b = field_loop_b(Vec<2>(x[0], x[1]));
      return Vec3(b[0], b[1], 0);
    };
    InitialConditions<Dim> ic = magnetised_lattice_box<Dim>(size, counts, a, kRho, kPressure,
                                                            opt.gamma, opt.n_ngb, advection, loop);
    std::ostringstream d;
    d << "field-loop " << Dim << "D (Gardiner & Stone 2005), gamma " << opt.gamma
      << ", code units (mu_0 = 1): periodic box [0,2) x [0,1)" << (Dim == 3 ? " x [0,w)" : "")
      << ", rho = 1, P = 1, v = (2, 1) (period t = 1), loop A_z = A0 (R - r), A0 = 1e-3, "
      << "R = 0.3, centred on (1, 0.5); square lattice " << 2 * k << " x " << k;
    if constexpr (Dim == 3) d << " x " << layers << " (w = " << size[2] << ")";
    d << ", spacing " << a;
    ic.description = d.str();
    return ic;
  }
}

// Dim 1 too: the command line's --dim dispatch reaches it, and it refuses.
template InitialConditions<1> field_loop<1>(const FieldLoopOptions&);
template InitialConditions<2> field_loop<2>(const FieldLoopOptions&);
template InitialConditions<3> field_loop<3>(const FieldLoopOptions&);

}  // namespace virial::ics
