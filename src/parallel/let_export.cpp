//! The owners' side of the locally essential tree (parallel/let_detail.hpp):
//! the nodes of this process's subtrees each requester may open, and their
//! exchange with the particles of the opened leaves.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/errors.hpp"
#include "gravity/opening.hpp"
#include "parallel/exchange.hpp"
#include "parallel/let_detail.hpp"

namespace virial::parallel::let_detail {

// 6. What this process's subtrees must show each requester: a node that
// every group in the requester's box accepts goes as a pseudo node (its
// moments), the others are opened; opened leaves carry their particles.
// The test repeats the walk's (gravity/tree_gravity.cpp, walk_nodes and
// build_lists) for the larger box, enlarged by a hair against rounding.
template <class O>
Export export_nodes(const O& opening, const ExportTest& test, const Tree& tree, const TopTree& top,
                    const std::vector<Request>& req, int me) {
  const int P = static_cast<int>(req.size());
  const double G = test.G, periodic = test.periodic, open_above = test.open_above;
  const double eps = 1e-9 * test.root_size;
  Export ex;
  std::vector<NodeRec>& out = ex.nodes;
  ex.count.assign(static_cast<std::size_t>(P), 0);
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
          ex.pidx.push_back(j);
          ex.pdest.push_back(q);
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
    for (std::size_t i = 0; i < top.mine.size(); ++i) {
      if (top.my_node[i] < 0) continue;
      if (accepted(top.my_node[i])) continue;  // the summary will do
      NodeRec h;
      h.kind = kHeader;
      h.owner = static_cast<std::int32_t>(top.my_off + i);
      out.push_back(h);
      emit(emit, top.my_node[i], true);
    }
    ex.count[static_cast<std::size_t>(q)] = out.size() - before;
  }
  return ex;
}

template Export export_nodes<gravity::GeometricOpening>(const gravity::GeometricOpening&,
                                                        const ExportTest&, const Tree&,
                                                        const TopTree&, const std::vector<Request>&,
                                                        int);
template Export export_nodes<gravity::RelativeOpening>(const gravity::RelativeOpening&,
                                                       const ExportTest&, const Tree&,
                                                       const TopTree&, const std::vector<Request>&,
                                                       int);

// 7. The exchange: nodes, then the particles of the leaves among them (both
// by source rank, then in emission order).
Import exchange_export(const Communicator& comm, const ParticleStore<3>& store, const Export& ex,
                       std::size_t ncells) {
  Import imp;
  imp.recs = comm.alltoallv<NodeRec>(ex.nodes, ex.count);
  imp.particles = exchange_values<ParticleRec>(comm, particle_recs(store, ex.pidx), ex.pdest);
  const std::vector<NodeRec>& recs = imp.recs;
  imp.let_at.assign(ncells, SIZE_MAX);
  imp.leaf_off.assign(recs.size(), 0);
  std::size_t off = 0;
  for (std::size_t k = 0; k < recs.size(); ++k) {
    if (recs[k].kind == kHeader) imp.let_at[static_cast<std::size_t>(recs[k].owner)] = k + 1;
    if (recs[k].kind == kLeaf) {
      imp.leaf_off[k] = off;
      off += recs[k].count;
    }
  }
  if (off != imp.particles.size()) throw RuntimeFailure("let_gravity: imported particles lost");
  return imp;
}

}  // namespace virial::parallel::let_detail
