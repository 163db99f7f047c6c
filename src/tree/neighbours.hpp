#pragma once
//! SPH neighbour search over the one octree: candidate collection for a box
//! (the interaction list shared by a leaf's particles), CSR neighbour lists,
//! and the O(N^2) reference. Positions in a periodic box are assumed wrapped
//! into [0, L) (Box::wrap), so that one application of Box::separation gives
//! the minimum image.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "tree/candidate_set.hpp"
#include "tree/octree.hpp"
#include "tree/walk_groups.hpp"

namespace virial::tree {

//! Which pairs are neighbours.
enum class NeighbourMode {
  Gather,    //!< r_ij < h_i (density, h iteration)
  Symmetric  //!< r_ij < max(h_i, h_j) (forces)
};

//! Appends to `out` (store indices, ascending) every GAS particle j that may
//! lie within `radius` of some point of the box [lo, hi] (minimum image in a
//! periodic box); in Symmetric mode also every gas j whose own h_j reaches the
//! box (uses node h_max: refit or update_h_max after changing h). A superset:
//! callers filter by exact distance. Throws InputError if a periodic box has a
//! side <= 2 * radius.
template <int Dim>
void collect_candidates(const Octree<Dim>& tree, const ParticleStore<Dim>& store,
                        const Box<Dim>& box, const Vec<Dim>& lo, const Vec<Dim>& hi, double radius,
                        NeighbourMode mode, std::vector<std::uint32_t>& out);

//! collect_candidates into arrays: appends the same candidates, in the same
//! order, with their positions, h and masses (tree/candidate_set.hpp).
template <int Dim>
void collect_candidates(const Octree<Dim>& tree, const ParticleStore<Dim>& store,
                        const Box<Dim>& box, const Vec<Dim>& lo, const Vec<Dim>& hi, double radius,
                        NeighbourMode mode, CandidateSet<Dim>& out);

//! Keeps, in order, the candidates of `in` that collect_candidates(tree, ...,
//! lo, hi, radius, mode) would return, appending them to `out`: the same
//! per-particle tests on arrays instead of the tree, in SIMD lanes. `in` must
//! be a superset, e.g. the candidates of an enclosing box with a radius >=
//! `radius`; then the result equals collect_candidates' exactly.
template <int Dim>
void filter_candidates(const Octree<Dim>& tree, const Box<Dim>& box, const CandidateSet<Dim>& in,
                       const Vec<Dim>& lo, const Vec<Dim>& hi, double radius, NeighbourMode mode,
                       CandidateSet<Dim>& out);

//! Calls f(l, candidates) for the leaves tree.leaves[l], l in [l0, l1) (those
//! of one walk group), that have radius(l) > 0, with exactly the candidates
//! collect_candidates(tree, store, box, leaf bbox, radius(l), mode) would
//! give, cut from `group` (the group's candidates for a box and radius that
//! cover every leaf's) in two stages: runs of adjacent leaves holding at most
//! 16 particles, then the leaf. `run` and `leaf` are scratch; f receives leaf.
template <int Dim, class Radius, class F>
void for_each_leaf_candidates(const Octree<Dim>& tree, const Box<Dim>& box,
                              const CandidateSet<Dim>& group, std::size_t l0, std::size_t l1,
                              Radius&& radius, NeighbourMode mode, CandidateSet<Dim>& run,
                              CandidateSet<Dim>& leaf, F&& f) {
  constexpr std::uint32_t kRunParticles = 16;
  std::size_t a = l0;
  while (a < l1) {
    // The run [a, b): adjacent leaves (curve order, so compact), <= 16 particles.
    std::size_t b = a;
    std::uint32_t count = 0;
    Vec<Dim> lo = tree.bbox_lo[tree.leaves[a]], hi = tree.bbox_hi[tree.leaves[a]];
    double r_run = 0.0;
    while (b < l1 && (b == a || count + tree.count(tree.leaves[b]) <= kRunParticles)) {
      const std::int32_t n = tree.leaves[b];
      count += tree.count(n);
      lo = lo.cwiseMin(tree.bbox_lo[n]);
      hi = hi.cwiseMax(tree.bbox_hi[n]);
      r_run = std::max(r_run, static_cast<double>(radius(b)));
      ++b;
    }
    const CandidateSet<Dim>* cand = &group;
    if (r_run > 0.0 && b - a > 1) {
      run.clear();
      filter_candidates(tree, box, group, lo, hi, r_run, mode, run);
      cand = &run;
    }
    for (std::size_t l = a; l < b && r_run > 0.0; ++l) {
      const double r = radius(l);
      if (!(r > 0.0)) continue;
      const std::int32_t n = tree.leaves[l];
      leaf.clear();
      filter_candidates(tree, box, *cand, tree.bbox_lo[n], tree.bbox_hi[n], r, mode, leaf);
      f(l, leaf);
    }
    a = b;
  }
}

//! CSR neighbour lists: the neighbours of particle i are index[offset[i] .. offset[i+1]).
struct NeighbourLists {
  std::vector<std::size_t> offset;   //!< size N + 1
  std::vector<std::uint32_t> index;  //!< store indices
  //! Number of neighbours of particle i.
  std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i]; }
};

//! CSR neighbour lists of every gas particle (self included, sorted ascending);
//! non-gas particles get empty lists. One tree walk per walk group, cut down
//! to each leaf's list, OpenMP over groups, output independent of the thread
//! count. Uses the tree's h_max in Symmetric mode (call update_h_max first if
//! h changed since build/refit).
//! Throws InputError in a periodic box if some h >= half the smallest side.
template <int Dim>
NeighbourLists find_neighbours(const Octree<Dim>& tree, const ParticleStore<Dim>& store,
                               const Box<Dim>& box, NeighbourMode mode);

//! The O(N^2) reference, same output as find_neighbours.
template <int Dim>
NeighbourLists brute_force_neighbours(const ParticleStore<Dim>& store, const Box<Dim>& box,
                                      NeighbourMode mode);

//! Recomputes only the nodes' h_max bottom-up (cheaper than refit when only h changed).
template <int Dim>
void update_h_max(Octree<Dim>& tree, const ParticleStore<Dim>& store);

//! The exact pair test shared by the tree search and the reference: is j a
//! neighbour of i, given the squared minimum-image distance r2 = |x_i - x_j|^2?
inline bool is_neighbour(double r2, double h_i, double h_j, NeighbourMode mode) {
  const double h = mode == NeighbourMode::Gather ? h_i : (h_i > h_j ? h_i : h_j);
  return r2 < h * h;
}

}  // namespace virial::tree
