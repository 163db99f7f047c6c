//! Direct summation of GADGET-2 spline-softened gravity (Springel 2005,
//! MNRAS 364, 1105, eq. 4; docs/physics.md §9, §11).
#include "gravity/direct.hpp"

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "gravity/softening.hpp"

namespace virial::gravity {

void direct_gravity(ParticleStore<3>& store, const GravityParams& params) {
  if (!(params.softening >= 0.0)) throw InputError("gravity.softening must be >= 0");
  const std::size_t n = store.size();
  store.acc_grav.assign(n, Vec<3>::Zero());
  store.potential.assign(n, 0.0);
  if (n == 0) return;
  // Copy to contiguous coordinate arrays so the inner loop streams.
  std::vector<double> x(n), y(n), z(n), m(n);
  for (std::size_t j = 0; j < n; ++j) {
    x[j] = store.pos[j][0];
    y[j] = store.pos[j][1];
    z[j] = store.pos[j][2];
    m[j] = store.mass[j];
  }
  const double hs = spline_radius(params.softening);
  const double hs2 = hs * hs;
  const double hinv = hs > 0.0 ? 1.0 / hs : 0.0;
  const double G = params.G;
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    double ax = 0, ay = 0, az = 0, phi = 0;
    // j < i, then j > i: fixed order, no self term.
    auto sum = [&](std::size_t j0, std::size_t j1) {
      for (std::size_t j = j0; j < j1; ++j) {
        const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 == 0.0 && hs == 0.0) continue;
        double g, w;
        softened_pair(r2, hs2, hinv, g, w);
        ax -= m[j] * g * dx;
        ay -= m[j] * g * dy;
        az -= m[j] * g * dz;
        phi += m[j] * w;
      }
    };
    sum(0, i);
    sum(i + 1, n);
    store.acc_grav[i] = Vec<3>(G * ax, G * ay, G * az);
    store.potential[i] = G * phi;
  }
}

std::vector<Vec<3>> direct_gravity_at(const ParticleStore<3>& store, const GravityParams& params,
                                      std::span<const std::size_t> targets) {
  if (!(params.softening >= 0.0)) throw InputError("gravity.softening must be >= 0");
  const std::size_t n = store.size();
  for (const std::size_t i : targets)
    if (i >= n) throw RuntimeFailure("direct_gravity_at: target index beyond the store");
  std::vector<Vec<3>> acc(targets.size(), Vec<3>::Zero());
  std::vector<double> x(n), y(n), z(n), m(n);
  for (std::size_t j = 0; j < n; ++j) {
    x[j] = store.pos[j][0];
    y[j] = store.pos[j][1];
    z[j] = store.pos[j][2];
    m[j] = store.mass[j];
  }
  const double hs = spline_radius(params.softening);
  const double hs2 = hs * hs;
  const double hinv = hs > 0.0 ? 1.0 / hs : 0.0;
  const double G = params.G;
  const auto nt = static_cast<std::int64_t>(targets.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::int64_t k = 0; k < nt; ++k) {
    const std::size_t i = targets[static_cast<std::size_t>(k)];
    double ax = 0, ay = 0, az = 0;
    // direct_gravity's sums in its order: j < i, then j > i.
    auto sum = [&](std::size_t j0, std::size_t j1) {
      for (std::size_t j = j0; j < j1; ++j) {
        const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 == 0.0 && hs == 0.0) continue;
        double g, w;
        softened_pair(r2, hs2, hinv, g, w);
        ax -= m[j] * g * dx;
        ay -= m[j] * g * dy;
        az -= m[j] * g * dz;
      }
    };
    sum(0, i);
    sum(i + 1, n);
    acc[static_cast<std::size_t>(k)] = Vec<3>(G * ax, G * ay, G * az);
  }
  return acc;
}

}  // namespace virial::gravity
