#pragma once
//! SPH density and smoothing length (docs/physics.md §3 Density and grad-h;
//! Springel 2005 eqs. 5, 6, 8; Springel & Hernquist 2002, MNRAS 333, 649;
//! Price 2012 for D dimensions):
//! rho_i = sum_j m_j W(r_ij, h_i), with h_i solving c_D h_i^D rho_i = N_ngb m_i
//! by Newton-Raphson with a bisection bracket, and the grad-h factor
//! f_i = [1 + h_i / (D rho_i) d rho_i / d h_i]^(-1). Velocity divergence and
//! curl use the grad-h-consistent estimate div v_i = -(f_i / rho_i) sum_j m_j
//! v_ij . grad_i W(r_ij, h_i) (curl likewise with the cross product).
//!
//! Limits (documented in docs/notes/sph.md):
//! - Cap: when all the gas in reach cannot provide N_ngb (isolated particle,
//!   tiny system), h = h_cap: half the smallest periodic side, or twice the
//!   open root cell (everything in reach); if the open root has zero size
//!   (one particle, or all at one point), the previous h (or 1 if none).
//!   A capped h does not follow rho: its f is 1 (the fixed-h equations,
//!   which conserve energy; sph/density_pass.hpp).
//! - Floor: when coincident particles alone exceed N_ngb, F(h) is constant
//!   below the nearest particle at a different position, so h is set to that
//!   distance (or to the search radius if none lies within it).
//! - f is computed from a bracket clamped below at 0.1 (f <= 10), so it stays
//!   finite when only coincident particles lie inside h.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "core/vec.hpp"
#include "sph/comoving_viscosity.hpp"
#include "sph/cullen_dehnen.hpp"
#include "sph/hydro_params.hpp"
#include "sph/kernels.hpp"
#include "tree/octree.hpp"

namespace virial::sph {

//! Summary of one density pass.
struct DensityStats {
  std::size_t n_gas = 0;             //!< gas particles processed
  int max_iterations = 0;            //!< most h-iteration steps any particle needed
  double mean_iterations = 0.0;      //!< mean h-iteration steps
  double mean_neighbours = 0.0;      //!< mean number of particles within h (self included)
  std::size_t min_neighbours = 0;    //!< fewest particles within h
  std::size_t max_neighbours = 0;    //!< most particles within h
  std::size_t n_capped = 0;          //!< h limited by the cap (too little mass in reach)
  std::size_t n_floored = 0;         //!< h limited by coincident particles
  std::size_t n_recollected = 0;     //!< candidate re-collections (h outgrew the search radius)
  std::size_t n_grad_h_clamped = 0;  //!< grad-h factor limited to f <= 10 (see grad_h_clamped)
};

//! A starting h for a particle without one (h <= 0 in the ICs): the h that
//! holds n_ngb neighbours at the number density of its tree leaf, `count`
//! particles in a cell of side `side`; at most h_cap.
template <int Dim>
double leaf_guess_h(std::uint32_t count, double side, double n_ngb, double h_cap) {
  if (!(side > 0)) return h_cap;
  const double ndens = count / std::pow(side, Dim);
  return std::min(h_cap, std::pow(n_ngb / (kVolumeFactor<Dim> * ndens), 1.0 / Dim));
}

//! A further pass of the same step (the neighbour refresh): its clamps, caps
//! and floors count in the step's warnings; the other figures stay the first
//! pass's.
inline void add_warning_counts(DensityStats& step, const DensityStats& pass) {
  step.n_grad_h_clamped += pass.n_grad_h_clamped;
  step.n_capped += pass.n_capped;
  step.n_floored += pass.n_floored;
}

//! Computes rho, h, grad_h, div_v and curl_v of every gas particle (non-gas
//! particles are ignored), or only of the gas particles with active[i] != 0
//! when `active` is not empty (individual time steps: the others keep their
//! predicted h and rho and serve as neighbours), starting from store.h (h <= 0:
//! a guess from the leaf size). The tree must be built over `store`;
//! afterwards h has changed, so call tree::update_h_max before a Symmetric
//! neighbour search (forces). Throws RuntimeFailure naming the particle if the
//! iteration fails. params.n_ngb must be resolved (> 0: HydroParams::neighbours).
//! A non-empty `neighbours` (one entry per particle, zeroed by the caller)
//! gets 1 for every gas particle within the final h of some target: the
//! particles whose density the targets' force pass reads most (individual
//! time steps refresh the inactive ones among them; docs/physics.md §18).
//! `comoving`: the Hubble flow that the viscosity switch's limiter adds to
//! div v (sph/comoving_viscosity.hpp; div_v itself stays that of store.vel).
//! Instantiated for every kernel (sph/density_pass.hpp).
template <Kernel K>
DensityStats compute_density(ParticleStore<K::dim>& store, const tree::Octree<K::dim>& tree,
                             const Box<K::dim>& box, const HydroParams& params,
                             std::span<const std::uint8_t> active = {},
                             std::span<std::uint8_t> neighbours = {},
                             const ComovingViscosity& comoving = {});

// --- per-particle kernels (pure: spans and scalars in) ---

//! Kernel sums of one particle at trial h over its candidate list.
struct DensitySums {
  double rho = 0.0;      //!< sum_j m_j W(r_j, h) [M/L^Dim]
  double drho_dh = 0.0;  //!< sum_j m_j dW/dh(r_j, h) [M/L^(Dim+1)]
  int n_within = 0;      //!< candidates with r < h (self included)
  int n_distinct = 0;    //!< of those, with r > 0
};

//! Grad-h factor f = [1 + h / (D rho) d rho / d h]^(-1), bracket clamped at >= 0.1.
inline double grad_h_factor(double h, double rho, double drho_dh, int dim) {
  const double bracket = 1.0 + h * drho_dh / (dim * rho);
  return 1.0 / std::max(bracket, 0.1);
}

//! True when grad_h_factor is limited by its clamp (the bracket is below 0.1):
//! h is then set by (nearly) coincident particles and f is not the exact
//! correction; the run reports how many particles this touches.
inline bool grad_h_clamped(double h, double rho, double drho_dh, int dim) {
  return 1.0 + h * drho_dh / (dim * rho) < 0.1;
}

//! State of the h iteration of one particle: the bracket [lo, hi] of the root of
//! the monotone F(h) = c_D h^D rho(h) - N_ngb m.
struct HBracket {
  double lo = 0.0;                                      //!< F(lo) < 0 (0: none yet) [L]
  double hi = std::numeric_limits<double>::infinity();  //!< F(hi) > 0 (inf: none yet) [L]
};

//! One step of the h iteration: updates the bracket with F(h) and returns the
//! next h (Newton if it stays inside the bracket, else a neighbour-count
//! rescaling while the bracket is open, else bisection), never above h_cap.
inline double next_h(double h, double F, double dF, double n_ratio, int dim, HBracket& b,
                     double h_cap) {
  if (F < 0)
    b.lo = h;
  else
    b.hi = h;
  double hn = h - F / dF;
  const bool newton_ok = dF > 0 && std::isfinite(hn) && hn > b.lo && hn < b.hi;
  if (!newton_ok) {
    if (b.lo > 0 && std::isfinite(b.hi))
      hn = 0.5 * (b.lo + b.hi);
    else
      hn = h * std::pow(n_ratio, 1.0 / dim);  // N_ngb / N(h): > 1 when F < 0
    if (!(hn > b.lo && hn < b.hi)) hn = std::isfinite(b.hi) ? 0.5 * (b.lo + b.hi) : 2.0 * h;
  }
  return std::min(hn, h_cap);
}

//! Velocity divergence and curl sums of one particle: sum_j m_j dv_j . grad W and
//! sum_j m_j dv_j x grad W (padded to 3D), grad W = dW/dr(r_j, h) dx_j / r_j.
struct VelocitySums {
  double div = 0.0;          //!< sum m dv . gradW [M/(L^Dim T)]
  Vec3 curl = Vec3::Zero();  //!< sum m dv x gradW [M/(L^Dim T)]
};

//! The sums of CD10's shear limiter (sph/cullen_dehnen.hpp) of one particle:
//! the velocity gradient sum_j m_j dv_j (x) grad W (grad W = dW/dr dx_j / r_j,
//! the estimate of div v and curl v) and sum_j sign(s_j) m_j w(q_j), q = r / h,
//! with s_j the neighbour's div v at its last viscosity update (self included).
template <int Dim>
struct ShearSums {
  //! sum_j m_j dv_j[a] grad W[b] at [a * Dim + b] (sph/neighbour_sums.hpp
  //! sums it in lanes).
  std::array<double, Dim * Dim> grad{};
  double sign_w = 0.0;  //!< sum sign(s_j) m_j w(q_j) (times w_norm: rho_i R_i)

  //! The gradient sum as a matrix, (a, b) = grad[a * Dim + b].
  Eigen::Matrix<double, Dim, Dim> grad_matrix() const {
    Eigen::Matrix<double, Dim, Dim> g;
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) g(a, b) = grad[a * Dim + b];
    return g;
  }
};

//! div v and curl v sums from the gradient sum: sum m dv . grad W is its
//! trace, sum m dv x grad W (dv x dx, padded to 3D) its antisymmetric part.
template <int Dim>
VelocitySums velocity_sums_from_gradient(const ShearSums<Dim>& s) {
  auto g = [&](int a, int b) { return s.grad[a * Dim + b]; };
  VelocitySums v;
  for (int a = 0; a < Dim; ++a) v.div += g(a, a);
  if constexpr (Dim == 2) v.curl.z() = g(0, 1) - g(1, 0);
  if constexpr (Dim == 3) v.curl = Vec3(g(1, 2) - g(2, 1), g(2, 0) - g(0, 2), g(0, 1) - g(1, 0));
  return v;
}

//! tr(S S^T) of the traceless symmetric part S of the velocity gradient V [1/T^2].
template <int Dim>
double traceless_shear2(const Eigen::Matrix<double, Dim, Dim>& V) {
  const Eigen::Matrix<double, Dim, Dim> S =
      0.5 * (V + V.transpose()) - (V.trace() / Dim) * Eigen::Matrix<double, Dim, Dim>::Identity();
  return S.squaredNorm();
}

}  // namespace virial::sph
