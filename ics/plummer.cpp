//! Plummer sphere sampler (Plummer 1911, MNRAS 71, 460; Aarseth, Henon &
//! Wielen 1974, A&A 37, 183). Mass profile M(r) = M r^3 / (r^2 + a^2)^(3/2),
//! so r = a / sqrt(X^(-2/3) - 1) for X = M(r) / M; speeds v = q v_esc with
//! v_esc = sqrt(2 G M / sqrt(r^2 + a^2)) and q drawn from
//! g(q) ~ q^2 (1 - q^2)^(7/2) by rejection (max of g < 0.1).
#include "ics/plummer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/errors.hpp"

namespace virial::ics {
namespace {

//! Uniform double in the open interval (0, 1) from 53 random bits.
inline double uniform01(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
}

//! Isotropic unit vector times `len`.
inline Vec<3> random_direction(std::mt19937_64& rng, double len) {
  const double z = 2.0 * uniform01(rng) - 1.0;
  const double ph = 2.0 * std::numbers::pi * uniform01(rng);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec<3>(len * s * std::cos(ph), len * s * std::sin(ph), len * z);
}

}  // namespace

ParticleStore<3> plummer(std::size_t n, std::uint64_t seed, double G, double M, double a,
                         double r_max_over_a) {
  if (n == 0) throw InputError("plummer: the particle count n must be at least 1");
  if (!(G > 0.0) || !(M > 0.0) || !(a > 0.0) || !(r_max_over_a > 0.0))
    throw InputError("plummer: G, M, a and r_max_over_a must be positive");
  ParticleStore<3> s;
  s.resize(n, false);
  std::mt19937_64 rng(seed);
  const double rm = r_max_over_a;
  const double x_max = rm * rm * rm / std::pow(rm * rm + 1.0, 1.5);  // mass fraction inside r_max
  const double m = M / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double X = x_max * uniform01(rng);
    const double r = a / std::sqrt(std::pow(X, -2.0 / 3.0) - 1.0);
    s.pos[i] = random_direction(rng, r);
    double q, y;
    do {
      q = uniform01(rng);
      y = 0.1 * uniform01(rng);
    } while (y > q * q * std::pow(1.0 - q * q, 3.5));
    const double v_esc = std::sqrt(2.0 * G * M / std::sqrt(r * r + a * a));
    s.vel[i] = random_direction(rng, q * v_esc);
    s.mass[i] = m;
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Collisionless;
    s.acc[i].setZero();
    s.acc_grav[i].setZero();
    s.potential[i] = 0.0;
  }
  Vec<3> xc = Vec<3>::Zero(), vc = Vec<3>::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    xc += s.pos[i];
    vc += s.vel[i];
  }
  xc /= static_cast<double>(n);
  vc /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.pos[i] -= xc;
    s.vel[i] -= vc;
  }
  return s;
}

}  // namespace virial::ics
