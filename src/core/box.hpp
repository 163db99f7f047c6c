#pragma once
//! The simulation domain: open, or periodic [0, L_d) in every dimension.
#include <cmath>

#include "core/vec.hpp"

namespace virial {

//! Open boundaries when `periodic` is false; otherwise a periodic box with
//! side lengths `size` (SWIFT allows a non-cubic box; a GADGET file has one
//! BoxSize for all dimensions).
template <int Dim>
struct Box {
  bool periodic = false;
  Vec<Dim> size = Vec<Dim>::Zero();  //!< side lengths [length]; unused when open

  //! An open (non-periodic) domain.
  static Box open() { return Box{}; }
  //! A cubic periodic box of side L.
  static Box cubic(double L) { return Box{true, Vec<Dim>::Constant(L)}; }

  //! Separation a - b, wrapped to the nearest periodic image.
  Vec<Dim> separation(const Vec<Dim>& a, const Vec<Dim>& b) const {
    Vec<Dim> d = a - b;
    if (periodic) {
      for (int k = 0; k < Dim; ++k) {
        const double L = size[k];
        if (d[k] > 0.5 * L) d[k] -= L;
        else if (d[k] < -0.5 * L) d[k] += L;
      }
    }
    return d;
  }

  //! Maps a position back into [0, L) in every periodic dimension.
  Vec<Dim> wrap(Vec<Dim> x) const {
    if (periodic) {
      for (int k = 0; k < Dim; ++k) {
        x[k] -= size[k] * std::floor(x[k] / size[k]);
        if (x[k] >= size[k]) x[k] = 0.0;  // guards x = -tiny, which floors to L
      }
    }
    return x;
  }
};

}  // namespace virial
