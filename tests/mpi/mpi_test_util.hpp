#pragma once
//! Shared code of the multi-process tests: the communicator, a global
//! particle set that every process generates alike, byte comparison, the
//! particle-by-particle comparison of a run against its one-process reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/particle_store.hpp"
#include "integrate/simulation_params.hpp"
#include "parallel/communicator.hpp"
#include "parallel/store_ops.hpp"

namespace virial::parallel::test {

//! The communicator of all test processes (set by main).
const Communicator& world(const Communicator* set = nullptr);

//! The MPI tests' Evrard sphere: SPH + tree gravity (G = 1, eps = 0.04,
//! theta = 0.5), time bins when `bins`, leaves of `leaf_size`.
inline integrate::SimulationParams evrard_params(bool bins, int leaf_size, bool refit) {
  integrate::SimulationParams p;
  p.tree.leaf_size = leaf_size;
  p.time.block_steps = bins;
  p.hydro.enabled = true;
  p.hydro.gamma = 5.0 / 3;
  p.hydro.n_ngb = 50;
  p.gravity.enabled = true;
  p.gravity.G = 1;
  p.gravity.softening = 0.04;
  p.gravity.theta = 0.5;
  // Rebuilt at every step unless `refit` (the default fraction: refits in
  // between, on one process and on all).
  if (!refit) p.tree.rebuild_fraction = 1e-12;
  return p;
}

//! Every field group (sinks, stars, the long-range field), gas when `gas`:
//! hand-made sets may fill any field (a Simulation drops what its run does
//! not use).
inline FieldGroups every_group(bool gas) {
  return FieldGroups{FieldGroup::LongRange, FieldGroup::Sinks, FieldGroup::Stars}.with(
      FieldGroup::Gas, gas);
}

//! n particles with every field zero (gas fields when `gas`): the start of
//! a hand-made set.
template <int Dim>
ParticleStore<Dim> zeroed_store(std::size_t n, bool gas) {
  ParticleStore<Dim> s;
  s.resize(n, every_group(gas));
  s.for_each_field([](const FieldInfo&, auto& v) {
    std::fill(v.begin(), v.end(), zero_value<typename std::decay_t<decltype(v)>::value_type>());
  });
  return s;
}

//! n particles with random bits in every field, IDs 0 .. n-1, positions a
//! uniform cube [0, 1)^Dim plus (cluster) a dense clump of a third of them
//! (r^-2-like), every third particle gas (gas fields for all). The same on
//! every process for the same seed.
template <int Dim>
ParticleStore<Dim> global_set(std::size_t n, unsigned seed, bool with_gas = true,
                              bool cluster = true) {
  ParticleStore<Dim> s;
  s.resize(n, every_group(with_gas));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  s.for_each_field([&](const FieldInfo&, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    for (auto& x : v) {
      if constexpr (std::is_same_v<T, double>) {
        x = U(rng) * 1e3 - 5e2;
      } else if constexpr (std::is_same_v<T, std::uint64_t>) {
        x = rng();
      } else if constexpr (std::is_same_v<T, ParticleType>) {
        x = ParticleType::Collisionless;
      } else {
        for (int d = 0; d < Dim; ++d) x[d] = U(rng) * 2 - 1;
      }
    }
  });
  for (std::size_t i = 0; i < n; ++i) {
    s.id[i] = i;
    if (with_gas && i % 3 == 0) s.type[i] = ParticleType::Gas;
    for (int d = 0; d < Dim; ++d) s.pos[i][d] = U(rng);
    if (cluster && i % 3 == 1) {
      const double r = 0.2 * std::pow(U(rng), 2.0);
      for (int d = 0; d < Dim; ++d) s.pos[i][d] = 0.3 + r * (2 * U(rng) - 1);
    }
  }
  return s;
}

//! The particles with i % size == rank (a scattered start, far from the domains).
template <int Dim>
ParticleStore<Dim> share_of(const ParticleStore<Dim>& all, const Communicator& comm) {
  std::vector<std::uint32_t> keep;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % comm.size()) == comm.rank())
      keep.push_back(static_cast<std::uint32_t>(i));
  ParticleStore<Dim> s;
  s.resize(keep.size(), all.groups());
  const auto* src = &all;
  std::size_t f = 0;
  s.for_each_field([&](const FieldInfo&, auto& v) {
    std::size_t g = 0;
    src->for_each_field([&](const FieldInfo&, const auto& w) {
      if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::decay_t<decltype(w)>>) {
        if (g == f && !w.empty())
          for (std::size_t k = 0; k < keep.size(); ++k) v[k] = w[keep[k]];
      }
      ++g;
    });
    ++f;
  });
  return s;
}

//! Number of fields whose bytes differ between particle i of a and j of b.
template <int Dim>
int differing_fields(const ParticleStore<Dim>& a, std::size_t i, const ParticleStore<Dim>& b,
                     std::size_t j) {
  int bad = 0;
  std::size_t f = 0;
  a.for_each_field([&](const FieldInfo&, const auto& v) {
    std::size_t g = 0;
    b.for_each_field([&](const FieldInfo&, const auto& w) {
      if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::decay_t<decltype(w)>>) {
        if (g == f) {
          if (v.empty() != w.empty())
            ++bad;
          else if (!v.empty() && std::memcmp(&v[i], &w[j], sizeof(v[i])) != 0)
            ++bad;
        }
      }
      ++g;
    });
    ++f;
  });
  return bad;
}

}  // namespace virial::parallel::test

namespace virial::parallel::test {

//! Appends every particle of b to a (same fields present in both).
template <int Dim>
void append(ParticleStore<Dim>& a, const ParticleStore<Dim>& b) {
  const std::size_t na = a.size();
  a.resize(na + b.size(), a.groups());
  std::size_t f = 0;
  a.for_each_field([&](const FieldInfo&, auto& v) {
    std::size_t g = 0;
    b.for_each_field([&](const FieldInfo&, const auto& w) {
      if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::decay_t<decltype(w)>>) {
        if (g == f && !w.empty())
          for (std::size_t k = 0; k < w.size(); ++k) v[na + k] = w[k];
      }
      ++g;
    });
    ++f;
  });
}

}  // namespace virial::parallel::test

namespace virial::parallel::test {

//! The largest differences of a run's particles from its one-process
//! reference's (compare_by_id).
struct WorstDiff {
  double pos = 0, vel = 0, acc = 0, rho = 0, entropy = 0;
  //! Keeps the larger of each difference.
  void take(const WorstDiff& w) {
    pos = std::max(pos, w.pos);
    vel = std::max(vel, w.vel);
    acc = std::max(acc, w.acc);
    rho = std::max(rho, w.rho);
    entropy = std::max(entropy, w.entropy);
  }
};

//! Largest differences of this process's particles from the reference's
//! particle of the same ID, over all processes (collective): positions over
//! `length` (the problem's scale), velocities and accelerations relative to
//! the reference's largest, densities and entropies relative (gas).
template <int Dim>
WorstDiff compare_by_id(const ParticleStore<Dim>& s, const ParticleStore<Dim>& ref, double length) {
  std::unordered_map<std::uint64_t, std::size_t> at;
  for (std::size_t i = 0; i < ref.size(); ++i) at[ref.id[i]] = i;
  double v_max = 0, a_max = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    v_max = std::max(v_max, ref.vel[i].norm());
    a_max = std::max(a_max, ref.acc[i].norm());
  }
  WorstDiff w;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::size_t j = at.at(s.id[i]);
    w.pos = std::max(w.pos, (s.pos[i] - ref.pos[j]).norm() / length);
    w.vel = std::max(w.vel, (s.vel[i] - ref.vel[j]).norm() / v_max);
    w.acc = std::max(w.acc, (s.acc[i] - ref.acc[j]).norm() / a_max);
    if (s.type[i] == ParticleType::Gas) {
      w.rho = std::max(w.rho, std::fabs(s.rho[i] / ref.rho[j] - 1));
      w.entropy = std::max(w.entropy, std::fabs(s.entropy[i] / ref.entropy[j] - 1));
    }
  }
  double v[5] = {w.pos, w.vel, w.acc, w.rho, w.entropy};
  world().allreduce(std::span<double>(v, 5), Op::Max);
  return {v[0], v[1], v[2], v[3], v[4]};
}

}  // namespace virial::parallel::test
