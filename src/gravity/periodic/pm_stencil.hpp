#pragma once
//! The mass assignment windows of the PM mesh (Hockney & Eastwood 1988,
//! ch. 5): shared by the assignment, the interpolation and the routing of
//! particles to the slabs that their windows touch (internal to the mesh).
#include <cmath>

#include "gravity/periodic/pm_mesh.hpp"

namespace virial::gravity::pm_detail {

//! Stencil of the window at mesh coordinate u (mesh points at integer u):
//! returns the first mesh point and sets w[0..width) (width 2 for CIC, 3 for TSC).
inline int stencil(MassAssignment a, double u, double w[3]) {
  if (a == MassAssignment::Cic) {
    const double f = std::floor(u);
    const double d = u - f;
    w[0] = 1.0 - d;
    w[1] = d;
    w[2] = 0.0;
    return static_cast<int>(f);
  }
  const double c = std::floor(u + 0.5);
  const double d = u - c;  // in [-1/2, 1/2)
  w[0] = 0.5 * (0.5 - d) * (0.5 - d);
  w[1] = 0.75 - d * d;
  w[2] = 0.5 * (0.5 + d) * (0.5 + d);
  return static_cast<int>(c) - 1;
}

inline int width(MassAssignment a) {
  return a == MassAssignment::Cic ? 2 : 3;
}

//! Coordinate x wrapped into [0, box).
inline double wrap_coordinate(double x, double box) {
  double w = x - box * std::floor(x / box);
  if (w >= box) w = 0.0;
  return w;
}

}  // namespace virial::gravity::pm_detail
