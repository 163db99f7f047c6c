//! Linear growth by the integral form (Heath 1977, eq. 10; docs/physics.md
//! §19.1) and the gas temperature estimate of the initial conditions.
#include "ics/cosmo/growth.hpp"

#include <cmath>

#include "core/gadget_units.hpp"
#include "core/primordial_gas.hpp"

namespace virial::ics::cosmo {
namespace {

//! I(a) = int_0^a da' / (a' E(a'))^3, with a' = a s^2 (the integrand then
//! behaves as s^4 near 0 and is smooth): composite Simpson, 2048 intervals
//! (relative error < 1e-12 for the cosmologies tested).
double growth_integral(const Cosmology& c, double a) {
  constexpr int kIntervals = 2048;
  const auto integrand = [&](double s) {
    if (s == 0.0) return 0.0;
    const double ap = a * s * s;
    const double ae = ap * c.e_of_a(ap);
    return 2.0 * a * s / (ae * ae * ae);
  };
  double sum = integrand(0.0) + integrand(1.0);
  for (int i = 1; i < kIntervals; ++i)
    sum += (i % 2 ? 4.0 : 2.0) * integrand(double(i) / kIntervals);
  return sum / (3.0 * kIntervals);
}

}  // namespace

double growth_factor(const Cosmology& c, double a) {
  return 2.5 * c.omega_m * c.e_of_a(a) * growth_integral(c, a);
}

double growth_rate(const Cosmology& c, double a) {
  // f = a E'/E + 1 / (a^2 E^3 I), with 2 E E' = -3 Omega_m a^-4 - 2 Omega_k a^-3.
  const double e = c.e_of_a(a);
  const double dlne_dlna =
      (-3.0 * c.omega_m / (a * a * a) - 2.0 * c.omega_k() / (a * a)) / (2.0 * e * e);
  return dlne_dlna + 1.0 / (a * a * e * e * e * growth_integral(c, a));
}

double gas_temperature(const Cosmology& c, double a) {
  const double obh2 = c.omega_b * c.h * c.h;
  const double a_dec = 1.0 / (160.0 * std::pow(obh2 / 0.022, 0.4));
  return a < a_dec ? kTcmb0 / a : kTcmb0 * a_dec / (a * a);
}

double internal_energy_of_temperature(double temperature, double gamma) {
  const double mu = mean_molecular_weight(Ionisation::Neutral);
  return temperature / kelvin_per_specific_energy(gadget_units(), gamma, mu);
}

}  // namespace virial::ics::cosmo
