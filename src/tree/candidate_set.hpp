#pragma once
//! Neighbour candidates as arrays (docs/notes/tree.md "Candidates as
//! arrays"): the positions, smoothing lengths and masses of the gas particles
//! a tree walk found, gathered from the store once per walk group. The cuts
//! to each run of leaves and each leaf then test contiguous arrays in SIMD
//! lanes, and a leaf's set is what its particles' distance tests read.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace virial::tree {

template <int Dim>
struct CandidateSet {
  std::array<std::vector<double>, Dim> x;  //!< positions [L]
  std::vector<double> h;                   //!< smoothing lengths [L]
  std::vector<double> m;                   //!< masses [M]
  std::vector<std::uint32_t> index;        //!< store indices, ascending (curve order)

  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  void clear() { n_ = 0; }

  //! Room for `n` entries; the arrays never shrink, so reuse over leaves
  //! costs no allocation and no zero fill.
  void reserve(std::size_t n) {
    if (index.size() >= n) return;
    const std::size_t cap = std::max(n, 2 * index.size());
    for (auto& v : x) v.resize(cap);
    h.resize(cap);
    m.resize(cap);
    index.resize(cap);
  }

  //! Sets the number of valid entries (<= the reserved room).
  void set_size(std::size_t n) { n_ = n; }

 private:
  std::size_t n_ = 0;
};

}  // namespace virial::tree
