//! Hernquist sphere and the spherical Jeans equation (ics/hernquist.hpp).
#include "ics/hernquist.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace virial::ics {

double Hernquist::density(double r) const {
  return mass * scale / (2 * std::numbers::pi * r * std::pow(r + scale, 3));
}

double Hernquist::mass_within(double r) const {
  const double x = r / (r + scale);
  return mass * x * x;
}

double Hernquist::potential(double r, double G) const {
  return -G * mass / (r + scale);
}

double Hernquist::radius_of_mass_fraction(double q) const {
  const double s = std::sqrt(q);
  return scale * s / (1 - s);
}

double Hernquist::isotropic_dispersion2(double r, double G) const {
  const double a = scale, x = r / a;
  const double log_term = 12 * x * std::pow(1 + x, 3) * std::log((r + a) / r);
  const double poly = x / (1 + x) * (25 + 52 * x + 42 * x * x + 12 * x * x * x);
  return G * mass / (12 * a) * (log_term - poly);
}

JeansDispersion::JeansDispersion(const std::function<double(double)>& rho,
                                 const std::function<double(double)>& mass_within, double G,
                                 double r_min, double r_max, int n)
    : ln_min_(std::log(r_min)), dln_((std::log(r_max) - std::log(r_min)) / (n - 1)), sigma2_(n) {
  // rho sigma^2 = int_r^r_max rho G M / r'^2 dr' = int rho G M / r' dln r'
  // (trapezoidal rule in ln r, from the outer edge inwards).
  std::vector<double> rho_at(n), integrand(n);
  for (int i = 0; i < n; ++i) {
    const double r = std::exp(ln_min_ + i * dln_);
    rho_at[i] = rho(r);
    integrand[i] = rho_at[i] * G * mass_within(r) / r;
  }
  double pressure = 0;
  sigma2_[n - 1] = 0;
  for (int i = n - 2; i >= 0; --i) {
    pressure += 0.5 * dln_ * (integrand[i] + integrand[i + 1]);
    sigma2_[i] = rho_at[i] > 0 ? pressure / rho_at[i] : 0;
  }
}

double JeansDispersion::operator()(double r) const {
  const double t = (std::log(r) - ln_min_) / dln_;
  if (t <= 0) return sigma2_.front();
  const int n = static_cast<int>(sigma2_.size());
  if (t >= n - 1) return 0;
  const int i = static_cast<int>(t);
  const double w = t - i;
  return (1 - w) * sigma2_[i] + w * sigma2_[i + 1];
}

}  // namespace virial::ics
