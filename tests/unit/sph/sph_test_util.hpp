#pragma once
// Particle sets and O(N^2) references shared by the SPH unit tests.
#include <cmath>
#include <cstdint>
#include <random>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "sph/hydro_solver.hpp"
#include "sph/kernels.hpp"
#include "tree/neighbours.hpp"
#include "tree/octree.hpp"

namespace virial::sph::testing {

//! Adds gas particle k with position x, mass m, zero velocity, h = h0.
template <int Dim>
void set_gas(ParticleStore<Dim>& s, std::size_t k, const Vec<Dim>& x, double m, double h0) {
  s.pos[k] = x;
  s.vel[k] = Vec<Dim>::Zero();
  s.acc[k] = Vec<Dim>::Zero();
  s.mass[k] = m;
  s.id[k] = 1000 + k;
  s.type[k] = ParticleType::Gas;
  s.h[k] = h0;
  s.entropy[k] = 1.0;
}

//! A periodic lattice of n^Dim gas particles in [0, L)^Dim, total mass = L^Dim
//! (density 1), optionally jittered by `jitter` lattice spacings.
template <int Dim>
ParticleStore<Dim> lattice(int n, double L, double h0, double jitter = 0.0, unsigned seed = 1) {
  std::size_t N = 1;
  for (int d = 0; d < Dim; ++d) N *= n;
  ParticleStore<Dim> s;
  s.resize(N, true);
  const double dx = L / n;
  const double m = std::pow(L, Dim) / N;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const Box<Dim> box = Box<Dim>::cubic(L);
  for (std::size_t k = 0; k < N; ++k) {
    Vec<Dim> x;
    std::size_t r = k;
    for (int d = 0; d < Dim; ++d) {
      x[d] = (r % n + 0.5) * dx + jitter * dx * u(rng);
      r /= n;
    }
    set_gas(s, k, box.wrap(x), m, h0);
  }
  return s;
}

//! Random gas particles in [0, L)^Dim with random masses, velocities, entropies.
template <int Dim>
ParticleStore<Dim> random_gas(std::size_t N, double L, unsigned seed) {
  ParticleStore<Dim> s;
  s.resize(N, true);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t k = 0; k < N; ++k) {
    Vec<Dim> x, v;
    for (int d = 0; d < Dim; ++d) {
      x[d] = L * u(rng);
      v[d] = 2.0 * u(rng) - 1.0;
    }
    set_gas(s, k, x, (0.5 + u(rng)) / N, 0.0);
    s.vel[k] = v;
    s.entropy[k] = 0.5 + u(rng);
  }
  return s;
}

//! Builds the tree (reordering the store) with leaf size 8.
template <int Dim>
tree::Octree<Dim> build_tree(ParticleStore<Dim>& s, const Box<Dim>& box) {
  tree::TreeParams tp;
  tp.leaf_size = 8;
  return tree::build(s, box, tp);
}

//! Brute-force rho(h) of particle i over every gas particle.
template <Kernel K, int Dim>
double rho_at(const ParticleStore<Dim>& s, const Box<Dim>& box, std::size_t i, double h) {
  double rho = 0.0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (s.type[j] != ParticleType::Gas) continue;
    rho += s.mass[j] * K::W(box.separation(s.pos[i], s.pos[j]).norm(), h);
  }
  return rho;
}

//! Hydro parameters of the unit tests in Dim dimensions: the classic
//! scheme (cubic spline with 5 / 20 / 50 neighbours, Balsara viscosity, no
//! conduction), whose hand-made references the tests compare with.
template <int Dim>
HydroParams test_params() {
  HydroParams p;
  p.kernel = "cubic";
  p.viscosity = "balsara";
  p.conduction = "none";
  p.n_ngb = Dim == 1 ? 5 : Dim == 2 ? 20 : 50;
  p.h_tolerance = 1e-8;
  return p;
}

// The passes as the integrator runs them: through the solver that
// make_hydro_solver builds from the parameters (kernel, EOS and viscosity
// resolved to types there).

//! Density and h of every gas particle (HydroSolver::density).
template <int Dim>
DensityStats compute_density(ParticleStore<Dim>& s, const tree::Octree<Dim>& t, const Box<Dim>& box,
                             const HydroParams& p) {
  return make_hydro_solver<Dim>(p)->density(s, t, box);
}
//! Pressure and u from A and rho (HydroSolver::update_eos).
template <int Dim>
void update_eos(ParticleStore<Dim>& s, const HydroParams& p) {
  make_hydro_solver<Dim>(p)->update_eos(s);
}
//! Hydro accelerations, dA/dt and v_sig (HydroSolver::forces).
template <int Dim>
void compute_hydro_forces(ParticleStore<Dim>& s, const tree::Octree<Dim>& t, const Box<Dim>& box,
                          const HydroParams& p) {
  make_hydro_solver<Dim>(p)->forces(s, t, box);
}
//! Per-particle Courant steps (HydroSolver::timesteps).
template <int Dim>
void courant_timesteps(const ParticleStore<Dim>& s, const HydroParams& p, std::span<double> dt) {
  make_hydro_solver<Dim>(p)->timesteps(s, dt);
}
//! The smallest Courant step (HydroSolver::timestep).
template <int Dim>
double courant_timestep(const ParticleStore<Dim>& s, const HydroParams& p) {
  return make_hydro_solver<Dim>(p)->timestep(s);
}

}  // namespace virial::sph::testing
