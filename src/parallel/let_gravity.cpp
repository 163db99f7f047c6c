//! The locally essential tree of parallel/let_gravity.hpp: the top tree from
//! every process's domain cells, the owners' export of the nodes a requester
//! may open, and the one walk over the assembled tree.
#include "parallel/let_gravity.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/errors.hpp"
#include "gravity/opening.hpp"
#include "parallel/exchange.hpp"
#include "parallel/let_nodes.hpp"
#include "tree/keys.hpp"
#include "tree/moments.hpp"
#include "tree/walk_groups.hpp"

namespace virial::parallel {
namespace {

using namespace let_nodes;  // the node arithmetic (parallel/let_nodes.hpp)
using Clock = std::chrono::steady_clock;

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

template <class O>
gravity::GravityStats let_walk(const O& opening, const Communicator& comm, const Domain<3>& domain,
                               ParticleStore<3>& store, const Tree& tree, int leaf_size,
                               const gravity::GravityParams& params,
                               std::span<const std::uint8_t> active, std::uint64_t ti_now,
                               double periodic, const LetWalk& walk, double open_above,
                               LetStats* stats) {
  const int me = comm.rank(), P = comm.size();
  const std::size_t nl = store.size();
  const auto ls = static_cast<std::uint32_t>(leaf_size);
  if (leaf_size < 2) throw InputError("tree.leaf_size must be >= 2 on several processes");
  if (tree.size() == 0 || tree.count(0) != nl)
    throw RuntimeFailure("let_gravity: the tree does not cover the particle store");
  if (store.acc_grav.size() != nl) store.acc_grav.assign(nl, V::Zero());
  const bool gas = store.has_gas_fields() && store.h.size() == nl;

  // 1. This process's domain cells: their particles and moments.
  const std::vector<KeyCell> mine =
      cover_key_range<3>(domain.splitters[static_cast<std::size_t>(me)],
                         domain.splitters[static_cast<std::size_t>(me) + 1]);
  std::vector<NodeRec> summary(mine.size());
  std::vector<ActiveBox> my_active(mine.size());
  if (!active.empty() && active.size() != nl)
    throw RuntimeFailure("let_gravity: the active mask does not match the particle store");
  std::vector<std::uint32_t> my_b(mine.size()), my_e(mine.size());
  std::vector<std::int32_t> my_node(mine.size(), -1);
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const KeyCell& c = mine[i];
    NodeRec& r = summary[i];
    const auto kb = tree.keys.begin();
    my_b[i] = static_cast<std::uint32_t>(std::lower_bound(kb, tree.keys.end(), c.first) - kb);
    my_e[i] = static_cast<std::uint32_t>(
        std::lower_bound(kb, tree.keys.end(), c.first + key_span(c.level)) - kb);
    r.first = c.first;
    r.level = c.level;
    r.owner = me;
    r.count = my_e[i] - my_b[i];
    double half = 0;
    const V cc = cell_centre(domain.root, c.first, c.level, half);
    for (int d = 0; d < 3; ++d) r.centre[d] = cc[d];
    r.half = half;
    r.a_min = std::numeric_limits<double>::infinity();
    V lo = V::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    V alo = lo, ahi = hi;
    std::uint64_t na = 0;
    for (std::uint32_t j = my_b[i]; j < my_e[i]; ++j) {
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
      my_active[i].lo[d] = alo[d];
      my_active[i].hi[d] = ahi[d];
    }
    my_active[i].count = na;
    if (r.count > ls) {
      // The cell is a node of the local tree (every ancestor holds more
      // than leaf_size of these particles, so it was split down to here).
      std::int32_t n = 0;
      while (tree.depth[n] < c.level && !tree.is_leaf(n)) {
        const int shift = (kBits - tree.depth[n] - 1) * 3;
        n = tree.first_child[n] + static_cast<std::int32_t>((c.first >> shift) & 7u);
      }
      if (tree.depth[n] != c.level || tree.begin[n] != my_b[i] || tree.end[n] != my_e[i])
        throw RuntimeFailure("let_gravity: a domain cell is not a node of the local tree");
      my_node[i] = n;
      const double a = r.a_min;
      put_node(r, tree, n);
      r.a_min = a;
    }
  }

  // 2. Every process's cells, in rank order = key order, and their active
  // particles' boxes.
  std::vector<NodeRec> all;
  std::vector<ActiveBox> all_active;
  std::size_t my_off = 0;
  {
    std::vector<NodeRec> send;
    for (int q = 0; q < P; ++q) send.insert(send.end(), summary.begin(), summary.end());
    std::vector<std::size_t> counts(static_cast<std::size_t>(P), summary.size()), rc;
    all = comm.alltoallv<NodeRec>(send, counts, &rc);
    for (int q = 0; q < me; ++q) my_off += rc[static_cast<std::size_t>(q)];
    std::vector<ActiveBox> asend;
    for (int q = 0; q < P; ++q) asend.insert(asend.end(), my_active.begin(), my_active.end());
    all_active = comm.alltoallv<ActiveBox>(asend, counts);
  }
  const std::size_t ncells = all.size();

  // 3. The particles of small cells (<= leaf_size: leaves of the global tree
  // or parts of one) go to every process.
  std::vector<std::size_t> gathered_off(ncells, 0);
  std::vector<ParticleRec> gathered;
  {
    std::vector<std::uint32_t> idx;
    std::vector<int> dest;
    for (int q = 0; q < P; ++q) {
      if (q == me) continue;
      for (std::size_t i = 0; i < mine.size(); ++i) {
        if (summary[i].count > ls) continue;
        for (std::uint32_t j = my_b[i]; j < my_e[i]; ++j) {
          idx.push_back(j);
          dest.push_back(q);
        }
      }
    }
    gathered = exchange_values<ParticleRec>(comm, particle_recs(store, idx), dest);
    std::size_t off = 0;
    for (std::size_t g = 0; g < ncells; ++g) {
      if (all[g].owner == me || all[g].count > ls) continue;
      gathered_off[g] = off;
      off += all[g].count;
    }
    if (off != gathered.size()) throw RuntimeFailure("let_gravity: small-cell particles lost");
  }

  // 4. The top tree, alike everywhere.
  std::vector<Top> tops;
  auto build_top = [&](auto&& self, std::uint64_t first, int level, std::size_t ca,
                       std::size_t cb) -> int {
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
        t.child[k] = self(self, cf, level + 1, a, b);
        a = b;
      }
    }
    tops[static_cast<std::size_t>(idx)] = t;
    return idx;
  };
  build_top(build_top, 0, 0, 0, ncells);

  // 5. Groups that hold particles of several processes (tree::walk_groups's
  // runs of small siblings, found on the top tree): each member process walks
  // for the whole group's box, so its requester box takes in the group. The
  // other members' cells then lie inside that box, so step 6 opens them down
  // to their particles: the group is there in full, as on one process.
  // Time bins: the boxes of the active particles only (a group walks for
  // its active particles' box), the smallest |a_old| of all (a group's
  // criterion takes it over all its particles, which may lie in cells
  // without active ones).
  std::vector<Request> req(static_cast<std::size_t>(P));
  for (std::size_t g = 0; g < ncells; ++g) {
    Request& rq = req[static_cast<std::size_t>(all[g].owner)];
    if (all[g].count > 0) rq.a_min = std::min(rq.a_min, all[g].a_min);
    const ActiveBox& ab = all_active[g];
    if (ab.count > 0)
      rq.add(V(ab.lo[0], ab.lo[1], ab.lo[2]), V(ab.hi[0], ab.hi[1], ab.hi[2]), all[g].a_min);
  }
  std::vector<std::vector<int>> runs;
  auto visit = [&](auto&& self, int ti) -> void {
    const Top& t = tops[static_cast<std::size_t>(ti)];
    bool open = false;
    std::uint64_t cur = 0;
    for (int k = 0; k < kK; ++k) {
      const Top& c = tops[static_cast<std::size_t>(t.child[k])];
      if (c.count == 0) continue;
      if (c.count > kGroup) {
        open = false;
        continue;
      }
      if (open && cur + c.count <= kGroup) {
        runs.back().push_back(t.child[k]);
        cur += c.count;
      } else {
        runs.push_back({t.child[k]});
        cur = c.count;
        open = true;
      }
    }
    for (int k = 0; k < kK; ++k) {
      const Top& c = tops[static_cast<std::size_t>(t.child[k])];
      if (c.count <= kGroup) continue;
      if (c.kind == Top::Split) self(self, t.child[k]);
      if (c.kind == Top::Leaf) runs.push_back({t.child[k]});  // a fat leaf at maximum depth
    }
  };
  if (tops[0].count <= kGroup || tops[0].kind == Top::Leaf)
    runs.push_back({0});
  else if (tops[0].kind == Top::Split)
    visit(visit, 0);
  // A shared group walks on each member process with active particles in
  // it, and its own pairs take every member, active or not: such a process
  // gets the whole group's box (all its particles), so that the other
  // members' cells are opened down to their particles there.
  for (const auto& run : runs) {
    std::vector<int> owners, active_owners;
    Request box;
    for (const int ti : run) {
      const Top& t = tops[static_cast<std::size_t>(ti)];
      for (std::size_t g = t.ca; g < t.cb; ++g) {
        if (all[g].count == 0) continue;
        const int q = all[g].owner;
        if (std::find(owners.begin(), owners.end(), q) == owners.end()) owners.push_back(q);
        if (all_active[g].count > 0 &&
            std::find(active_owners.begin(), active_owners.end(), q) == active_owners.end())
          active_owners.push_back(q);
      }
      if (t.count > 0) box.add(t.lo, t.hi, t.a_min);
    }
    if (owners.size() < 2) continue;
    for (const int q : active_owners)
      req[static_cast<std::size_t>(q)].add(box.lo, box.hi, box.a_min);
  }

  // 6. What this process's subtrees must show each requester: a node that
  // every group in the requester's box accepts goes as a pseudo node (its
  // moments), the others are opened; opened leaves carry their particles.
  // The test repeats the walk's (gravity/tree_gravity.cpp, walk_nodes and
  // build_lists) for the larger box, enlarged by a hair against rounding.
  const double G = params.G;
  const double eps = 1e-9 * domain.root.size;
  std::vector<NodeRec> out;
  std::vector<std::size_t> out_count(static_cast<std::size_t>(P), 0);
  std::vector<std::uint32_t> pidx;
  std::vector<int> pdest;
  for (int q = 0; q < P; ++q) {
    const Request& rq = req[static_cast<std::size_t>(q)];
    if (q == me || !rq.any) continue;
    const V lo = rq.lo - V::Constant(eps), hi = rq.hi + V::Constant(eps);
    const V c = 0.5 * (lo + hi), hw = 0.5 * (hi - lo);
    const double a_min = G > 0 && std::isfinite(rq.a_min) ? rq.a_min * (1 - 1e-9) / G : 0.0;
    // Offsets at the nearest image in a periodic cube.
    auto image = [&](double x) {
      return periodic > 0 ? x - periodic * std::round(x / periodic) : x;
    };
    auto accepted = [&](std::int32_t n) {
      const double cell = 2.0 * tree.half_size[n];
      double d2 = 0;
      bool overlap = true;
      for (int d = 0; d < 3; ++d) {
        const double xl = std::min(tree.bbox_lo[n][d], tree.centre[n][d] - 0.6 * cell);
        const double xh = std::max(tree.bbox_hi[n][d], tree.centre[n][d] + 0.6 * cell);
        const double bc = 0.5 * (xl + xh), bh = 0.5 * (xh - xl);
        const double o = std::fabs(image(bc - c[d]));
        // A node reaching half a box from some target mixes images: opened.
        if (periodic > 0 && o + bh + hw[d] >= 0.5 * periodic) return false;
        if (!(o <= bh + hw[d])) overlap = false;
        const double e = std::max(std::fabs(image(tree.com[n][d] - c[d])) - hw[d], 0.0);
        d2 += e * e;
      }
      if (overlap) return false;
      const double l = (tree.bbox_hi[n] - tree.bbox_lo[n]).maxCoeff();
      if (l > open_above) return false;
      return opening.accept(l * l, tree.mass[n] * l * l, d2, a_min);
    };
    auto emit = [&](auto&& self, std::int32_t n, bool cell_root) -> void {
      NodeRec r;
      put_node(r, tree, n);
      // Nodes of one or two particles go as particles (the walk uses those).
      if (!cell_root && r.count >= 3 && accepted(n)) {
        r.kind = kPseudo;
        out.push_back(r);
        return;
      }
      if (tree.is_leaf(n)) {
        r.kind = kLeaf;
        out.push_back(r);
        for (std::uint32_t j = tree.begin[n]; j < tree.end[n]; ++j) {
          pidx.push_back(j);
          pdest.push_back(q);
        }
        return;
      }
      r.kind = kInner;
      out.push_back(r);
      for (int k = 0; k < kK; ++k) {
        const std::int32_t ch = tree.first_child[n] + k;
        if (tree.count(ch) == 0) {
          NodeRec e;
          put_node(e, tree, ch);
          e.kind = kLeaf;
          out.push_back(e);
        } else {
          self(self, ch, false);
        }
      }
    };
    const std::size_t before = out.size();
    for (std::size_t i = 0; i < mine.size(); ++i) {
      if (my_node[i] < 0) continue;
      if (accepted(my_node[i])) continue;  // the summary will do
      NodeRec h;
      h.kind = kHeader;
      h.owner = static_cast<std::int32_t>(my_off + i);
      out.push_back(h);
      emit(emit, my_node[i], true);
    }
    out_count[static_cast<std::size_t>(q)] = out.size() - before;
  }

  // 7. The exchange: nodes, then the particles of the leaves among them (both
  // by source rank, then in emission order).
  const std::vector<NodeRec> recs = comm.alltoallv<NodeRec>(out, out_count);
  const std::vector<ParticleRec> imported =
      exchange_values<ParticleRec>(comm, particle_recs(store, pidx), pdest);
  std::vector<std::size_t> let_at(ncells, SIZE_MAX), leaf_off(recs.size(), 0);
  {
    std::size_t off = 0;
    for (std::size_t k = 0; k < recs.size(); ++k) {
      if (recs[k].kind == kHeader) let_at[static_cast<std::size_t>(recs[k].owner)] = k + 1;
      if (recs[k].kind == kLeaf) {
        leaf_off[k] = off;
        off += recs[k].count;
      }
    }
    if (off != imported.size()) throw RuntimeFailure("let_gravity: imported particles lost");
  }

  // 8. The tree walked here: the top tree, this process's subtrees, the
  // imported nodes, and pseudo nodes for what is accepted whole. Particles:
  // rows of S = [local | small cells | imported | pseudo fill], picked in
  // curve order. A pseudo node gets min(count, 65) massive stand-ins at its
  // centre of mass, so that its count is the true one up to the group size
  // and tree::walk_groups groups as on one process (a node is never opened:
  // the exporter's test was conservative).
  const std::size_t base_g = nl, base_i = nl + gathered.size(),
                    base_d = nl + gathered.size() + imported.size();
  Tree ct;
  ct.root_lo = domain.root.lo;
  ct.root_size = domain.root.size;
  std::vector<std::uint32_t> pick;
  pick.reserve(base_d);
  std::vector<V> dummy_pos;
  std::vector<double> dummy_mass;
  auto append_cell = [&](std::size_t g) {
    if (all[g].owner == me) {
      const std::size_t i = g - my_off;
      for (std::uint32_t j = my_b[i]; j < my_e[i]; ++j) pick.push_back(j);
    } else {
      for (std::uint32_t j = 0; j < all[g].count; ++j)
        pick.push_back(static_cast<std::uint32_t>(base_g + gathered_off[g] + j));
    }
  };
  auto pseudo = [&](std::int32_t n, const NodeRec& r) {
    get_node(ct, n, r);
    const std::uint32_t m = std::min<std::uint32_t>(r.count, kGroup + 1);
    for (std::uint32_t j = 0; j < m; ++j) {
      pick.push_back(static_cast<std::uint32_t>(base_d + dummy_pos.size()));
      dummy_pos.emplace_back(r.com[0], r.com[1], r.com[2]);
      dummy_mass.push_back(r.mass / m);
    }
  };
  auto add_children = [&](std::int32_t n) {
    const auto c0 = static_cast<std::int32_t>(ct.size());
    for (int k = 0; k < kK; ++k) add_node(ct, ct.depth[n] + 1, V::Zero(), 0.0);
    ct.first_child[n] = c0;
    return c0;
  };
  auto copy_local = [&](auto&& self, std::int32_t m, std::int32_t n) -> void {
    NodeRec r;
    put_node(r, tree, m);
    get_node(ct, n, r);
    ct.begin[n] = static_cast<std::uint32_t>(pick.size());
    if (tree.is_leaf(m)) {
      for (std::uint32_t j = tree.begin[m]; j < tree.end[m]; ++j) pick.push_back(j);
      if (tree.count(m) > 0) ct.leaves.push_back(n);
    } else {
      const std::int32_t c0 = add_children(n);
      for (int k = 0; k < kK; ++k) self(self, tree.first_child[m] + k, c0 + k);
    }
    ct.end[n] = static_cast<std::uint32_t>(pick.size());
  };
  auto from_let = [&](auto&& self, std::size_t& at, std::int32_t n) -> void {
    const NodeRec& r = recs[at++];
    ct.begin[n] = static_cast<std::uint32_t>(pick.size());
    if (r.kind == kPseudo) {
      pseudo(n, r);
      ct.leaves.push_back(n);
    } else if (r.kind == kLeaf) {
      get_node(ct, n, r);
      for (std::uint32_t j = 0; j < r.count; ++j)
        pick.push_back(static_cast<std::uint32_t>(base_i + leaf_off[at - 1] + j));
      if (r.count > 0) ct.leaves.push_back(n);
    } else if (r.kind == kInner) {
      get_node(ct, n, r);
      const std::int32_t c0 = add_children(n);
      for (int k = 0; k < kK; ++k) self(self, at, c0 + k);
    } else {
      throw RuntimeFailure("let_gravity: malformed node list");
    }
    ct.end[n] = static_cast<std::uint32_t>(pick.size());
  };
  Rows S;
  auto pick_row = [&](std::uint32_t k) { return pick[k]; };
  S.add(store, gas);
  S.add(gathered, gas);
  S.add(imported, gas);
  auto from_top = [&](auto&& self, int ti, std::int32_t n) -> void {
    const Top& t = tops[static_cast<std::size_t>(ti)];
    ct.begin[n] = static_cast<std::uint32_t>(pick.size());
    if (t.kind == Top::Leaf) {
      for (std::size_t g = t.ca; g < t.cb; ++g) append_cell(g);
      ct.end[n] = static_cast<std::uint32_t>(pick.size());
      tree::leaf_moments(ct, n, S, pick_row, gas);
      ct.leaves.push_back(n);
    } else if (t.kind == Top::Split) {
      const std::int32_t c0 = add_children(n);
      for (int k = 0; k < kK; ++k) {
        const Top& c = tops[static_cast<std::size_t>(t.child[k])];
        double half = 0;
        ct.centre[c0 + k] = cell_centre(domain.root, c.first, c.level, half);
        ct.half_size[c0 + k] = half;
        ct.bbox_lo[c0 + k] = ct.bbox_hi[c0 + k] = ct.com[c0 + k] = ct.centre[c0 + k];
        self(self, t.child[k], c0 + k);
      }
      ct.end[n] = static_cast<std::uint32_t>(pick.size());
      tree::inner_moments(ct, n);
    } else if (t.kind == Top::Cover) {
      const std::size_t g = t.ca;
      const NodeRec& r = all[g];
      if (r.count == 0) {
        // an empty cell: no particles, moments as tree::build gives them
      } else if (r.count <= ls) {
        for (std::size_t h = t.ca; h < t.cb; ++h) append_cell(h);
        ct.end[n] = static_cast<std::uint32_t>(pick.size());
        tree::leaf_moments(ct, n, S, pick_row, gas);
        ct.leaves.push_back(n);
      } else if (r.owner == me) {
        copy_local(copy_local, my_node[g - my_off], n);
      } else if (let_at[g] != SIZE_MAX) {
        std::size_t at = let_at[g];
        from_let(from_let, at, n);
      } else {
        pseudo(n, r);
        ct.leaves.push_back(n);
      }
    }
    ct.end[n] = static_cast<std::uint32_t>(pick.size());
  };
  {
    double half = 0;
    const V c = cell_centre(domain.root, 0, 0, half);
    add_node(ct, 0, c, half);
    from_top(from_top, 0, 0);
  }
  S.pos.insert(S.pos.end(), dummy_pos.begin(), dummy_pos.end());
  S.mass.insert(S.mass.end(), dummy_mass.begin(), dummy_mass.end());
  S.acc_grav.resize(S.pos.size(), V::Zero());
  S.ti_end.resize(S.pos.size(), 0);
  S.type.resize(S.pos.size(), ParticleType::Collisionless);
  // The walk's store: only the fields tree_gravity reads.
  ParticleStore<3> cs;
  cs.pos.resize(pick.size());
  cs.mass.resize(pick.size());
  cs.acc_grav.resize(pick.size());
  cs.potential.assign(pick.size(), 0.0);
  cs.force_cost.assign(pick.size(), 0.0);  // the walk adds its interactions (work weights)
  for (std::size_t k = 0; k < pick.size(); ++k) {
    cs.pos[k] = S.pos[pick[k]];
    cs.mass[k] = S.mass[pick[k]];
    cs.acc_grav[k] = S.acc_grav[pick[k]];
  }
  ct.keys.assign(cs.size(), 0);
  if (ct.count(0) != cs.size())
    throw RuntimeFailure("let_gravity: the assembled tree is inconsistent");

  // 9. The walk: the targets are this process's (active) particles and, in
  // groups shared with other processes, the group's other active particles
  // (so that the walk is for the one-process box; their results are dropped).
  auto is_active = [&](std::size_t k) {
    if (pick[k] < nl) return active.empty() || active[pick[k]] != 0;
    if (pick[k] >= base_d) return false;  // a pseudo node's stand-in
    return active.empty() || S.ti_end[pick[k]] == ti_now;
  };
  std::vector<std::uint8_t> act(cs.size(), 0);
  {
    const tree::WalkGroups<3> groups = tree::walk_groups(ct);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      bool mine_active = false;
      for (std::uint32_t k = groups.begin[g]; k < groups.end[g] && !mine_active; ++k)
        mine_active = pick[k] < nl && is_active(k);
      if (!mine_active) continue;
      for (std::uint32_t k = groups.begin[g]; k < groups.end[g]; ++k) act[k] = is_active(k);
    }
  }
  const auto walk_start = Clock::now();
  const gravity::GravityStats gs =
      walk ? walk(cs, ct, act)
           : gravity::tree_gravity(cs, ct, params, opening, gravity::FarField::Single,
                                   gravity::OpenLaw{}, act);
  const auto walk_end = Clock::now();
  store.potential.resize(nl, 0.0);
  store.force_cost.resize(nl, 0.0);
  for (std::size_t k = 0; k < cs.size(); ++k) {
    if (pick[k] >= nl || !act[k]) continue;
    store.acc_grav[pick[k]] = cs.acc_grav[k];
    store.potential[pick[k]] = cs.potential[k];
    store.force_cost[pick[k]] += cs.force_cost[k];  // the walk's interactions (work weights)
  }
  if (stats) {
    stats->top_cells = ncells;
    stats->imported_nodes = recs.size();
    stats->imported_particles = gathered.size() + imported.size();
    stats->tree_nodes = ct.size();
    stats->walk_seconds = std::chrono::duration<double>(walk_end - walk_start).count();
  }
  return gs;
}

}  // namespace

gravity::GravityStats let_gravity(const Communicator& comm, const Domain<3>& domain,
                                  ParticleStore<3>& store, const tree::Octree<3>& tree,
                                  int leaf_size, const gravity::GravityParams& params, bool first,
                                  std::span<const std::uint8_t> active, std::uint64_t ti_now,
                                  double periodic, const LetWalk& walk, double open_above,
                                  LetStats* stats) {
  const auto start = Clock::now();
  const gravity::GravityStats gs =
      gravity::OpeningCriteria::select(params.opening, "gravity.opening", [&](auto o) {
        using O = typename decltype(o)::type;
        if constexpr (O::needs_old_acceleration) {
          if (first)
            return let_walk(gravity::GeometricOpening::from(params), comm, domain, store, tree,
                            leaf_size, params, active, ti_now, periodic, walk, open_above, stats);
        }
        return let_walk(O::from(params), comm, domain, store, tree, leaf_size, params, active,
                        ti_now, periodic, walk, open_above, stats);
      });
  if (stats) stats->seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return gs;
}

}  // namespace virial::parallel
