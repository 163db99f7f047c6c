//! First- and second-order LPT displacement fields (docs/physics.md §19.4).
#include "ics/cosmo/lpt.hpp"

#include <cmath>
#include <complex>

namespace virial::ics::cosmo {
namespace {

constexpr double kPi = 3.14159265358979323846;

//! A copy of the modes of `src` times f(mx, my, mz) (signed frequencies),
//! transformed back to real space. Nyquist modes (Grid::has_nyquist) are zeroed.
template <class F>
Grid filtered_to_real(const Grid& src, const Fft3d& fft, F&& f) {
  const int n = src.n(), nzc = src.nzc();
  Grid out(n);
#pragma omp parallel for schedule(static)
  for (int kx = 0; kx < n; ++kx)
    for (int ky = 0; ky < n; ++ky)
      for (int kz = 0; kz < nzc; ++kz) {
        const int mx = src.freq(kx), my = src.freq(ky);
        out.mode(kx, ky, kz) =
            src.has_nyquist(kx, ky, kz) ? 0.0 : src.mode(kx, ky, kz) * f(mx, my, kz);
      }
  fft.backward(out);
  return out;
}

}  // namespace

Lpt::Lpt(Grid delta_k, double box, bool second_order, const Fft3d& fft)
    : n_(delta_k.n()), box_(box), fft_(fft), delta_(std::move(delta_k)), source_(n_) {
  if (!second_order) return;
  // phi1_ij(x) from the modes k_i k_j delta_k / k^2.
  const auto hessian = [&](int i, int j) {
    return filtered_to_real(delta_, fft_, [&](int mx, int my, int mz) -> std::complex<double> {
      const int m[3] = {mx, my, mz};
      const double m2 = double(mx) * mx + double(my) * my + double(mz) * mz;
      return m2 > 0 ? double(m[i]) * m[j] / m2 : 0.0;  // k_i k_j / k^2 = m_i m_j / m^2
    });
  };
  const int n = n_;
  {
    const Grid xx = hessian(0, 0), yy = hessian(1, 1), zz = hessian(2, 2);
#pragma omp parallel for schedule(static)
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y)
        for (int z = 0; z < n; ++z)
          source_.real(x, y, z) = xx.real(x, y, z) * yy.real(x, y, z) +
                                  xx.real(x, y, z) * zz.real(x, y, z) +
                                  yy.real(x, y, z) * zz.real(x, y, z);
  }
  for (const auto& [i, j] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
    const Grid off = hessian(i, j);
#pragma omp parallel for schedule(static)
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y)
        for (int z = 0; z < n; ++z) source_.real(x, y, z) -= off.real(x, y, z) * off.real(x, y, z);
  }
  fft_.forward(source_);
  const double norm = 1.0 / (double(n) * n * n);
  const std::size_t modes = std::size_t(n) * n * source_.nzc();
  auto* c = reinterpret_cast<std::complex<double>*>(source_.data());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < modes; ++k) c[k] *= norm;
}

Grid Lpt::gradient(const Grid& src, int d, double shift, double sign) const {
  // psi = sign * grad phi with lap phi = src: psi_k = -sign i k src_k / k^2,
  // evaluated at x + shift box / n: times exp(i k shift box / n).
  const double kf = 2.0 * kPi / box_;
  const int n = n_;
  return filtered_to_real(src, fft_, [&](int mx, int my, int mz) -> std::complex<double> {
    const int m[3] = {mx, my, mz};
    const double m2 = double(mx) * mx + double(my) * my + double(mz) * mz;
    if (m2 == 0) return 0.0;
    const std::complex<double> i_k(0.0, kf * m[d]);
    const std::complex<double> phase =
        shift == 0.0 ? 1.0 : std::polar(1.0, 2.0 * kPi * shift * (mx + my + mz) / n);
    return -sign * i_k / (kf * kf * m2) * phase;
  });
}

Grid Lpt::first_order(int d, double shift) const {
  return gradient(delta_, d, shift, -1.0);
}

Grid Lpt::second_order(int d, double shift) const {
  return gradient(source_, d, shift, +1.0);
}

double cic_interpolate(const Grid& g, double box, double x, double y, double z) {
  const int n = g.n();
  const double s = n / box;
  const double u[3] = {x * s, y * s, z * s};
  int i0[3], i1[3];
  double w1[3];
  for (int d = 0; d < 3; ++d) {
    const double f = std::floor(u[d]);
    w1[d] = u[d] - f;
    i0[d] = ((static_cast<int>(f) % n) + n) % n;
    i1[d] = (i0[d] + 1) % n;
  }
  double v = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int ix = c & 1 ? i1[0] : i0[0], iy = c & 2 ? i1[1] : i0[1], iz = c & 4 ? i1[2] : i0[2];
    const double w =
        (c & 1 ? w1[0] : 1 - w1[0]) * (c & 2 ? w1[1] : 1 - w1[1]) * (c & 4 ? w1[2] : 1 - w1[2]);
    v += w * g.real(ix, iy, iz);
  }
  return v;
}

}  // namespace virial::ics::cosmo
