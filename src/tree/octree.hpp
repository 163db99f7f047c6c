#pragma once
//! The one Barnes-Hut octree (binary tree in 1D, quadtree in 2D) that serves
//! both the SPH neighbour search and the gravity walk (docs/notes/tree.md).
//! Nodes live in flat arrays; node 0 is the root. The particle store is
//! reordered along the space-filling curve when the tree is built, so a node
//! owns the contiguous particle range [begin, end).
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "core/vec.hpp"

namespace virial::tree {

//! Tree construction parameters.
struct TreeParams {
  int leaf_size = 16;  //!< maximum particles in a leaf (unless at max depth)
  //! Depth cap: a node this deep stays a leaf whatever its count, so particles
  //! at identical positions cannot recurse forever.
  int max_depth = 0;  //!< 0 = as deep as the key resolution allows
};

//! Number of independent quadrupole components in Dim dimensions (symmetric
//! tensor: 1, 3, 6).
template <int Dim>
inline constexpr int kQuadComponents = Dim*(Dim + 1) / 2;

//! Position of component (a, b) of a symmetric Dim x Dim tensor in Octree::Quad
//! (order xx, xy, yy, xz, yz, zz: column b, rows a <= b).
constexpr int quad_index(int a, int b) {
  return a <= b ? b * (b + 1) / 2 + a : a * (a + 1) / 2 + b;
}

template <int Dim>
struct Octree {
  static constexpr int kChildren = 1 << Dim;
  using V = Vec<Dim>;
  //! Symmetric second moment, components xx (1D); xx, xy, yy (2D); xx, xy, yy, xz, yz, zz (3D).
  using Quad = Eigen::Matrix<double, kQuadComponents<Dim>, 1>;

  // --- per node (index n) ---
  //! -1 for a leaf; else the children are first_child[n] + k, k < kChildren (contiguous).
  std::vector<std::int32_t> first_child;
  std::vector<std::uint32_t> begin, end;  //!< particle range in store order
  std::vector<std::uint8_t> depth;        //!< root = 0
  std::vector<V> centre;                  //!< geometric centre of the cell [L]
  std::vector<double> half_size;          //!< half the cell's side length [L]
  std::vector<V> bbox_lo, bbox_hi;        //!< tight bounding box of the node's particles [L]
  std::vector<double> h_max;  //!< max smoothing length of its gas particles (0 if none) [L]
  std::vector<double> mass;   //!< total mass [M]
  std::vector<V> com;         //!< centre of mass [L] (centre of the bbox if massless)
  //! Raw (not traceless) second moment about com, sum m (x-com)_a (x-com)_b [M L^2].
  std::vector<Quad> quad;

  std::vector<std::int32_t> leaves;  //!< indices of all leaf nodes with particles, in curve order
  std::vector<std::uint64_t> keys;   //!< space-filling-curve key of each particle (store order)
  V root_lo = V::Zero();             //!< lower corner of the root cell [L]
  double root_size = 0.0;            //!< side length of the (cubic) root cell [L]

  //! Number of nodes.
  std::size_t size() const { return first_child.size(); }
  //! True when node n has no children.
  bool is_leaf(std::int32_t n) const { return first_child[n] < 0; }
  //! Particle count of node n.
  std::uint32_t count(std::int32_t n) const { return end[n] - begin[n]; }
  //! Bytes held by the node and key arrays (memory reports).
  std::size_t bytes() const;
};

//! Builds the tree over all particles of `store`, reordering the store along
//! the space-filling curve. O(N log N), OpenMP-parallel. The root cell covers
//! the periodic box, or the particles' bounding box when open. Also computes
//! every node's moments (see refit). Works for N = 0 and N = 1.
template <int Dim>
Octree<Dim> build(ParticleStore<Dim>& store, const Box<Dim>& box, const TreeParams& params);

//! build() in a given cubic root cell [root_lo, root_lo + root_size)^Dim
//! instead of the one chosen from the box or the particles: the local trees
//! of a distributed run use the global root cell, so that keys and cells mean
//! the same on every process (parallel/domain.hpp). Positions outside the
//! cell are clamped to its edge cells (keys); node boxes stay tight.
template <int Dim>
Octree<Dim> build_in_cell(ParticleStore<Dim>& store, const TreeParams& params,
                          const Vec<Dim>& root_lo, double root_size);

//! Recomputes bounding boxes, h_max, mass, com and quadrupoles bottom-up from
//! the current particle data, keeping the topology (particles that drifted a
//! little stay in their leaf; their bbox may then exceed the cell).
template <int Dim>
void refit(Octree<Dim>& tree, const ParticleStore<Dim>& store);

//! Walks the tree from the root, depth first. For each node n, descend(n)
//! decides: false skips the node's subtree (it was accepted or is irrelevant);
//! true opens it: a leaf is then passed to on_leaf(n), an inner node's
//! non-empty children are visited. Both callbacks may accumulate state.
template <int Dim, class Descend, class OnLeaf>
void traverse(const Octree<Dim>& tree, Descend&& descend, OnLeaf&& on_leaf) {
  if (tree.size() == 0 || tree.count(0) == 0) return;
  std::int32_t stack[64 * Octree<Dim>::kChildren];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::int32_t n = stack[--top];
    if (!descend(n)) continue;
    if (tree.is_leaf(n)) {
      on_leaf(n);
      continue;
    }
    const std::int32_t c0 = tree.first_child[n];
    for (int k = Octree<Dim>::kChildren - 1; k >= 0; --k) {
      if (tree.count(c0 + k) > 0) stack[top++] = c0 + k;
    }
  }
}

}  // namespace virial::tree
