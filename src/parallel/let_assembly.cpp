//! The requester's side of the locally essential tree (parallel/let_detail.hpp):
//! the tree walked here, from the top tree, this process's subtrees, the
//! imported nodes and pseudo nodes for what is accepted whole.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/errors.hpp"
#include "parallel/let_detail.hpp"
#include "tree/moments.hpp"

namespace virial::parallel::let_detail {
namespace {

// 8. The tree walked here: the top tree, this process's subtrees, the
// imported nodes, and pseudo nodes for what is accepted whole. Particles:
// rows of S = [local | small cells | imported | pseudo fill], picked in
// curve order. A pseudo node gets min(count, 65) massive stand-ins at its
// centre of mass, so that its count is the true one up to the group size
// and tree::walk_groups groups as on one process (a node is never opened:
// the exporter's test was conservative).
class Assembly {
 public:
  Assembly(const RootCell<3>& root, const ParticleStore<3>& store, const Tree& tree,
           std::uint32_t ls, int me, const TopTree& top, const Import& imp)
      : root_(root),
        tree_(tree),
        ls_(ls),
        me_(me),
        top_(top),
        imp_(imp),
        gas_(store.has_gas_fields() && store.h.size() == store.size()),
        base_g_(store.size()),
        base_i_(store.size() + top.gathered.size()),
        base_d_(store.size() + top.gathered.size() + imp.particles.size()) {
    ct_.root_lo = root.lo;
    ct_.root_size = root.size;
    pick_.reserve(base_d_);
    S_.add(store, gas_);
    S_.add(top.gathered, gas_);
    S_.add(imp.particles, gas_);
  }

  Assembled run() {
    {
      double half = 0;
      const V c = cell_centre(root_, 0, 0, half);
      add_node(ct_, 0, c, half);
      from_top(0, 0);
    }
    S_.pos.insert(S_.pos.end(), dummy_pos_.begin(), dummy_pos_.end());
    S_.mass.insert(S_.mass.end(), dummy_mass_.begin(), dummy_mass_.end());
    S_.acc_grav.resize(S_.pos.size(), V::Zero());
    S_.ti_end.resize(S_.pos.size(), 0);
    S_.type.resize(S_.pos.size(), ParticleType::Collisionless);
    // The walk's store: only the fields tree_gravity reads.
    Assembled a;
    ParticleStore<3>& cs = a.store;
    cs.pos.resize(pick_.size());
    cs.mass.resize(pick_.size());
    cs.acc_grav.resize(pick_.size());
    cs.potential.assign(pick_.size(), 0.0);
    cs.force_cost.assign(pick_.size(), 0.0);  // the walk adds its interactions (work weights)
    for (std::size_t k = 0; k < pick_.size(); ++k) {
      cs.pos[k] = S_.pos[pick_[k]];
      cs.mass[k] = S_.mass[pick_[k]];
      cs.acc_grav[k] = S_.acc_grav[pick_[k]];
    }
    ct_.keys.assign(cs.size(), 0);
    if (ct_.count(0) != cs.size())
      throw RuntimeFailure("let_gravity: the assembled tree is inconsistent");
    a.tree = std::move(ct_);
    a.pick = std::move(pick_);
    a.ti_end = std::move(S_.ti_end);
    a.stand_ins = base_d_;
    return a;
  }

 private:
  //! The particles of domain cell g: this process's from the store, the
  //! others' from the gathered small cells.
  void append_cell(std::size_t g) {
    if (top_.all[g].owner == me_) {
      const std::size_t i = g - top_.my_off;
      for (std::uint32_t j = top_.my_b[i]; j < top_.my_e[i]; ++j) pick_.push_back(j);
    } else {
      for (std::uint32_t j = 0; j < top_.all[g].count; ++j)
        pick_.push_back(static_cast<std::uint32_t>(base_g_ + top_.gathered_off[g] + j));
    }
  }

  void pseudo(std::int32_t n, const NodeRec& r) {
    get_node(ct_, n, r);
    const std::uint32_t m = std::min<std::uint32_t>(r.count, kGroup + 1);
    for (std::uint32_t j = 0; j < m; ++j) {
      pick_.push_back(static_cast<std::uint32_t>(base_d_ + dummy_pos_.size()));
      dummy_pos_.emplace_back(r.com[0], r.com[1], r.com[2]);
      dummy_mass_.push_back(r.mass / m);
    }
  }

  std::int32_t add_children(std::int32_t n) {
    const auto c0 = static_cast<std::int32_t>(ct_.size());
    for (int k = 0; k < kK; ++k) add_node(ct_, ct_.depth[n] + 1, V::Zero(), 0.0);
    ct_.first_child[n] = c0;
    return c0;
  }

  //! Local node m (a subtree of this process's) as node n.
  void copy_local(std::int32_t m, std::int32_t n) {
    NodeRec r;
    put_node(r, tree_, m);
    get_node(ct_, n, r);
    ct_.begin[n] = static_cast<std::uint32_t>(pick_.size());
    if (tree_.is_leaf(m)) {
      for (std::uint32_t j = tree_.begin[m]; j < tree_.end[m]; ++j) pick_.push_back(j);
      if (tree_.count(m) > 0) ct_.leaves.push_back(n);
    } else {
      const std::int32_t c0 = add_children(n);
      for (int k = 0; k < kK; ++k) copy_local(tree_.first_child[m] + k, c0 + k);
    }
    ct_.end[n] = static_cast<std::uint32_t>(pick_.size());
  }

  //! The imported nodes from imp_.recs[at] on (a subtree in emission order)
  //! as node n.
  void from_let(std::size_t& at, std::int32_t n) {
    const NodeRec& r = imp_.recs[at++];
    ct_.begin[n] = static_cast<std::uint32_t>(pick_.size());
    if (r.kind == kPseudo) {
      pseudo(n, r);
      ct_.leaves.push_back(n);
    } else if (r.kind == kLeaf) {
      get_node(ct_, n, r);
      for (std::uint32_t j = 0; j < r.count; ++j)
        pick_.push_back(static_cast<std::uint32_t>(base_i_ + imp_.leaf_off[at - 1] + j));
      if (r.count > 0) ct_.leaves.push_back(n);
    } else if (r.kind == kInner) {
      get_node(ct_, n, r);
      const std::int32_t c0 = add_children(n);
      for (int k = 0; k < kK; ++k) from_let(at, c0 + k);
    } else {
      throw RuntimeFailure("let_gravity: malformed node list");
    }
    ct_.end[n] = static_cast<std::uint32_t>(pick_.size());
  }

  //! Top tree node ti as node n.
  void from_top(int ti, std::int32_t n) {
    const Top& t = top_.tops[static_cast<std::size_t>(ti)];
    auto pick_row = [&](std::uint32_t k) { return pick_[k]; };
    ct_.begin[n] = static_cast<std::uint32_t>(pick_.size());
    if (t.kind == Top::Leaf) {
      for (std::size_t g = t.ca; g < t.cb; ++g) append_cell(g);
      ct_.end[n] = static_cast<std::uint32_t>(pick_.size());
      tree::leaf_moments(ct_, n, S_, pick_row, gas_);
      ct_.leaves.push_back(n);
    } else if (t.kind == Top::Split) {
      const std::int32_t c0 = add_children(n);
      for (int k = 0; k < kK; ++k) {
        const Top& c = top_.tops[static_cast<std::size_t>(t.child[k])];
        double half = 0;
        ct_.centre[c0 + k] = cell_centre(root_, c.first, c.level, half);
        ct_.half_size[c0 + k] = half;
        ct_.bbox_lo[c0 + k] = ct_.bbox_hi[c0 + k] = ct_.com[c0 + k] = ct_.centre[c0 + k];
        from_top(t.child[k], c0 + k);
      }
      ct_.end[n] = static_cast<std::uint32_t>(pick_.size());
      tree::inner_moments(ct_, n);
    } else if (t.kind == Top::Cover) {
      const std::size_t g = t.ca;
      const NodeRec& r = top_.all[g];
      if (r.count == 0) {
        // an empty cell: no particles, moments as tree::build gives them
      } else if (r.count <= ls_) {
        for (std::size_t h = t.ca; h < t.cb; ++h) append_cell(h);
        ct_.end[n] = static_cast<std::uint32_t>(pick_.size());
        tree::leaf_moments(ct_, n, S_, pick_row, gas_);
        ct_.leaves.push_back(n);
      } else if (r.owner == me_) {
        copy_local(top_.my_node[g - top_.my_off], n);
      } else if (imp_.let_at[g] != SIZE_MAX) {
        std::size_t at = imp_.let_at[g];
        from_let(at, n);
      } else {
        pseudo(n, r);
        ct_.leaves.push_back(n);
      }
    }
    ct_.end[n] = static_cast<std::uint32_t>(pick_.size());
  }

  const RootCell<3>& root_;
  const Tree& tree_;
  const std::uint32_t ls_;
  const int me_;
  const TopTree& top_;
  const Import& imp_;
  const bool gas_;
  const std::size_t base_g_, base_i_, base_d_;
  Tree ct_;
  std::vector<std::uint32_t> pick_;
  std::vector<V> dummy_pos_;
  std::vector<double> dummy_mass_;
  Rows S_;
};

}  // namespace

Assembled assemble(const RootCell<3>& root, const ParticleStore<3>& store, const Tree& tree,
                   std::uint32_t ls, int me, const TopTree& top, const Import& imp) {
  return Assembly(root, store, tree, ls, me, top, imp).run();
}

}  // namespace virial::parallel::let_detail
