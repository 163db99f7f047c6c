#pragma once
//! Snapshots with stars (PartType4) for the stellar-mass tests: written by
//! the snapshot writer from given star positions and masses, with a few
//! random gas particles beside them.
#include <random>
#include <string>
#include <vector>

#include "../io/io_test_util.hpp"
#include "core/box.hpp"
#include "core/units.hpp"
#include "io/snapshot.hpp"

namespace virial::render::test {

//! Stars of given positions and masses.
struct Stars {
  std::vector<Vec<3>> pos;
  std::vector<double> mass;
};

//! n stars in a Gaussian ball of dispersion sigma around c, masses
//! uniform in [0.5, 1.5] m, appended to s.
inline void add_cluster(Stars& s, std::size_t n, const Vec<3>& c, double sigma, double m,
                        unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (std::size_t i = 0; i < n; ++i) {
    s.pos.push_back(c + Vec<3>(g(rng), g(rng), g(rng)));
    s.mass.push_back(m * u(rng));
  }
}

//! A store of n_gas random gas particles followed by the stars [begin, end) of `s`.
inline ParticleStore<3> store_with_stars(const Stars& s, std::size_t begin, std::size_t end,
                                         std::size_t n_gas, unsigned seed = 5) {
  ParticleStore<3> p = io::test::random_store<3>(n_gas, end - begin, seed);
  for (std::size_t i = begin; i < end; ++i) {
    const std::size_t k = n_gas + (i - begin);
    p.type[k] = ParticleType::Star;
    p.pos[k] = s.pos[i];
    p.mass[k] = s.mass[i];
  }
  return p;
}

//! Writes `s` with 20 random gas particles to `path` (one file).
inline void write_stars(const std::string& path, const Stars& s, const Box<3>& box = Box<3>{},
                        const UnitSystem& units = UnitSystem{}) {
  io::SnapshotMeta meta;
  meta.time = 0.5;
  meta.units = units;
  io::write_snapshot(path, store_with_stars(s, 0, s.pos.size(), 20), box, meta);
}

}  // namespace virial::render::test
