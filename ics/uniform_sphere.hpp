#pragma once
//! Equal-mass points filling a sphere uniformly: a cubic lattice cut to
//! r < R, or a periodic glass cube of side 2R cut to r < R (as the Evrard
//! generator's --glass). Shared by the collapse problems (turbulent sphere,
//! Boss-Bodenheimer; docs/physics.md §23).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace virial::ics {

//! Points of a uniform sphere of radius R centred on the origin, about n of
//! them (the lattice spacing a = R (4 pi / (3 n))^(1/3); the glass cube holds
//! n 6 / pi). `how` receives a few words on the layout.
std::vector<Vec<3>> uniform_sphere_points(std::size_t n, double radius, bool glass,
                                          std::uint64_t seed, double n_ngb, std::string& how);

}  // namespace virial::ics
