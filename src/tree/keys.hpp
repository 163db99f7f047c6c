#pragma once
//! Morton (Z-order) space-filling-curve keys in 1, 2 and 3 dimensions.
//! A key interleaves the bits of the integer cell coordinates: key bit
//! (b * Dim + d) is bit b of coordinate d, so the Dim bits at shift
//! (kKeyBits - l) * Dim are the child index at tree level l (root = level 0).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.hpp"

namespace virial::tree {

//! Bits per dimension of a key (3D: 21, 2D: 31, 1D: 63), i.e. the deepest tree level.
template <int Dim>
inline constexpr int kKeyBits = Dim == 3 ? 21 : (Dim == 2 ? 31 : 63);

namespace detail {
//! Spreads the low 21 bits of v so that bit b lands at bit 3b.
constexpr std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffffULL;
  v = (v | (v << 32)) & 0x1f00000000ffffULL;
  v = (v | (v << 16)) & 0x1f0000ff0000ffULL;
  v = (v | (v << 8)) & 0x100f00f00f00f00fULL;
  v = (v | (v << 4)) & 0x10c30c30c30c30c3ULL;
  v = (v | (v << 2)) & 0x1249249249249249ULL;
  return v;
}
//! Inverse of spread3.
constexpr std::uint64_t compact3(std::uint64_t v) {
  v &= 0x1249249249249249ULL;
  v = (v | (v >> 2)) & 0x10c30c30c30c30c3ULL;
  v = (v | (v >> 4)) & 0x100f00f00f00f00fULL;
  v = (v | (v >> 8)) & 0x1f0000ff0000ffULL;
  v = (v | (v >> 16)) & 0x1f00000000ffffULL;
  v = (v | (v >> 32)) & 0x1fffffULL;
  return v;
}
//! Spreads the low 32 bits of v so that bit b lands at bit 2b.
constexpr std::uint64_t spread2(std::uint64_t v) {
  v &= 0xffffffffULL;
  v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
  v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
  v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
  v = (v | (v << 2)) & 0x3333333333333333ULL;
  v = (v | (v << 1)) & 0x5555555555555555ULL;
  return v;
}
//! Inverse of spread2.
constexpr std::uint64_t compact2(std::uint64_t v) {
  v &= 0x5555555555555555ULL;
  v = (v | (v >> 1)) & 0x3333333333333333ULL;
  v = (v | (v >> 2)) & 0x0f0f0f0f0f0f0f0fULL;
  v = (v | (v >> 4)) & 0x00ff00ff00ff00ffULL;
  v = (v | (v >> 8)) & 0x0000ffff0000ffffULL;
  v = (v | (v >> 16)) & 0xffffffffULL;
  return v;
}
}  // namespace detail

//! Interleaves integer cell coordinates (each < 2^kKeyBits) into a Morton key.
template <int Dim>
constexpr std::uint64_t morton_encode(const std::array<std::uint64_t, Dim>& q) {
  if constexpr (Dim == 3) {
    return detail::spread3(q[0]) | (detail::spread3(q[1]) << 1) | (detail::spread3(q[2]) << 2);
  } else if constexpr (Dim == 2) {
    return detail::spread2(q[0]) | (detail::spread2(q[1]) << 1);
  } else {
    return q[0] & ((std::uint64_t{1} << 63) - 1);
  }
}

//! Recovers the integer cell coordinates from a Morton key.
template <int Dim>
constexpr std::array<std::uint64_t, Dim> morton_decode(std::uint64_t key) {
  if constexpr (Dim == 3) {
    return {detail::compact3(key), detail::compact3(key >> 1), detail::compact3(key >> 2)};
  } else if constexpr (Dim == 2) {
    return {detail::compact2(key), detail::compact2(key >> 1)};
  } else {
    return {key};
  }
}

//! Integer cell coordinate in [0, 2^kKeyBits) of x along one axis of a root
//! cell [lo, lo + size); positions outside (or NaN) are clamped to the edge cells.
template <int Dim>
inline std::uint64_t quantise(double x, double lo, double size) {
  constexpr double scale = static_cast<double>(std::uint64_t{1} << kKeyBits<Dim>);
  constexpr std::uint64_t top = (std::uint64_t{1} << kKeyBits<Dim>)-1;
  const double s = (x - lo) / size;
  if (!(s > 0.0)) return 0;
  if (s >= 1.0) return top;
  const auto q = static_cast<std::uint64_t>(s * scale);
  return q > top ? top : q;
}

//! Morton key of position x in the cubic root cell [root_lo, root_lo + root_size)^Dim.
template <int Dim>
inline std::uint64_t morton_key(const Vec<Dim>& x, const Vec<Dim>& root_lo, double root_size) {
  std::array<std::uint64_t, Dim> q;
  for (int d = 0; d < Dim; ++d) q[d] = quantise<Dim>(x[d], root_lo[d], root_size);
  return morton_encode<Dim>(q);
}

//! Child index (0 .. 2^Dim - 1) at level depth + 1 of the cell path encoded by key.
template <int Dim>
constexpr int child_index(std::uint64_t key, int depth) {
  return static_cast<int>((key >> ((kKeyBits<Dim> - depth - 1) * Dim)) & ((1u << Dim) - 1));
}

//! Computes the keys of all positions (OpenMP-parallel) into `keys` (resized).
template <int Dim>
void compute_keys(std::span<const Vec<Dim>> pos, const Vec<Dim>& root_lo, double root_size,
                  std::vector<std::uint64_t>& keys);

}  // namespace virial::tree
