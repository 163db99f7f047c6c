#pragma once
//! Counter-based random numbers: a uniform number from a hash of integers
//! (particle IDs, the bits of a time), so that a run draws the same numbers
//! on any number of threads or processes and after a restart. Star
//! formation and feedback draw their stochastic events with it.
#include <cstdint>

namespace virial {

//! SplitMix64's finaliser (Steele, Lea & Flood 2014): a bijection of 64-bit
//! words whose outputs pass BigCrush for consecutive inputs.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

//! The top 53 bits of a hash as a uniform number in [0, 1).
constexpr double unit_interval(std::uint64_t hash) {
  return static_cast<double>(hash >> 11) * 0x1.0p-53;
}

}  // namespace virial
