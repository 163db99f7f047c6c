#pragma once
//! Building blocks shared by the generators: cubic lattices, a portable
//! seeded random number source, and the nearest integer lattice size.
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "core/vec.hpp"

namespace virial::ics {

//! Points (i + 1/2) * spacing + origin for 0 <= i_d < counts[d], x fastest.
template <int Dim>
std::vector<Vec<Dim>> cubic_lattice(const Vec<Dim>& origin, const std::array<int, Dim>& counts,
                                    double spacing);

//! The integer k >= 1 whose power k^Dim is nearest to n.
int nearest_lattice_side(double n, int dim);

//! Deterministic uniform doubles in [0, 1) from a 64-bit Mersenne twister
//! (bit-exact on every platform, unlike std::uniform_real_distribution).
class Uniform01 {
 public:
  explicit Uniform01(std::uint64_t seed) : rng_(seed) {}
  //! The next number in [0, 1).
  double operator()() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 rng_;
};

}  // namespace virial::ics
