#pragma once
//! The node arithmetic of the locally essential tree (parallel/let_gravity):
//! the record a node travels in and key-cell geometry with tree::build's
//! arithmetic, so that the assembled tree's values are bitwise the
//! one-process tree's (its moments: tree/moments.hpp, shared with
//! tree::refit). Internal to the LET's files (parallel/let_detail.hpp).
#include <cstdint>
#include <vector>

#include "core/particle_store.hpp"
#include "parallel/domain.hpp"
#include "tree/keys.hpp"
#include "tree/octree.hpp"
#include "tree/walk_groups.hpp"

namespace virial::parallel::let_nodes {

using V = Vec<3>;
using Tree = tree::Octree<3>;
using Quad = Tree::Quad;
constexpr int kBits = tree::kKeyBits<3>;
constexpr int kK = Tree::kChildren;
//! The walk groups' size: the grouping only depends on which nodes hold more.
constexpr std::uint32_t kGroup = tree::kWalkGroupSize;

enum Kind : std::int32_t { kSummary = 0, kPseudo = 1, kInner = 2, kLeaf = 3, kHeader = 4 };

//! One node as sent (plain data: the exchanges copy bytes).
struct NodeRec {
  std::uint64_t first = 0;  //!< summaries: first key of the cell
  std::int32_t level = 0;   //!< summaries: the cell's level
  std::int32_t kind = kSummary;
  std::uint32_t count = 0;  //!< particles below the node
  std::int32_t owner = 0;   //!< summaries: the owning process; headers: the domain cell's index
  double centre[3] = {}, half = 0;
  double lo[3] = {}, hi[3] = {};
  double h_max = 0, mass = 0, com[3] = {}, quad[6] = {};
  double a_min = 0;  //!< summaries: the smallest |acc_grav| inside
};

inline std::uint64_t key_span(int level) {
  return std::uint64_t{1} << ((kBits - level) * 3);
}

inline void put_node(NodeRec& r, const Tree& t, std::int32_t n) {
  for (int d = 0; d < 3; ++d) {
    r.centre[d] = t.centre[n][d];
    r.lo[d] = t.bbox_lo[n][d];
    r.hi[d] = t.bbox_hi[n][d];
    r.com[d] = t.com[n][d];
  }
  for (int k = 0; k < 6; ++k) r.quad[k] = t.quad[n][k];
  r.half = t.half_size[n];
  r.h_max = t.h_max[n];
  r.mass = t.mass[n];
  r.count = t.count(n);
}

//! The moments and geometry of a received node into node n.
inline void get_node(Tree& t, std::int32_t n, const NodeRec& r) {
  for (int d = 0; d < 3; ++d) {
    t.centre[n][d] = r.centre[d];
    t.bbox_lo[n][d] = r.lo[d];
    t.bbox_hi[n][d] = r.hi[d];
    t.com[n][d] = r.com[d];
  }
  for (int k = 0; k < 6; ++k) t.quad[n][k] = r.quad[k];
  t.half_size[n] = r.half;
  t.h_max[n] = r.h_max;
  t.mass[n] = r.mass;
}

//! Centre and half side of a key cell, with tree::build's arithmetic (so
//! that the values are bitwise those of the one-process tree).
inline V cell_centre(const RootCell<3>& root, std::uint64_t first, int level, double& half) {
  half = 0.5 * root.size;
  for (int l = 0; l < level; ++l) half *= 0.5;
  if (level == 0) return root.lo + V::Constant(0.5 * root.size);
  const auto q = tree::morton_decode<3>(first);
  V c;
  for (int a = 0; a < 3; ++a)
    c[a] = root.lo[a] + (static_cast<double>(q[a] >> (kBits - level)) + 0.5) * (2.0 * half);
  return c;
}

inline std::int32_t add_node(Tree& t, int level, const V& c, double half) {
  const auto n = static_cast<std::int32_t>(t.first_child.size());
  t.first_child.push_back(-1);
  t.begin.push_back(0);
  t.end.push_back(0);
  t.depth.push_back(static_cast<std::uint8_t>(level));
  t.centre.push_back(c);
  t.half_size.push_back(half);
  t.bbox_lo.push_back(c);
  t.bbox_hi.push_back(c);
  t.h_max.push_back(0.0);
  t.mass.push_back(0.0);
  t.com.push_back(c);
  t.quad.push_back(Quad::Zero());
  return n;
}

//! A particle of another process as the LET sends it: the fields the walk
//! and the moments read (80 B against the ~321 B of a whole record).
struct ParticleRec {
  double pos[3], acc_grav[3], mass, h;
  std::uint64_t ti_end;
  ParticleType type;
};

//! The records of particles idx[k] of `s` (h = 0 without gas fields).
inline std::vector<ParticleRec> particle_recs(const ParticleStore<3>& s,
                                              const std::vector<std::uint32_t>& idx) {
  const bool gas = s.has_gas_fields() && s.h.size() == s.size();
  const bool acc = s.acc_grav.size() == s.size(), steps = s.ti_end.size() == s.size();
  std::vector<ParticleRec> out(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const std::uint32_t i = idx[k];
    ParticleRec& r = out[k];
    for (int d = 0; d < 3; ++d) {
      r.pos[d] = s.pos[i][d];
      r.acc_grav[d] = acc ? s.acc_grav[i][d] : 0.0;
    }
    r.mass = s.mass[i];
    r.h = gas ? s.h[i] : 0.0;
    r.ti_end = steps ? s.ti_end[i] : 0;
    r.type = s.type[i];
  }
  return out;
}

//! The fields the walk and the moments read, of the particles it may use
//! (copying whole records would cost more than the walk of a bin step).
struct Rows {
  std::vector<V> pos, acc_grav;
  std::vector<double> mass, h;
  std::vector<ParticleType> type;
  std::vector<std::uint64_t> ti_end;
  void add(const ParticleStore<3>& s, bool gas) {
    pos.insert(pos.end(), s.pos.begin(), s.pos.end());
    acc_grav.insert(acc_grav.end(), s.acc_grav.begin(), s.acc_grav.end());
    acc_grav.resize(pos.size(), V::Zero());
    mass.insert(mass.end(), s.mass.begin(), s.mass.end());
    type.insert(type.end(), s.type.begin(), s.type.end());
    ti_end.insert(ti_end.end(), s.ti_end.begin(), s.ti_end.end());
    ti_end.resize(pos.size(), 0);
    if (gas) h.insert(h.end(), s.h.begin(), s.h.end());
    h.resize(gas ? pos.size() : 0, 0.0);
  }
  void add(const std::vector<ParticleRec>& rs, bool gas) {
    for (const ParticleRec& r : rs) {
      pos.emplace_back(r.pos[0], r.pos[1], r.pos[2]);
      acc_grav.emplace_back(r.acc_grav[0], r.acc_grav[1], r.acc_grav[2]);
      mass.push_back(r.mass);
      type.push_back(r.type);
      ti_end.push_back(r.ti_end);
      if (gas) h.push_back(r.h);
    }
  }
};

}  // namespace virial::parallel::let_nodes
