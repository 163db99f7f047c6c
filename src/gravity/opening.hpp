#pragma once
//! Tree opening criteria (docs/physics.md §11), as types the gravity walk is
//! compiled for. A node of particle-bbox side l, mass M, at distance d from
//! the target group (its centre of mass to the group's box) is accepted:
//! - geometric (Barnes & Hut 1986, Nature 324, 446): l / d < theta;
//! - relative (Springel 2005, MNRAS 364, 1105, eq. 18): G M l^2 / d^4 <=
//!   alpha |a_old|, with a_old the group's smallest acceleration of the
//!   previous step (so it needs one: the first step uses geometric,
//!   `with_usable_opening`).
#include <string_view>

#include "core/particle_store.hpp"
#include "core/type_list.hpp"
#include "gravity/gravity_params.hpp"

namespace virial::gravity {

struct GeometricOpening {
  static constexpr std::string_view name = "geometric";
  static constexpr bool needs_old_acceleration = false;
  //! theta bounds a node's error relative to its force; with the TreePM
  //! split that fails for nodes larger than r_s, which the short-range walk
  //! then opens (kMaxNodeOverSplit, gravity/periodic/short_range.hpp).
  static constexpr bool opens_nodes_above_split = true;
  double theta2 = 0.25;  //!< theta^2
  static GeometricOpening from(const GravityParams& p) { return {p.theta * p.theta}; }
  //! l2 = l^2, ml2 = M l^2, d2 = d^2, a_min = |a_old| / G of the group.
  bool accept(double l2, double /*ml2*/, double d2, double /*a_min*/) const {
    return l2 < theta2 * d2;
  }
};

struct RelativeOpening {
  static constexpr std::string_view name = "relative";
  static constexpr bool needs_old_acceleration = true;
  //! Bounds the absolute error G M l^2 / d^4, which the TreePM split leaves
  //! Newtonian: no extra opening (short_range.hpp, kMaxNodeOverSplit).
  static constexpr bool opens_nodes_above_split = false;
  double alpha = 0.0025;  //!< GADGET's ErrTolForceAcc
  static RelativeOpening from(const GravityParams& p) { return {p.relative_tolerance}; }
  bool accept(double /*l2*/, double ml2, double d2, double a_min) const {
    return ml2 <= alpha * a_min * d2 * d2;
  }
};

//! Every opening criterion (gravity.opening), default first.
using OpeningCriteria = TypeList<GeometricOpening, RelativeOpening>;

//! Returns walk(opening), or walk(the geometric criterion of `p`) when
//! `opening` needs the previous step's accelerations and `store` has none:
//! the first force computation (`first`), or no acc_grav per particle.
template <class O, class Walk>
auto with_usable_opening(const O& opening, const GravityParams& p, bool first,
                         const ParticleStore<3>& store, Walk&& walk) {
  if constexpr (O::needs_old_acceleration) {
    if (first || store.acc_grav.size() != store.size()) return walk(GeometricOpening::from(p));
  }
  return walk(opening);
}

}  // namespace virial::gravity
