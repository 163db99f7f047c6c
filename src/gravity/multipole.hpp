#pragma once
//! Pure interaction kernels of the gravity tree walk: the Newtonian monopole +
//! quadrupole field of a node and the GADGET-2 softened pair (Springel 2005,
//! MNRAS 364, 1105, eqs. 4 and 19; PHYSICS.md "Gravity"). All return values
//! are per unit G: the caller multiplies by G.
//!
//! Quadrupole: with raw second moments S_ab = sum m (x - com)_a (x - com)_b
//! (the tree's `quad`, order xx, xy, yy, xz, yz, zz) and r = x - com,
//!   phi = -M / r - (3 r.S.r / r^2 - tr S) / (2 r^3),
//!   a   = -M r / r^3 + 3 S.r / r^5 + (3 tr S / (2 r^5) - 15 r.S.r / (2 r^7)) r,
//! i.e. the traceless moment Q = 3 S - tr(S) I expanded to second order.
#include <cmath>
#include <type_traits>

#include "gravity/softening.hpp"

namespace virial::gravity {

//! Adds the Newtonian field of a node (mass m [M], moments q0..q5 = S_xx, S_xy,
//! S_yy, S_xz, S_yz, S_zz [M L^2]) at offset (dx, dy, dz) = x - com [L] to
//! (ax, ay, az) [M/L^2] and phi [M/L]; quadrupole terms only when Quad.
//! T = double, or float for the walk's single-precision far field.
template <bool Quad, class T = double>
inline void node_field(std::type_identity_t<T> dx, std::type_identity_t<T> dy,
                       std::type_identity_t<T> dz, std::type_identity_t<T> m,
                       std::type_identity_t<T> q0, std::type_identity_t<T> q1,
                       std::type_identity_t<T> q2, std::type_identity_t<T> q3,
                       std::type_identity_t<T> q4, std::type_identity_t<T> q5, T& ax, T& ay, T& az,
                       T& phi) {
  const T r2 = dx * dx + dy * dy + dz * dz;
  const T rinv = T(1) / std::sqrt(r2);
  const T rinv2 = rinv * rinv;
  const T rinv3 = rinv * rinv2;
  T fr = -m * rinv3;  // coefficient of r in a
  T p = -m * rinv;
  if constexpr (Quad) {
    const T sx = q0 * dx + q1 * dy + q3 * dz;
    const T sy = q1 * dx + q2 * dy + q4 * dz;
    const T sz = q3 * dx + q4 * dy + q5 * dz;
    const T rsr = dx * sx + dy * sy + dz * sz;
    const T tr = q0 + q2 + q5;
    const T rinv5 = rinv3 * rinv2;
    p -= T(1.5) * rsr * rinv5 - T(0.5) * tr * rinv3;
    fr += (T(1.5) * tr - T(7.5) * rsr * rinv2) * rinv5;
    ax += T(3) * sx * rinv5;
    ay += T(3) * sy * rinv5;
    az += T(3) * sz * rinv5;
  }
  ax += fr * dx;
  ay += fr * dy;
  az += fr * dz;
  phi += p;
}

//! Adds the Newtonian field of a point mass m [M] at offset (dx, dy, dz) = x - x_j
//! (r > 0) to (ax, ay, az) and phi. T = double or float.
template <class T = double>
inline void point_field(std::type_identity_t<T> dx, std::type_identity_t<T> dy,
                        std::type_identity_t<T> dz, std::type_identity_t<T> m, T& ax, T& ay, T& az,
                        T& phi) {
  const T r2 = dx * dx + dy * dy + dz * dz;
  const T rinv = T(1) / std::sqrt(r2);
  const T mr3 = m * rinv * rinv * rinv;
  ax -= mr3 * dx;
  ay -= mr3 * dy;
  az -= mr3 * dz;
  phi -= m * rinv;
}

//! Adds the spline-softened field of a point mass m [M] at offset (dx, dy, dz)
//! to (ax, ay, az) and phi; h_s2 = h_s^2, hinv = 1 / h_s. With h_s = 0 a zero
//! offset is skipped (no finite answer).
inline void softened_point_field(double dx, double dy, double dz, double m, double h_s2,
                                 double hinv, double& ax, double& ay, double& az, double& phi) {
  const double r2 = dx * dx + dy * dy + dz * dz;
  if (r2 == 0.0 && h_s2 == 0.0) return;
  double g, w;
  softened_pair(r2, h_s2, hinv, g, w);
  ax -= m * g * dx;
  ay -= m * g * dy;
  az -= m * g * dz;
  phi += m * w;
}

}  // namespace virial::gravity
