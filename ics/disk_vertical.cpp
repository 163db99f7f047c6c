//! Vertical structure and velocity moments of the discs (ics/disk_vertical.hpp).
#include "ics/disk_vertical.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ics/disk_field.hpp"

namespace virial::ics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kRadii = 256;     // intervals in R over [0, disk_cut]
constexpr int kHeights = 1024;  // intervals in z: z_k = Z (k / kHeights)^2

double uniform01(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
}

//! Cumulative trapezoidal integral of f on the grid z, from z[0].
std::vector<double> cumulative(const std::vector<double>& z, const std::vector<double>& f) {
  std::vector<double> c(z.size(), 0.0);
  for (std::size_t k = 1; k < z.size(); ++k)
    c[k] = c[k - 1] + 0.5 * (z[k] - z[k - 1]) * (f[k] + f[k - 1]);
  return c;
}

}  // namespace

IsothermalLayer isothermal_layer(const std::vector<double>& z, double sigma, double c2, double G,
                                 const std::function<double(double)>& g_ext) {
  const std::size_t n = z.size();
  IsothermalLayer L{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n, 0.0)};
  std::vector<double> ext(n), g(n), w(n);
  for (std::size_t k = 0; k < n; ++k) ext[k] = g_ext(z[k]);
  const double full_field = 2 * kPi * G * sigma;  // the layer's field far above it
  for (int it = 0; it < 2000; ++it) {
    for (std::size_t k = 0; k < n; ++k) g[k] = ext[k] + L.self_field[k];
    const std::vector<double> psi = cumulative(z, g);  // Phi(z) - Phi(0)
    for (std::size_t k = 0; k < n; ++k) w[k] = std::exp(-psi[k] / c2);
    const std::vector<double> m = cumulative(z, w);
    const double ln_rho0 = std::log(0.5 * sigma / m.back());
    double change = 0;
    for (std::size_t k = 0; k < n; ++k) {
      L.ln_rho[k] = ln_rho0 - psi[k] / c2;
      L.mass_fraction[k] = m[k] / m.back();
      // Under-relaxed: the plain iteration of a self-gravitating layer oscillates.
      const double next = full_field * L.mass_fraction[k];
      change = std::max(change, std::abs(next - L.self_field[k]));
      L.self_field[k] = 0.5 * (L.self_field[k] + next);
    }
    if (full_field == 0 || change < 1e-12 * full_field) break;
  }
  return L;
}

std::vector<double> vertical_pressure(const std::vector<double>& z, const std::vector<double>& rho,
                                      const std::vector<double>& g) {
  const std::size_t n = z.size();
  std::vector<double> p(n, 0.0);
  for (std::size_t k = n - 1; k-- > 0;)
    p[k] = p[k + 1] + 0.5 * (z[k + 1] - z[k]) * (rho[k] * g[k] + rho[k + 1] * g[k + 1]);
  return p;
}

DiskTables::DiskTables(const GalaxyPotential& pot, double f) {
  const DiskGalaxyStructure& s = pot.structure();
  const double Rd = s.scale_length, z0 = s.scale_height, G = s.G, c2 = s.sound_speed2;
  dR_ = s.disk_cut / kRadii;
  // Z: 12 z0 (sech^2 below 1e-10) and 15 gas scale heights in the halo's
  // field at the disc's edge, where the gas layer is thickest.
  const double R_edge = s.disk_cut, dz = 1e-3 * z0;
  const double nu2 = pot.spherical_vertical_field(R_edge, dz) / dz;
  const double Z = std::max(12 * z0, 15 * std::sqrt(c2 / nu2));
  z_.resize(kHeights + 1);
  for (int k = 0; k <= kHeights; ++k) z_[k] = Z * std::pow(static_cast<double>(k) / kHeights, 2);

  const StellarDiskField star_field_of(Rd, z0, s.star_mass / (2 * kPi * Rd * Rd), G, s.disk_cut, Z);
  const std::size_t nR = kRadii + 1, nz = z_.size();
  const auto table = [&] { return Table(nR, std::vector<double>(nz, 0.0)); };
  ln_rho_gas_ = table(), gas_fraction_ = table(), gas_vphi_ = table();
  sigma_z2_ = table(), star_vphi_ = table(), sigma_phi2_ = table();
  Table star_pressure = table(), star_rho = table();

  for (std::size_t j = 0; j < nR; ++j) {
    const double R = j * dR_, e = std::exp(-R / Rd);
    const double sigma_star = s.star_mass / (2 * kPi * Rd * Rd) * e;
    const double sigma_gas = s.gas_mass / (2 * kPi * Rd * Rd) * e;
    const auto star_field = [&](double z) { return star_field_of(R, z); };
    const auto external = [&](double z) {
      return pot.spherical_vertical_field(R, z) + star_field(z);
    };
    IsothermalLayer gas;
    if (sigma_gas > 0) {
      gas = isothermal_layer(z_, sigma_gas, c2, G, external);
      ln_rho_gas_[j] = gas.ln_rho;
      gas_fraction_[j] = gas.mass_fraction;
    } else {
      gas.self_field.assign(nz, 0.0);
      gas_fraction_[j].assign(nz, 1.0);
    }
    std::vector<double> rho(nz), g(nz);
    for (std::size_t k = 0; k < nz; ++k) {
      const double ch = std::cosh(z_[k] / z0);
      rho[k] = sigma_star / (2 * z0) / (ch * ch);
      g[k] = external(z_[k]) + gas.self_field[k];
    }
    star_pressure[j] = vertical_pressure(z_, rho, g);
    star_rho[j] = rho;
    for (std::size_t k = 0; k < nz; ++k) sigma_z2_[j][k] = star_pressure[j][k] / rho[k];
  }

  // Radial derivatives at fixed z: central differences, one-sided at the edge, 0 on the axis.
  const auto d_dR = [&](const Table& t, std::size_t j, std::size_t k) {
    if (j == 0) return 0.0;
    if (j + 1 == nR) return (t[j][k] - t[j - 1][k]) / dR_;
    return (t[j + 1][k] - t[j - 1][k]) / (2 * dR_);
  };
  for (std::size_t j = 0; j < nR; ++j) {
    const double R = j * dR_, ratio = pot.epicycle_ratio(R);
    for (std::size_t k = 0; k < nz; ++k) {
      const double vc2 = pot.vc2(R, z_[k]);
      const double sigma_R2 = f * sigma_z2_[j][k];
      const double second_moment =
          vc2 + sigma_R2 + R * f * d_dR(star_pressure, j, k) / star_rho[j][k];
      sigma_phi2_[j][k] = sigma_R2 * ratio;
      star_vphi_[j][k] = std::sqrt(std::max(0.0, second_moment - sigma_phi2_[j][k]));
      if (s.gas_mass > 0)
        gas_vphi_[j][k] = std::sqrt(std::max(0.0, vc2 + c2 * R * d_dR(ln_rho_gas_, j, k)));
    }
  }
}

double DiskTables::at(const Table& t, double R, double z) const {
  const double tr = std::clamp(R / dR_, 0.0, static_cast<double>(kRadii));
  const double tz =
      std::clamp(kHeights * std::sqrt(std::abs(z) / z_.back()), 0.0, static_cast<double>(kHeights));
  const int j = std::min(static_cast<int>(tr), kRadii - 1);
  const int k = std::min(static_cast<int>(tz), kHeights - 1);
  const double a = tr - j, b = tz - k;
  return (1 - a) * ((1 - b) * t[j][k] + b * t[j][k + 1]) +
         a * ((1 - b) * t[j + 1][k] + b * t[j + 1][k + 1]);
}

double DiskTables::gas_density(double R, double z) const {
  return std::exp(at(ln_rho_gas_, R, z));
}

double DiskTables::sample_gas_height(double R, std::mt19937_64& rng) const {
  // The profile of the neighbouring grid radius chosen with the linear
  // interpolation weight, then its cumulative mass inverted linearly.
  const double tr = std::clamp(R / dR_, 0.0, static_cast<double>(kRadii));
  int j = std::min(static_cast<int>(tr), kRadii - 1);
  if (uniform01(rng) < tr - j) ++j;
  const std::vector<double>& c = gas_fraction_[j];
  const double q = uniform01(rng);
  const auto it = std::lower_bound(c.begin(), c.end(), q);
  const std::size_t k = std::clamp<std::size_t>(it - c.begin(), 1, c.size() - 1);
  const double w = (q - c[k - 1]) / (c[k] - c[k - 1]);
  return z_[k - 1] + w * (z_[k] - z_[k - 1]);
}

}  // namespace virial::ics
