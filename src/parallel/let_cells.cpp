//! The top tree of the locally essential tree (parallel/let_detail.hpp):
//! this process's domain cells and their moments, every process's cells
//! through one all-to-all, the particles of the small cells, and the top
//! tree over all cells, the same on every process.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/errors.hpp"
#include "parallel/exchange.hpp"
#include "parallel/let_detail.hpp"

namespace virial::parallel::let_detail {
namespace {

//! 1. This process's domain cells: their particles and moments.
void local_cells(TopTree& top, const Communicator& comm, const Domain<3>& domain,
                 const ParticleStore<3>& store, const Tree& tree, std::uint32_t ls,
                 std::span<const std::uint8_t> active) {
  const int me = comm.rank();
  const std::size_t nl = store.size();
  top.mine = cover_key_range<3>(domain.splitters[static_cast<std::size_t>(me)],
                                domain.splitters[static_cast<std::size_t>(me) + 1]);
  const std::vector<KeyCell>& mine = top.mine;
  top.summary.resize(mine.size());
  top.my_active.resize(mine.size());
  if (!active.empty() && active.size() != nl)
    throw RuntimeFailure("let_gravity: the active mask does not match the particle store");
  top.my_b.resize(mine.size());
  top.my_e.resize(mine.size());
  top.my_node.assign(mine.size(), -1);
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const KeyCell& c = mine[i];
    NodeRec& r = top.summary[i];
    const auto kb = tree.keys.begin();
    top.my_b[i] = static_cast<std::uint32_t>(std::lower_bound(kb, tree.keys.end(), c.first) - kb);
    top.my_e[i] = static_cast<std::uint32_t>(
        std::lower_bound(kb, tree.keys.end(), c.first + key_span(c.level)) - kb);
    r.first = c.first;
    r.level = c.level;
    r.owner = me;
    r.count = top.my_e[i] - top.my_b[i];
    double half = 0;
    const V cc = cell_centre(domain.root, c.first, c.level, half);
    for (int d = 0; d < 3; ++d) r.centre[d] = cc[d];
    r.half = half;
    r.a_min = std::numeric_limits<double>::infinity();
    V lo = V::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    V alo = lo, ahi = hi;
    std::uint64_t na = 0;
    for (std::uint32_t j = top.my_b[i]; j < top.my_e[i]; ++j) {
      r.a_min = std::min(r.a_min, store.acc_grav[j].norm());
      lo = lo.cwiseMin(store.pos[j]);
      hi = hi.cwiseMax(store.pos[j]);
      if (!active.empty() && !active[j]) continue;
      alo = alo.cwiseMin(store.pos[j]);
      ahi = ahi.cwiseMax(store.pos[j]);
      ++na;
    }
    for (int d = 0; d < 3; ++d) {
      r.lo[d] = lo[d];
      r.hi[d] = hi[d];
      top.my_active[i].lo[d] = alo[d];
      top.my_active[i].hi[d] = ahi[d];
    }
    top.my_active[i].count = na;
    if (r.count > ls) {
      // The cell is a node of the local tree (every ancestor holds more
      // than leaf_size of these particles, so it was split down to here).
      std::int32_t n = 0;
      while (tree.depth[n] < c.level && !tree.is_leaf(n)) {
        const int shift = (kBits - tree.depth[n] - 1) * 3;
        n = tree.first_child[n] + static_cast<std::int32_t>((c.first >> shift) & 7u);
      }
      if (tree.depth[n] != c.level || tree.begin[n] != top.my_b[i] || tree.end[n] != top.my_e[i])
        throw RuntimeFailure("let_gravity: a domain cell is not a node of the local tree");
      top.my_node[i] = n;
      const double a = r.a_min;
      put_node(r, tree, n);
      r.a_min = a;
    }
  }
}

//! 2. Every process's cells, in rank order = key order, and their active
//! particles' boxes.
void share_cells(TopTree& top, const Communicator& comm) {
  const int me = comm.rank(), P = comm.size();
  std::vector<NodeRec> send;
  for (int q = 0; q < P; ++q) send.insert(send.end(), top.summary.begin(), top.summary.end());
  std::vector<std::size_t> counts(static_cast<std::size_t>(P), top.summary.size()), rc;
  top.all = comm.alltoallv<NodeRec>(send, counts, &rc);
  for (int q = 0; q < me; ++q) top.my_off += rc[static_cast<std::size_t>(q)];
  std::vector<ActiveBox> asend;
  for (int q = 0; q < P; ++q) asend.insert(asend.end(), top.my_active.begin(), top.my_active.end());
  top.all_active = comm.alltoallv<ActiveBox>(asend, counts);
}

//! 3. The particles of small cells (<= leaf_size: leaves of the global tree
//! or parts of one) go to every process.
void gather_small_cells(TopTree& top, const Communicator& comm, const ParticleStore<3>& store,
                        std::uint32_t ls) {
  const int me = comm.rank(), P = comm.size();
  const std::size_t ncells = top.all.size();
  top.gathered_off.assign(ncells, 0);
  std::vector<std::uint32_t> idx;
  std::vector<int> dest;
  for (int q = 0; q < P; ++q) {
    if (q == me) continue;
    for (std::size_t i = 0; i < top.mine.size(); ++i) {
      if (top.summary[i].count > ls) continue;
      for (std::uint32_t j = top.my_b[i]; j < top.my_e[i]; ++j) {
        idx.push_back(j);
        dest.push_back(q);
      }
    }
  }
  top.gathered = exchange_values<ParticleRec>(comm, particle_recs(store, idx), dest);
  std::size_t off = 0;
  for (std::size_t g = 0; g < ncells; ++g) {
    if (top.all[g].owner == me || top.all[g].count > ls) continue;
    top.gathered_off[g] = off;
    off += top.all[g].count;
  }
  if (off != top.gathered.size()) throw RuntimeFailure("let_gravity: small-cell particles lost");
}

//! 4. The top tree, alike everywhere: key cells that straddle domains, split
//! while they hold more than leaf_size particles (the one-process rule).
int build_top(std::vector<Top>& tops, const std::vector<NodeRec>& all, std::uint32_t ls,
              std::uint64_t first, int level, std::size_t ca, std::size_t cb) {
  const int idx = static_cast<int>(tops.size());
  tops.emplace_back();
  Top t;
  t.first = first;
  t.level = level;
  t.ca = ca;
  t.cb = cb;
  for (std::size_t g = ca; g < cb; ++g) {
    const NodeRec& r = all[g];
    t.count += r.count;
    if (r.count == 0) continue;
    t.lo = t.lo.cwiseMin(V(r.lo[0], r.lo[1], r.lo[2]));
    t.hi = t.hi.cwiseMax(V(r.hi[0], r.hi[1], r.hi[2]));
    t.a_min = std::min(t.a_min, r.a_min);
  }
  if (cb - ca == 1 && all[ca].first == first && all[ca].level == level)
    t.kind = Top::Cover;
  else if (t.count == 0)
    t.kind = Top::Empty;
  else if (t.count <= ls || level >= kBits)
    t.kind = Top::Leaf;
  else
    t.kind = Top::Split;
  if (t.kind == Top::Split) {
    std::size_t a = ca;
    for (int k = 0; k < kK; ++k) {
      const std::uint64_t cf = first + static_cast<std::uint64_t>(k) * key_span(level + 1);
      const std::uint64_t ce = cf + key_span(level + 1);
      std::size_t b = a;
      while (b < cb && all[b].first < ce) ++b;
      t.child[k] = build_top(tops, all, ls, cf, level + 1, a, b);
      a = b;
    }
  }
  tops[static_cast<std::size_t>(idx)] = t;
  return idx;
}

}  // namespace

TopTree top_tree(const Communicator& comm, const Domain<3>& domain, const ParticleStore<3>& store,
                 const Tree& tree, std::uint32_t ls, std::span<const std::uint8_t> active) {
  TopTree top;
  local_cells(top, comm, domain, store, tree, ls, active);
  share_cells(top, comm);
  gather_small_cells(top, comm, store, ls);
  build_top(top.tops, top.all, ls, 0, 0, 0, top.all.size());
  return top;
}

}  // namespace virial::parallel::let_detail
