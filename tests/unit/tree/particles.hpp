#pragma once
//! Particle sets for the tree tests: uniform, clustered, degenerate.
#include <cmath>
#include <cstdint>
#include <random>

#include "core/box.hpp"
#include "core/particle_store.hpp"

namespace virial::tree::testing {

//! Store with n particles, all fields allocated when with_gas; every `gas_every`-th
//! particle is gas (1: all gas), the others collisionless. Masses vary in [0.5, 1.5).
template <int Dim>
ParticleStore<Dim> make_store(std::size_t n, bool with_gas, int gas_every = 1) {
  ParticleStore<Dim> s;
  s.resize(n, with_gas);
  std::mt19937_64 rng(12345 + n);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (std::size_t i = 0; i < n; ++i) {
    s.mass[i] = u(rng);
    s.id[i] = i;
    s.type[i] = (with_gas && i % gas_every == 0) ? ParticleType::Gas : ParticleType::Collisionless;
    s.pos[i].setZero();
    s.vel[i].setZero();
  }
  return s;
}

//! Uniform positions in [0, L)^Dim.
template <int Dim>
void fill_uniform(ParticleStore<Dim>& s, double L, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, L);
  for (auto& x : s.pos)
    for (int d = 0; d < Dim; ++d) x[d] = u(rng);
}

//! Plummer-like cluster (density ~ r^-2 inside, truncated at r_max) about `centre`.
template <int Dim>
void fill_cluster(ParticleStore<Dim>& s, const Vec<Dim>& centre, double r_max, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto& x : s.pos) {
    Vec<Dim> dir;
    do {
      for (int d = 0; d < Dim; ++d) dir[d] = g(rng);
    } while (dir.norm() == 0.0);
    dir.normalize();
    // r^-2 density in 3D: M(<r) ~ r, so r = r_max * u; sharpen it with u^2.
    const double r = r_max * u(rng) * u(rng);
    x = centre + r * dir;
  }
}

//! Smoothing lengths h_i = h0 * (0.5 + u) for gas particles.
template <int Dim>
void fill_h(ParticleStore<Dim>& s, double h0, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (auto& h : s.h) h = h0 * u(rng);
}

}  // namespace virial::tree::testing
