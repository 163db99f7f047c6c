#include "ics/alfven_wave.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "ics/lattice_box.hpp"

namespace virial::ics {
namespace {
constexpr double kRho = 1.0;  // the wave's density (wavelength 1 along x)
}  // namespace

AlfvenWaveState alfven_wave_exact(const AlfvenWaveOptions& opt, double x, double t) {
  const double v_a = opt.b_parallel / std::sqrt(kRho);  // mu_0 = 1
  const double phase = 2 * std::numbers::pi * (x - v_a * t);
  AlfvenWaveState s;
  s.b = Vec3(opt.b_parallel, opt.amplitude * std::sin(phase), opt.amplitude * std::cos(phase));
  // v_perp = -B_perp / sqrt(rho): the wave that travels along +B_par.
  s.v = Vec3(0, -s.b[1], -s.b[2]) / std::sqrt(kRho);
  return s;
}

int alfven_wave_spacings(const AlfvenWaveOptions& opt, int dim) {
  const double per_layer = std::pow(static_cast<double>(opt.width), dim - 1);
  return std::max(4, static_cast<int>(std::lround(static_cast<double>(opt.n) / per_layer)));
}

template <int Dim>
InitialConditions<Dim> alfven_wave(const AlfvenWaveOptions& opt) {
  if (opt.width < 1) throw InputError("alfven-wave: the width must be at least 1 spacing");
  if (!(opt.gamma > 1)) throw InputError("alfven-wave: --gamma must be > 1");
  if (!(opt.n_ngb >= 0)) throw InputError("alfven-wave: --n-ngb must be >= 0 (0 = default)");
  if (!(opt.pressure > 0)) throw InputError("alfven-wave: --pressure must be > 0");
  const int nx = alfven_wave_spacings(opt, Dim);
  const double a = 1.0 / nx;
  Vec<Dim> size = Vec<Dim>::Constant(opt.width * a);
  std::array<int, Dim> counts;
  counts.fill(opt.width);
  size[0] = 1.0, counts[0] = nx;
  InitialConditions<Dim> ic = magnetised_lattice_box<Dim>(
      size, counts, a, kRho, opt.pressure, opt.gamma, opt.n_ngb,
      [&](const Vec<Dim>& x) { return alfven_wave_exact(opt, x[0], 0).v; },
      [&](const Vec<Dim>& x) { return alfven_wave_exact(opt, x[0], 0).b; });
  std::ostringstream d;
  d << "alfven-wave " << Dim << "D, gamma " << opt.gamma
    << ": circularly polarised, rho = 1, P = " << opt.pressure << ", B_par = " << opt.b_parallel
    << ", amplitude " << opt.amplitude << ", wavelength 1 along x; cubic lattice " << nx;
  for (int k = 1; k < Dim; ++k) d << " x " << opt.width;
  d << ", spacing " << a;
  ic.description = d.str();
  return ic;
}

template InitialConditions<1> alfven_wave<1>(const AlfvenWaveOptions&);
template InitialConditions<2> alfven_wave<2>(const AlfvenWaveOptions&);
template InitialConditions<3> alfven_wave<3>(const AlfvenWaveOptions&);

}  // namespace virial::ics
