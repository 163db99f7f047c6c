//! Friedmann background and the comoving drift and kick integrals
//! (cosmology/background.hpp; Springel 2005, MNRAS 364, 1105, sec. 3-4).
#include "cosmology/background.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/errors.hpp"

namespace virial::cosmology {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 10-point Gauss-Legendre nodes and weights on [-1, 1] (positive half).
constexpr std::array<double, 5> kNodes{0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                                       0.8650633666889845, 0.9739065285171717};
constexpr std::array<double, 5> kWeights{0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                                         0.1494513491505806, 0.0666713443086881};

//! int_x0^x1 f(x) dx on pieces of at most `width`.
template <class F>
double gauss(F f, double x0, double x1, double width) {
  const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(x1 - x0) / width)));
  const double step = (x1 - x0) / pieces;
  double sum = 0;
  for (int k = 0; k < pieces; ++k) {
    const double mid = x0 + (k + 0.5) * step, half = 0.5 * step;
    double s = 0;
    for (std::size_t j = 0; j < kNodes.size(); ++j)
      s += kWeights[j] * (f(mid - half * kNodes[j]) + f(mid + half * kNodes[j]));
    sum += s * half;
  }
  return sum;
}

}  // namespace

Background::Background(const CosmologyParams& p, double hubble0) : p_(p), hubble0_(hubble0) {
  p_.validate();
  if (!(hubble0 > 0) || !std::isfinite(hubble0))
    throw InputError("a cosmological run needs H0 > 0 in code units (got " +
                     format_double(hubble0) + "): give [units] or an IC file with physical /Units");
}

void Background::check_range(double a_begin, double a_end) const {
  if (!(a_begin > 0) || !(a_end > a_begin))
    throw InputError(
        "a cosmological run goes from a = " + format_double(a_begin) +
        " (the IC file's Time) to a = " + format_double(a_end) +
        " (time.z_end): the end must be later (set time.z_end below the IC file's redshift)");
  // E^2 a^3 = Om + Ok a + OL a^3 is a cubic in a: sample it densely.
  for (int k = 0; k <= 4096; ++k) {
    const double a = a_begin * std::pow(a_end / a_begin, k / 4096.0);
    if (!(p_.e2_of_a(a) > 0))
      throw InputError("cosmology.omega_m = " + format_double(p_.omega_m) +
                       " and cosmology.omega_lambda = " + format_double(p_.omega_lambda) +
                       " give a universe that stops expanding before a = " + format_double(a) +
                       " (H^2 <= 0), before time.z_end: choose other parameters or a higher z_end");
  }
}

double Background::integral(double a0, double a1, double n) const {
  // dt = dln a / H: int dln a / (H(a) a^n), smooth in ln a.
  const auto f = [&](double x) {
    const double a = std::exp(x);
    return 1.0 / (hubble(a) * std::pow(a, n));
  };
  return gauss(f, std::log(a0), std::log(a1), 1.0 / 64);
}

double Background::cosmic_time(double a) const {
  // a = s^2: dt = da / (a H) = (2 / H0) s^2 ds / sqrt(Om + Ok s^2 + OL s^6),
  // with the root a^3 E(a)^2 multiplied out so that it is smooth from s = 0.
  const auto f = [&](double s) {
    const double s2 = s * s;
    return s2 / std::sqrt(p_.omega_m + p_.omega_k() * s2 + p_.omega_lambda * s2 * s2 * s2);
  };
  return 2.0 / hubble0_ * gauss(f, 0.0, std::sqrt(a), 1.0 / 256);
}

double Background::critical_density(double G) const {
  return 3.0 * hubble0_ * hubble0_ / (8.0 * kPi * G);
}

}  // namespace virial::cosmology
