#pragma once
//! The stars (PartType4) of a snapshot as SPH particles for `virial render
//! --quantity stellar-mass`: positions and masses from the file, smoothing
//! lengths from the stars' own neighbours.
#include <string>

#include "render/gas_input.hpp"

namespace virial::render {

//! The --quantity name of the projected stellar mass.
inline constexpr const char* kStellarMass = "stellar-mass";

//! Stars per smoothing sphere: each star's support radius is the distance to
//! its kStarNeighbours-th nearest star counting itself (Py-SPHViewer's and
//! yt's 32 neighbours for particles without smoothing lengths; docs/render.md).
inline constexpr int kStarNeighbours = 32;

//! The stars of the HDF5 snapshot `path` (one file or every piece of a set,
//! in file order): PartType4 Coordinates (wrapped into a periodic box) and
//! Masses (or /Header/MassTable[4]), h = kth_nearest_distance over all of
//! them with k = min(kStarNeighbours, N), rho empty; the header, /Units and
//! the run's kernel (`kernel` non-empty overrides it) as read_gas.
//! Throws InputError naming the file and the fix for a file that is not 3D or
//! not HDF5, has no PartType4 or a single star, non-finite positions,
//! non-positive masses, or more than k - 1 stars at one position (h = 0).
GasInput read_stars(const std::string& path, const std::string& kernel);

}  // namespace virial::render
