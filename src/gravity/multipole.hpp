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

#include "gravity/softening.hpp"

namespace virial::gravity {

//! Adds the Newtonian field of a node (mass m [M], moments q0..q5 = S_xx, S_xy,
//! S_yy, S_xz, S_yz, S_zz [M L^2]) at offset (dx, dy, dz) = x - com [L] to
//! (ax, ay, az) [M/L^2] and phi [M/L]; quadrupole terms only when Quad.
template <bool Quad>
inline void node_field(double dx, double dy, double dz, double m, double q0, double q1, double q2,
                       double q3, double q4, double q5, double& ax, double& ay, double& az,
                       double& phi) {
  const double r2 = dx * dx + dy * dy + dz * dz;
  const double rinv = 1.0 / std::sqrt(r2);
  const double rinv2 = rinv * rinv;
  const double rinv3 = rinv * rinv2;
  double fr = -m * rinv3;  // coefficient of r in a
  double p = -m * rinv;
  if constexpr (Quad) {
    const double sx = q0 * dx + q1 * dy + q3 * dz;
    const double sy = q1 * dx + q2 * dy + q4 * dz;
    const double sz = q3 * dx + q4 * dy + q5 * dz;
    const double rsr = dx * sx + dy * sy + dz * sz;
    const double tr = q0 + q2 + q5;
    const double rinv5 = rinv3 * rinv2;
    p -= 1.5 * rsr * rinv5 - 0.5 * tr * rinv3;
    fr += (1.5 * tr - 7.5 * rsr * rinv2) * rinv5;
    ax += 3.0 * sx * rinv5;
    ay += 3.0 * sy * rinv5;
    az += 3.0 * sz * rinv5;
  }
  ax += fr * dx;
  ay += fr * dy;
  az += fr * dz;
  phi += p;
}

//! Adds the Newtonian field of a point mass m [M] at offset (dx, dy, dz) = x - x_j
//! (r > 0) to (ax, ay, az) and phi.
inline void point_field(double dx, double dy, double dz, double m, double& ax, double& ay,
                        double& az, double& phi) {
  const double r2 = dx * dx + dy * dy + dz * dz;
  const double rinv = 1.0 / std::sqrt(r2);
  const double mr3 = m * rinv * rinv * rinv;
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
