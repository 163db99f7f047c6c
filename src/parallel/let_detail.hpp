#pragma once
//! The stages of the locally essential tree of parallel/let_gravity.hpp, in
//! the order let_gravity.cpp runs them (docs/notes/parallel.md, "Gravity: the
//! locally essential tree"): the top tree from every process's domain cells
//! (let_cells.cpp), the requester boxes (let_request.cpp), the owners' export
//! and its exchange (let_export.cpp), the tree walked here
//! (let_assembly.cpp). The node arithmetic is parallel/let_nodes.hpp's.
//! Internal to src/parallel.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/particle_store.hpp"
#include "parallel/communicator.hpp"
#include "parallel/domain.hpp"
#include "parallel/let_nodes.hpp"

namespace virial::parallel::let_detail {

using namespace let_nodes;  // the node arithmetic (parallel/let_nodes.hpp)

//! A node of the top tree (the key cells above the domain cells), the same on
//! every process.
struct Top {
  enum Kind { Empty, Cover, Leaf, Split } kind = Empty;
  std::uint64_t first = 0;
  int level = 0;
  std::size_t ca = 0, cb = 0;  //!< the domain cells inside: all[ca..cb)
  std::uint64_t count = 0;
  int child[kK] = {};
  V lo = V::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double a_min = std::numeric_limits<double>::infinity();
};

//! The active particles of a domain cell (time bins: only their groups walk,
//! each for the box of its active particles, tree_gravity.cpp).
struct ActiveBox {
  double lo[3] = {}, hi[3] = {};
  std::uint64_t count = 0;
};

//! A requester's box: every target group of process q lies inside.
struct Request {
  bool any = false;
  V lo = V::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double a_min = std::numeric_limits<double>::infinity();
  void add(const V& l, const V& h, double a) {
    any = true;
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(h);
    a_min = std::min(a_min, a);
  }
};

//! What every process knows after the first exchanges (let_cells.cpp).
struct TopTree {
  // This process's domain cells (cover_key_range of its key range), one
  // entry each: the summary it sends, its active particles' box, its
  // particles [my_b, my_e) of the store (key order) and its node of the
  // local tree (-1 for cells of <= leaf_size particles).
  std::vector<KeyCell> mine;
  std::vector<NodeRec> summary;
  std::vector<ActiveBox> my_active;
  std::vector<std::uint32_t> my_b, my_e;
  std::vector<std::int32_t> my_node;
  // Every process's cells, in rank order = key order, their active boxes,
  // and the index of this process's first cell among them.
  std::vector<NodeRec> all;
  std::vector<ActiveBox> all_active;
  std::size_t my_off = 0;
  // The particles of the other processes' small cells (<= leaf_size):
  // all[g]'s from gathered[gathered_off[g]].
  std::vector<ParticleRec> gathered;
  std::vector<std::size_t> gathered_off;
  //! The top tree, alike everywhere; tops[0] is the root.
  std::vector<Top> tops;
};

//! The domain cells of this process and of all (the summaries' exchange),
//! the small cells' particles, and the top tree over them. `tree` is the
//! local tree of `store` (leaf size `ls`); `active` empty or one entry per
//! particle. Collective.
TopTree top_tree(const Communicator& comm, const Domain<3>& domain, const ParticleStore<3>& store,
                 const Tree& tree, std::uint32_t ls, std::span<const std::uint8_t> active);

//! Every process's requester box (let_request.cpp): its active particles'
//! boxes, widened by the walk groups it shares with other processes.
std::vector<Request> requests(const TopTree& top, int processes);

//! What the walk's export test takes besides the opening criterion
//! (parallel/let_gravity.hpp's arguments).
struct ExportTest {
  double G = 0;          //!< gravity.G
  double root_size = 0;  //!< the root cell's side (the rounding margin's scale)
  double periodic = 0;   //!< > 0: a periodic cube of that side
  double open_above = std::numeric_limits<double>::infinity();
};

//! What this process sends (let_export.cpp): nodes[...] by destination,
//! count[q] for process q, and the particles pidx[k] of the opened leaves to
//! process pdest[k].
struct Export {
  std::vector<NodeRec> nodes;
  std::vector<std::size_t> count;
  std::vector<std::uint32_t> pidx;
  std::vector<int> pdest;
};

//! The nodes of this process's subtrees that each requester may open
//! (instantiated for every gravity::OpeningCriteria type).
template <class O>
Export export_nodes(const O& opening, const ExportTest& test, const Tree& tree, const TopTree& top,
                    const std::vector<Request>& req, int me);

//! What this process received: the nodes (by source rank, then in emission
//! order), the particles of the leaves among them (leaf recs[k]'s from
//! particles[leaf_off[k]]), and for each domain cell g of another process
//! the index after its header in recs (SIZE_MAX: none, the summary does).
struct Import {
  std::vector<NodeRec> recs;
  std::vector<ParticleRec> particles;
  std::vector<std::size_t> let_at, leaf_off;
};

//! Sends `ex` (particles from `store`). Collective.
Import exchange_export(const Communicator& comm, const ParticleStore<3>& store, const Export& ex,
                       std::size_t ncells);

//! The tree walked here and its store (let_assembly.cpp). Row k of `store`
//! is row pick[k] of [local | small cells | imported | pseudo fill]; the rows
//! from `stand_ins` on are the pseudo nodes' stand-ins; ti_end is per row of
//! that list.
struct Assembled {
  Tree tree;
  ParticleStore<3> store;
  std::vector<std::uint32_t> pick;
  std::vector<std::uint64_t> ti_end;
  std::size_t stand_ins = 0;
};

//! Assembles the top tree, this process's subtrees (`tree` over `store`),
//! the imported nodes, and pseudo nodes for what is accepted whole.
Assembled assemble(const RootCell<3>& root, const ParticleStore<3>& store, const Tree& tree,
                   std::uint32_t ls, int me, const TopTree& top, const Import& imp);

}  // namespace virial::parallel::let_detail
