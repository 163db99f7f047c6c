#pragma once
//! Direct O(N^2) summation of softened gravity (the reference for the tree;
//! `virial forces --direct`). Softening: GADGET-2 spline, softening.hpp.
#include <span>
#include <vector>

#include "core/particle_store.hpp"
#include "gravity/gravity_params.hpp"

namespace virial::gravity {

//! Sets store.acc_grav [L/T^2] and store.potential [L^2/T^2] of every particle
//! (all types) by summing over all other particles j != i in index order,
//! with G = params.G and Plummer-equivalent softening params.softening. A
//! particle's own term is excluded from both, as GADGET-2 does (it removes the
//! self potential -G m_i / eps after its walk). With zero softening, pairs at
//! zero separation are skipped (they would be infinite). OpenMP over i;
//! results do not depend on the thread count. Gravity is 3D only.
void direct_gravity(ParticleStore<3>& store, const GravityParams& params);

//! The accelerations [L/T^2] direct_gravity would set at the particles
//! `targets` (indices into `store`), the same sums in the same order, for
//! those only: the reference of sampled accuracy measurements on large N
//! (bench_gravity --sampled-accuracy). Throws RuntimeFailure on an index
//! beyond the store.
std::vector<Vec<3>> direct_gravity_at(const ParticleStore<3>& store, const GravityParams& params,
                                      std::span<const std::size_t> targets);

}  // namespace virial::gravity
