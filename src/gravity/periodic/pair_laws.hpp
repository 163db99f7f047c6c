#pragma once
//! Pair laws the gravity tree walk is instantiated with (one type per
//! boundary treatment, resolved at compile time; docs/physics.md "Periodic
//! gravity"):
//!  - OpenLaw: open boundaries, Newtonian pairs;
//!  - EwaldLaw: periodic cube, every pair and node at its nearest image,
//!    Newtonian, plus the tabulated Ewald correction per interaction
//!    (GADGET-2's non-TreePM periodic mode; Hernquist, Bouchet & Suto 1991);
//!  - ShortRangeLaw: periodic cube, nearest image, each pair's force times
//!    f(r) and potential times erfc(r / 2 r_s) (short_range.hpp), zero beyond
//!    r_cut; nodes beyond r_cut are not opened (Springel 2005, MNRAS 364,
//!    1105, sec. 3); with the geometric criterion, nodes within it larger
//!    than kMaxNodeOverSplit r_s are.
//! A law holds lengths in some unit (scaled() converts: the walk's SIMD sums
//! work in units of the root cell) and evaluates in any T (float in the
//! SIMD far field, double elsewhere): wrap() maps an offset to its nearest
//! image, factors() gives the force and potential multipliers for a squared
//! separation. All are branch-free and inline so that the `#pragma omp simd`
//! loops stay vectorised.
#include <cmath>
#include <type_traits>

#include "gravity/periodic/ewald_table.hpp"
#include "gravity/periodic/short_range.hpp"

namespace virial::gravity {

//! Open boundaries: offsets as they are, Newtonian pairs.
struct OpenLaw {
  static constexpr bool kPeriodic = false, kShortRange = false, kEwald = false;
  //! The same law with lengths multiplied by s.
  OpenLaw scaled(double) const { return *this; }
  //! The law with its constants in type U (for the SIMD loops).
  template <class U>
  OpenLaw as() const {
    return *this;
  }
  //! No-op.
  template <class T>
  [[gnu::always_inline]] void wrap(T&, T&, T&) const {}
  //! Multipliers 1 (the compiler drops them).
  template <class T>
  [[gnu::always_inline]] void factors(T, T& f, T& g) const {
    f = g = T(1);
  }
};

//! Nearest image in a periodic cube of side `box`; constants of type R.
template <class R>
struct MinimumImage {
  R box = 1, inv_box = 1;  //!< side and its inverse
  //! Maps (dx, dy, dz) with components in (-box, box) to the nearest image
  //! (components in [-box/2, box/2]): one conditional shift per axis,
  //! branch-free (std::floor would not vectorise unless -fno-trapping-math).
  template <class T>
  [[gnu::always_inline]] void wrap(T& dx, T& dy, T& dz) const {
    const T b = static_cast<T>(box), h = T(0.5) * b;
    dx += dx > h ? -b : (dx < -h ? b : T(0));
    dy += dy > h ? -b : (dy < -h ? b : T(0));
    dz += dz > h ? -b : (dz < -h ? b : T(0));
  }
};

//! Periodic cube, nearest image, Newtonian, plus the Ewald table correction
//! (the correction in double; the nearest image in R).
template <class R = double>
struct EwaldLawT : MinimumImage<R> {
  static constexpr bool kPeriodic = true, kShortRange = false, kEwald = true;
  const EwaldTable* table = nullptr;  //!< correction table (not owned)
  double real_box = 1.0;              //!< side in code units (correct() works in them)
  //! A law for a cube of side L [L] with `table`.
  static EwaldLawT make(double L, const EwaldTable& table) {
    EwaldLawT w;
    w.box = w.real_box = L;
    w.inv_box = 1.0 / L;
    w.table = &table;
    return w;
  }
  //! The same law with lengths multiplied by s (correct() stays in code units).
  EwaldLawT scaled(double s) const {
    EwaldLawT w = *this;
    w.box = this->box * s;
    w.inv_box = this->inv_box / s;
    return w;
  }
  //! The law with its constants in type U (for the SIMD loops).
  template <class U>
  EwaldLawT<U> as() const {
    EwaldLawT<U> w;
    w.box = static_cast<U>(this->box);
    w.inv_box = static_cast<U>(this->inv_box);
    w.table = table;
    w.real_box = real_box;
    return w;
  }
  //! Multipliers 1.
  template <class T>
  [[gnu::always_inline]] void factors(T, T& f, T& g) const {
    f = g = T(1);
  }
  //! Adds the periodic correction of mass m [M] at nearest-image offset d
  //! [L] per unit G (code units) to (ax, ay, az) and phi.
  void correct(double dx, double dy, double dz, double m, double& ax, double& ay, double& az,
               double& phi) const {
    table->add(dx, dy, dz, m, 1.0, real_box, ax, ay, az, phi);
  }
};

//! Periodic cube, nearest image, TreePM short-range factors, cut at r_cut;
//! constants of type R.
template <class R = double>
struct ShortRangeLawT : MinimumImage<R> {
  static constexpr bool kPeriodic = true, kShortRange = true, kEwald = false;
  R inv_2rs = 1;  //!< 1 / (2 r_s)
  R rcut2 = 1;    //!< r_cut^2
  R open_l2 = 1;  //!< (kMaxNodeOverSplit r_s)^2: larger nodes within r_cut are opened (geometric)
  //! A law for a cube of side L [L], split scale r_s [L] and cut r_cut [L].
  static ShortRangeLawT make(double L, double r_s, double r_cut) {
    ShortRangeLawT w;
    w.box = L;
    w.inv_box = 1.0 / L;
    w.inv_2rs = 0.5 / r_s;
    w.rcut2 = r_cut * r_cut;
    w.open_l2 = kMaxNodeOverSplit * kMaxNodeOverSplit * r_s * r_s;
    return w;
  }
  //! The same law with lengths multiplied by s.
  ShortRangeLawT scaled(double s) const {
    ShortRangeLawT w = *this;
    w.box = this->box * s;
    w.inv_box = this->inv_box / s;
    w.inv_2rs = inv_2rs / s;
    w.rcut2 = rcut2 * s * s;
    w.open_l2 = open_l2 * s * s;
    return w;
  }
  //! The law with its constants in type U (for the SIMD loops: no
  //! conversions or double loads inside them).
  template <class U>
  ShortRangeLawT<U> as() const {
    ShortRangeLawT<U> w;
    w.box = static_cast<U>(this->box);
    w.inv_box = static_cast<U>(this->inv_box);
    w.inv_2rs = static_cast<U>(inv_2rs);
    w.rcut2 = static_cast<U>(rcut2);
    w.open_l2 = static_cast<U>(open_l2);
    return w;
  }
  //! f (force) and g (potential) at squared separation r2; 0 beyond r_cut.
  template <class T>
  [[gnu::always_inline]] void factors(T r2, T& f, T& g) const {
    const T u = std::sqrt(r2) * static_cast<T>(inv_2rs);
    if constexpr (std::is_same_v<T, double>) {
      g = std::erfc(u);
      f = g + 1.1283791670955126 * u * std::exp(-u * u);
    } else {
      short_range_factors_simd<T>(u, f, g);
    }
    const bool in = r2 < static_cast<T>(rcut2);
    f = in ? f : T(0);
    g = in ? g : T(0);
  }
  //! Multipliers of the Newtonian radial derivatives of the short-range
  //! kernel K = erfc(u) / r for a node's quadrupole expansion
  //! (node_field_split): kK of K, k1..k3 of D1 = K'/r, D2 = D1'/r, D3 =
  //! D2'/r. With c = 4/sqrt(pi), e = exp(-u^2): kK = erfc(u), k1 = f, k2 =
  //! f + c u^3 e / 3, k3 = f + c (5 u^3 + 2 u^5) e / 15. Zero beyond r_cut.
  template <class T>
  [[gnu::always_inline]] void node_factors(T r2, T& kK, T& k1, T& k2, T& k3) const {
    const T u = std::sqrt(r2) * static_cast<T>(inv_2rs), u2 = u * u, u3 = u2 * u;
    T e, g;
    if constexpr (std::is_same_v<T, double>) {
      e = std::exp(-u2);
      g = std::erfc(u);
    } else {
      e = exp_nonpositive<T>(-u2);
      T f0;
      short_range_factors_simd<T>(u, f0, g);
    }
    const T ce = T(2.2567583341910251) * e;  // (4 / sqrt(pi)) e^{-u^2}
    const T f = g + T(0.5) * ce * u;
    const bool in = r2 < static_cast<T>(rcut2);
    kK = in ? g : T(0);
    k1 = in ? f : T(0);
    k2 = in ? f + ce * u3 * T(1.0 / 3.0) : T(0);
    k3 = in ? f + ce * u3 * (T(5) + T(2) * u2) * T(1.0 / 15.0) : T(0);
  }
};

//! The laws in code units (double).
using EwaldLaw = EwaldLawT<double>;
using ShortRangeLaw = ShortRangeLawT<double>;

//! The field of a node (mass m, raw second moments q0..q5 = S_xx, S_xy,
//! S_yy, S_xz, S_yz, S_zz about its centre of mass) at offset (dx, dy, dz)
//! for a radial kernel whose derivatives are the Newtonian ones times kK
//! (K = 1/r), k1 (D1 = -1/r^3), k2 (D2 = 3/r^5), k3 (D3 = -15/r^7): the
//! Taylor expansion to second order, phi = -[m K + (tr S D1 + r.S.r D2) / 2],
//! a = m D1 r + (tr S D2 / 2 + r.S.r D3 / 2) r + D2 S.r, added to (ax, ay,
//! az, phi) per unit G. All multipliers 1 give multipole.hpp's node_field.
template <bool Quad, class T>
[[gnu::always_inline]] inline void node_field_split(
    std::type_identity_t<T> dx, std::type_identity_t<T> dy, std::type_identity_t<T> dz,
    std::type_identity_t<T> m, std::type_identity_t<T> q0, std::type_identity_t<T> q1,
    std::type_identity_t<T> q2, std::type_identity_t<T> q3, std::type_identity_t<T> q4,
    std::type_identity_t<T> q5, std::type_identity_t<T> kK, std::type_identity_t<T> k1,
    std::type_identity_t<T> k2, std::type_identity_t<T> k3, T& ax, T& ay, T& az, T& phi) {
  const T r2 = dx * dx + dy * dy + dz * dz;
  const T rinv = T(1) / std::sqrt(r2);
  const T rinv2 = rinv * rinv, rinv3 = rinv * rinv2;
  const T d1 = -k1 * rinv3;
  T p = -m * kK * rinv;
  T fr = m * d1;  // coefficient of r in a
  if constexpr (Quad) {
    const T rinv5 = rinv3 * rinv2;
    const T d2 = T(3) * k2 * rinv5, d3 = T(-15) * k3 * rinv5 * rinv2;
    const T sx = q0 * dx + q1 * dy + q3 * dz;
    const T sy = q1 * dx + q2 * dy + q4 * dz;
    const T sz = q3 * dx + q4 * dy + q5 * dz;
    const T rsr = dx * sx + dy * sy + dz * sz;
    const T tr = q0 + q2 + q5;
    p -= T(0.5) * (tr * d1 + rsr * d2);
    fr += T(0.5) * (tr * d2 + rsr * d3);
    ax += d2 * sx;
    ay += d2 * sy;
    az += d2 * sz;
  }
  ax += fr * dx;
  ay += fr * dy;
  az += fr * dz;
  phi += p;
}

}  // namespace virial::gravity
