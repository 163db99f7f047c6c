#pragma once
//! Distances to nearest neighbours, for particles without smoothing lengths
//! (the stars of `virial render --quantity stellar-mass`).
#include <vector>

#include "core/box.hpp"
#include "core/vec.hpp"

namespace virial::render {

//! For each point of `pos`, the distance to its k-th nearest point counting
//! itself: the radius of the smallest sphere around it that holds k points
//! (1 <= k <= pos.size(); k = 1 gives 0). Periodic boxes: minimum-image
//! distances, every point counted once (positions inside [0, L)). A k-d tree
//! (median splits along the widest side, leaves of up to 8 points) queried
//! with a bounded max-heap per point, O(N log N); OpenMP over points, the
//! result independent of the thread count.
std::vector<double> kth_nearest_distance(const std::vector<Vec<3>>& pos, const Box<3>& box, int k);

}  // namespace virial::render
