#pragma once
//! Small particle sets for the sink tests.
#include <Eigen/Geometry>
#include <random>

#include "core/particle_store.hpp"
#include "gravity/softening.hpp"
#include "sinks/sink_physics.hpp"
#include "sph/kernels.hpp"

namespace virial::sinks::testing {

//! Totals that accretion must conserve.
struct Totals {
  double mass = 0;
  Vec<3> p = Vec<3>::Zero();
  Vec<3> L = Vec<3>::Zero();  //!< orbital + spin
};

inline Totals totals(const ParticleStore<3>& s) {
  Totals t;
  for (std::size_t i = 0; i < s.size(); ++i) {
    t.mass += s.mass[i];
    t.p += s.mass[i] * s.vel[i];
    t.L += s.mass[i] * s.pos[i].cross(s.vel[i]) + s.spin[i];
  }
  return t;
}

//! n gas particles (fields allocated, zeroed) with IDs 1..n.
inline ParticleStore<3> gas_store(std::size_t n) {
  ParticleStore<3> s;
  s.resize(n, FieldGroups{FieldGroup::Gas, FieldGroup::Sinks});
  for (std::size_t i = 0; i < n; ++i) {
    s.pos[i].setZero();
    s.vel[i].setZero();
    s.vel_half[i].setZero();
    s.acc[i].setZero();
    s.acc_grav[i].setZero();
    s.spin[i].setZero();
    s.accretion_radius[i] = 0;
    s.potential[i] = 0;
    s.mass[i] = 1.0 / n;
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Gas;
    s.u[i] = 0;
    s.rho[i] = 1;
    s.div_v[i] = 0;
    s.grad_h[i] = 1;
    s.h[i] = 0.1;
  }
  return s;
}

//! A uniform ball of n gas particles of radius R, mass M, collapsing
//! homologously (v = -c x), cold (u), potentials by direct (softened) sum,
//! accelerations those of the uniform sphere, a = -G M x / R^3 (G = 1), and
//! kernel supports h = 0.4 R (~20-25 neighbours for n = 300-400).
inline ParticleStore<3> collapsing_ball(std::size_t n, double R, double M, double c, double u,
                                        double softening, std::uint64_t seed) {
  ParticleStore<3> s = gas_store(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (std::size_t i = 0; i < n; ++i) {
    Vec<3> x;
    do {
      x = Vec<3>(U(rng), U(rng), U(rng));
    } while (x.squaredNorm() >= 1);
    s.pos[i] = R * x;
    s.vel[i] = -c * s.pos[i];
    s.vel_half[i] = s.vel[i];
    s.mass[i] = M / n;
    s.u[i] = u;
    s.rho[i] = M / (4.0 / 3 * 3.14159265358979 * R * R * R);
    s.div_v[i] = -3 * c;
    s.acc[i] = -M / (R * R * R) * s.pos[i];
    s.h[i] = 0.4 * R;
  }
  const double h_s = gravity::spline_radius(softening);
  for (std::size_t i = 0; i < n; ++i) {
    double phi = 0;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) phi += s.mass[j] * gravity::softened_potential((s.pos[i] - s.pos[j]).norm(), h_s);
    s.potential[i] = phi;
  }
  return s;
}

//! The physics of the tests: G, softening, thermal energy, and the cubic
//! spline's gradient for the creation test's div a.
inline Physics physics(double G, double softening, ThermalEnergy thermal = ThermalEnergy::Evolved) {
  return Physics{G, softening, thermal, &sph::CubicSpline<3>::dW_dr};
}

}  // namespace virial::sinks::testing
