//! Vertical field of the stellar disc by its Hankel transform (ics/disk_field.hpp).
#include "ics/disk_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace virial::ics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kRadii = 64, kHeights = 128;  // coarse grid: the ratio to the slab is smooth

//! Simpson weight of point i of n intervals (n even).
double simpson(int i, int n) {
  return i == 0 || i == n ? 1 : (i % 2 ? 4 : 2);
}

}  // namespace

StellarDiskField::StellarDiskField(double Rd, double z0, double sigma0, double G, double R_max,
                                   double Z)
    : Rd_(Rd), z0_(z0), sigma0_(sigma0), G_(G), dR_(R_max / kRadii), Z_(Z) {
  // k to 12 / z0: beyond, S(k) k V(k, z) ~ k^-4; 10 points per period of J0(k R_max).
  const double k_max = 12 / z0, dk = std::min(0.63 / R_max, 0.1 / z0);
  const int nk = 2 * static_cast<int>(std::ceil(0.5 * k_max / dk));
  const double h = k_max / nk;
  std::vector<double> z(kHeights + 1);
  for (int m = 0; m <= kHeights; ++m) z[m] = Z * std::pow(static_cast<double>(m) / kHeights, 2);
  const auto zeta = [&](double x) {
    const double c = std::cosh(x / z0);
    return 1 / (2 * z0 * c * c);
  };
  // weight[i][m] = Simpson weight x S(k) k V(k, z_m), V = int_0^inf e^(-k u)
  // [zeta(z - u) - zeta(z + u)] du (Simpson, u to 30 e-folds or 30 z0).
  std::vector<std::vector<double>> weight(nk + 1, std::vector<double>(kHeights + 1, 0.0));
  for (int i = 1; i <= nk; ++i) {
    const double k = i * h, kr = k * Rd;
    const double S = sigma0 * Rd * Rd / std::pow(1 + kr * kr, 1.5);
    const double U = std::min(30 / k, 30 * z0);
    const int nu = 200;
    const double du = U / nu;
    for (int m = 1; m <= kHeights; ++m) {
      double V = 0;
      for (int j = 0; j <= nu; ++j) {
        const double u = j * du;
        V += simpson(j, nu) * std::exp(-k * u) * (zeta(z[m] - u) - zeta(z[m] + u));
      }
      weight[i][m] = simpson(i, nk) * h / 3 * S * k * V * du / 3;
    }
  }
  ratio_.assign(kRadii + 1, std::vector<double>(kHeights + 1, 1.0));
  for (int j = 0; j <= kRadii; ++j) {
    const double R = j * dR_;
    std::vector<double> j0(nk + 1);
    for (int i = 1; i <= nk; ++i) j0[i] = std::cyl_bessel_j(0, i * h * R);
    for (int m = 1; m <= kHeights; ++m) {
      double F = 0;
      for (int i = 1; i <= nk; ++i) F += weight[i][m] * j0[i];
      ratio_[j][m] = 2 * kPi * G * F / slab(R, z[m]);
    }
    ratio_[j][0] = ratio_[j][1];  // F_z and the slab both vanish in the plane
  }
}

double StellarDiskField::slab(double R, double z) const {
  return 2 * kPi * G_ * sigma0_ * std::exp(-R / Rd_) * std::tanh(std::abs(z) / z0_);
}

double StellarDiskField::operator()(double R, double z) const {
  const double tr = std::clamp(R / dR_, 0.0, static_cast<double>(kRadii));
  const double tz =
      std::clamp(kHeights * std::sqrt(std::abs(z) / Z_), 0.0, static_cast<double>(kHeights));
  const int j = std::min(static_cast<int>(tr), kRadii - 1);
  const int m = std::min(static_cast<int>(tz), kHeights - 1);
  const double a = tr - j, b = tz - m;
  const double c = (1 - a) * ((1 - b) * ratio_[j][m] + b * ratio_[j][m + 1]) +
                   a * ((1 - b) * ratio_[j + 1][m] + b * ratio_[j + 1][m + 1]);
  return c * slab(R, z);
}

}  // namespace virial::ics
