//! Direct summation of GADGET-2 spline-softened gravity (Springel 2005,
//! MNRAS 364, 1105, eq. 4; docs/physics.md §9, §11).
#include "gravity/direct.hpp"

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "gravity/softening.hpp"

namespace virial::gravity {

namespace {

//! The particles' coordinates and masses as contiguous arrays (the inner loop streams).
struct Sources {
  std::vector<double> x, y, z, m;
  explicit Sources(const ParticleStore<3>& s) : x(s.size()), y(s.size()), z(s.size()), m(s.size()) {
    for (std::size_t j = 0; j < s.size(); ++j) {
      x[j] = s.pos[j][0];
      y[j] = s.pos[j][1];
      z[j] = s.pos[j][2];
      m[j] = s.mass[j];
    }
  }
};

//! Acceleration and potential per unit G at particle i from every j != i:
//! j < i, then j > i (a fixed order, no self term).
void sum_at(const Sources& src, std::size_t i, double hs, double& ax, double& ay, double& az,
            double& phi) {
  const double hs2 = hs * hs, hinv = hs > 0.0 ? 1.0 / hs : 0.0;
  const double *x = src.x.data(), *y = src.y.data(), *z = src.z.data(), *m = src.m.data();
  ax = ay = az = phi = 0.0;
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
  sum(i + 1, src.m.size());
}

}  // namespace

void direct_gravity(ParticleStore<3>& store, const GravityParams& params) {
  if (!(params.softening >= 0.0)) throw InputError("gravity.softening must be >= 0");
  const std::size_t n = store.size();
  store.acc_grav.assign(n, Vec<3>::Zero());
  store.potential.assign(n, 0.0);
  if (n == 0) return;
  const Sources src(store);
  const double hs = spline_radius(params.softening);
  const double G = params.G;
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    double ax, ay, az, phi;
    sum_at(src, i, hs, ax, ay, az, phi);
    store.acc_grav[i] = Vec<3>(G * ax, G * ay, G * az);
    store.potential[i] = G * phi;
  }
}

std::vector<Vec<3>> direct_gravity_at(const ParticleStore<3>& store, const GravityParams& params,
                                      std::span<const std::size_t> targets) {
  if (!(params.softening >= 0.0)) throw InputError("gravity.softening must be >= 0");
  std::vector<Vec<3>> acc(targets.size(), Vec<3>::Zero());
  for (const std::size_t i : targets)
    if (i >= store.size()) throw RuntimeFailure("direct_gravity_at: target index beyond the store");
  const Sources src(store);
  const double hs = spline_radius(params.softening);
  const auto nt = static_cast<std::int64_t>(targets.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::int64_t k = 0; k < nt; ++k) {
    double ax, ay, az, phi;
    sum_at(src, targets[static_cast<std::size_t>(k)], hs, ax, ay, az, phi);
    acc[static_cast<std::size_t>(k)] = Vec<3>(params.G * ax, params.G * ay, params.G * az);
  }
  return acc;
}

}  // namespace virial::gravity
