#pragma once
//! Domain decomposition along the space-filling curve: the global key range
//! is cut into one contiguous piece per process, balanced by a per-particle
//! work weight (GADGET-4's and SPH-EXA's Cornerstone's scheme: Springel et al.
//! 2021 §7; Keller et al. 2023 §3). Keys are global: they come from one root
//! cell that every process computes alike (global_root_cell), so a key means
//! the same place on every process.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "core/vec.hpp"
#include "parallel/communicator.hpp"
#include "tree/keys.hpp"

namespace virial::parallel {

//! One past the largest Morton key in Dim dimensions (2^(Dim * kKeyBits)).
template <int Dim>
inline constexpr std::uint64_t kKeyEnd = std::uint64_t{1} << (Dim * tree::kKeyBits<Dim>);

//! The cubic root cell of the keys.
template <int Dim>
struct RootCell {
  Vec<Dim> lo = Vec<Dim>::Zero();  //!< lower corner [L]
  double size = 1.0;               //!< side [L]
};

//! The root cell every process agrees on: the periodic box ([0, max_d L_d)),
//! or the bounding box of all processes' particles enlarged as tree::build
//! does (cube on its largest side, 1e-6 of the extent), so that with one
//! process it is the tree's own root cell. Collective. Throws InputError on a
//! non-finite position (on every process, so none is left waiting).
template <int Dim>
RootCell<Dim> global_root_cell(const Communicator& comm, std::span<const Vec<Dim>> pos,
                               const Box<Dim>& box);

//! Which process owns which keys: process r owns [splitters[r], splitters[r + 1]).
template <int Dim>
struct Domain {
  RootCell<Dim> root;
  std::vector<std::uint64_t> splitters;  //!< size P + 1; splitters[0] = 0, splitters[P] = kKeyEnd

  //! Number of processes the keys are cut for.
  int pieces() const { return static_cast<int>(splitters.size()) - 1; }
  //! The global key of a position.
  std::uint64_t key(const Vec<Dim>& x) const {
    return tree::morton_key<Dim>(x, root.lo, root.size);
  }
  //! The process owning key k.
  int owner(std::uint64_t k) const;
  //! The process owning position x.
  int owner_of(const Vec<Dim>& x) const { return owner(key(x)); }
};

//! An aligned cell of the key tree: the keys [first, first + 2^((kKeyBits - level) Dim)).
struct KeyCell {
  std::uint64_t first = 0;  //!< first key of the cell
  int level = 0;            //!< 0 = root
};

//! The fewest aligned cells whose key ranges, in order, make up exactly [lo,
//! hi) (at most 2 (2^Dim - 1) kKeyBits of them): a process's domain as tree
//! cells, the leaves of the top tree above the local trees.
template <int Dim>
std::vector<KeyCell> cover_key_range(std::uint64_t lo, std::uint64_t hi);

//! Lower corner and side of a key cell in the root cell.
template <int Dim>
std::pair<Vec<Dim>, double> cell_geometry(const RootCell<Dim>& root, const KeyCell& c);

//! Finds the P + 1 splitters (P = comm.size()) that cut the global key range
//! so that each piece carries about 1/P of the total weight: splitter r is
//! the smallest key s with W(key < s) >= r W / P. `keys` are this process's
//! keys (any order), `weights` their work (empty: 1 each; must be >= 0). A
//! piece then differs from W / P by less than the heaviest single key's total
//! weight (with weight 1 and distinct keys: by less than one particle).
//! A K-way search over the key bits, one reduction of (P - 1)(K - 1) values
//! per round (K = 2^12 for a few processes: 6 rounds for 63 bits; fewer bits
//! a round for many, 2 bits at 1e4); deterministic. With `tolerance` > 0
//! each splitter then moves to the boundary of the coarsest key cell that
//! keeps every piece within `tolerance` of W / P (compact cuts, fewer
//! ghosts), written as 1 + the largest key below it. Collective.
template <int Dim>
std::vector<std::uint64_t> find_splitters(const Communicator& comm,
                                          std::span<const std::uint64_t> keys,
                                          std::span<const double> weights, double tolerance = 0);

//! Load statistics over processes.
struct Balance {
  double min = 0, max = 0, mean = 0, total = 0;  //!< of the per-process weight
  //! max / mean (1 = perfect; 0 when there is no weight at all).
  double imbalance() const { return mean > 0 ? max / mean : 0.0; }
};

//! The spread of `local_weight` over processes (e.g. particle count, or work). Collective.
Balance balance(const Communicator& comm, double local_weight);

//! Sum of `weights` (or their count when empty): a process's load.
double total_weight(std::span<const double> weights, std::size_t n);

//! Computes the global root cell, the keys and the splitters for this
//! process's particles. Collective. `weights` and `tolerance` as in
//! find_splitters.
template <int Dim>
Domain<Dim> decompose(const Communicator& comm, const ParticleStore<Dim>& store,
                      const Box<Dim>& box, std::span<const double> weights = {},
                      double tolerance = 0);

//! The decomposition whose pieces the processes hold: every process has the
//! particles of its key range (redistributed at these positions, e.g.
//! restored from checkpoint pieces), whatever weights cut it. Splitter r is
//! 1 + the largest key of processes 0 .. r - 1 (at least 1), which is what
//! find_splitters gives: its splitter is the smallest s with W(key < s) >=
//! t_r, one past a particle's key. Collective.
template <int Dim>
Domain<Dim> domain_of_pieces(const Communicator& comm, const ParticleStore<Dim>& store,
                             const Box<Dim>& box);

}  // namespace virial::parallel
