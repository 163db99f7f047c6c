#pragma once
//! SPH hydrodynamic accelerations and entropy change (entropy formulation,
//! Springel & Hernquist 2002; Springel 2005 "GADGET-2", eqs. 7-14):
//! Springel 2005 eq. 7 with grad-h factors (docs/physics.md §5),
//!   dv_k/dt = -sum_i m_i [ f_k P_k/rho_k^2 grad_k W(r_ki, h_k)
//!                         + f_i P_i/rho_i^2 grad_k W(r_ki, h_i) + Pi_ki grad_k Wbar_ki ],
//! the GADGET-2 signal-velocity viscosity with the Balsara (1995) switch
//! (Springel 2005 eqs. 9-14; Balsara 1995; docs/physics.md §6):
//!   w = v_ki . x_ki / |x_ki|, Pi_ki = -(alpha/2) (c_k + c_i - 3w) w / rho_ki * (fB_k + fB_i)/2
//!   for w < 0 (else 0), rho_ki = (rho_k + rho_i)/2, fB = |div v| / (|div v| + |curl v| + 1e-4
//!   c/h),
//! and (Springel 2005 eq. 10) dA_k/dt = 1/2 (gamma-1)/rho_k^(gamma-1) sum_i m_i Pi_ki v_ki . grad_k
//! Wbar_ki. Every pair term is one scalar S_ki = S_ik evaluated symmetrically, so the pair forces
//! m_k a_ki = -m_i a_ik cancel to round-off.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "mhd/ideal_mhd.hpp"
#include "sph/comoving_viscosity.hpp"
#include "sph/conduction.hpp"
#include "sph/kernels.hpp"
#include "sph/viscosity.hpp"
#include "tree/octree.hpp"

namespace virial::sph {

//! What the force pass gathers for the time-step limiter of individual time
//! steps (Saitoh & Makino 2009, ApJ 697, L99; wake-up: Durier & Dalla Vecchia
//! 2012, MNRAS 419, 465; docs/physics.md §18), in the pair loop it runs
//! anyway, as SWIFT does: each target's smallest neighbour step (the cap of
//! its next step) and its longest one (whether its next step can need a
//! wake-up pass, sph/wake_up.hpp, once it is chosen).
struct StepLimiterData {
  std::span<const double> step;  //!< length of each particle's current step [T] (0: none yet)
  double factor = 4;             //!< no step longer than factor x a neighbour's
  //! Out, per target: the smallest step of its neighbours [T] (+inf if none).
  std::span<double> min_neighbour_step;
  //! Out, per target: the longest step of its neighbours [T] (0 if none).
  std::span<double> max_neighbour_step;
};

//! The cost of one neighbour pair of the force pass, in gravity walk
//! interactions (store.force_cost's unit, gravity/tree_gravity.hpp): it
//! stands for the pair's share of both SPH passes, the density pass's
//! neighbours within h_i being about the same pairs as the force pass's
//! within max(h_i, h_j). Measured on Evrard 1e5 (one thread, 8 force
//! computations of every particle): density + force passes 3.8 s for
//! 4.2e7 pairs (91 ns a pair: the h iterations, the candidates' filter),
//! the gravity walk 1.5 s for 1.28e9 interactions (1.2 ns: float SIMD),
//! 76 times as much; the same ratio (75) on the loaded machine.
inline constexpr double kPairCost = 75.0;

//! Sets, for every gas particle, acc (overwritten with the hydro acceleration),
//! dentropy_dt (0 unless `evolves_entropy`) and v_sig (max over neighbours, at
//! least the sound speed). Non-gas particles are untouched. Uses store.vel,
//! pressure, rho, h, grad_h, div_v, curl_v, alpha_visc as given (the integrator passes
//! predicted values) and sound_speed[i] from the run's equation of state;
//! neighbours are pairs with r < max(h_i, h_j), so the tree's h_max must be
//! current (tree::update_h_max after compute_density). With a non-empty
//! `active`, only the gas particles with active[i] != 0 get new values (their
//! neighbours are all gas particles, with the predicted state the store
//! holds). With `limiter`, also fills its outputs (pairs as for the force).
//! Adds kPairCost times each target's pairs to store.force_cost (sized to
//! the store, new entries 0): the decomposition's measured work.
//! With an enabled conduction variant C (sph/conduction.hpp; adiabatic gas
//! only), dentropy_dt also carries the conduction of u between the pairs
//! (store.u and store.alpha_cond of both), and every target gets
//! store.alpha_cond_source, the source h |lap u| / sqrt(u) of its switch.
//! With M = mhd::IdealMhd (mhd/ideal_mhd.hpp; store.b_field and store.psi
//! as given, predicted), the acceleration carries the magnetic stress and
//! its correction, the signal speeds the fast magnetosonic speed, dentropy_dt
//! the resistive heating, and every target gets store.db_dt, dpsi_dt and
//! div_b (docs/physics.md §30); in 1D and 2D the pairs' velocities carry
//! store.vel_out and every target gets store.acc_out, the field's
//! acceleration out of the plane.
//! Instantiated for every kernel, viscosity, conduction and field variant.
template <Kernel K, Viscosity V, Conduction C = NoConduction, class M = mhd::NoMagneticField>
void compute_hydro_forces(ParticleStore<K::dim>& store, const tree::Octree<K::dim>& tree,
                          const Box<K::dim>& box, const V& viscosity,
                          std::span<const double> sound_speed, bool evolves_entropy, double gamma,
                          std::span<const std::uint8_t> active = {},
                          const StepLimiterData* limiter = nullptr,
                          const ComovingViscosity& comoving = {}, const C& conduction = {},
                          const M& field = {});

// --- per-particle and pair kernels (pure) ---

//! The per-particle quantities a pair term needs.
struct HydroState {
  double h = 0.0;        //!< support radius [L]
  double rho = 0.0;      //!< density [M/L^Dim]
  double p_term = 0.0;   //!< f P / rho^2 [L^(Dim+2) / (M T^2)]
  double c = 0.0;        //!< sound speed [L/T]
  double visc = 1.0;     //!< the viscosity's per-particle switch (Balsara factor, or alpha_i)
  double hinv = 0.0;     //!< 1 / h [1/L]
  double dw_norm = 0.0;  //!< sigma h^-(Dim+1): dW/dr = dw_norm K::dw_q(r / h)
};

//! The HydroState of a particle for kernel K (fills the derived hinv and dw_norm).
template <Kernel K>
HydroState make_hydro_state(double h, double rho, double p_term, double c, double visc) {
  HydroState s{h, rho, p_term, c, visc};
  s.hinv = 1.0 / h;
  s.dw_norm = K::dw_norm(s.hinv);
  return s;
}

//! The symmetric scalars of one pair at separation r > 0 with w = v_ab . x_ab / r.
struct PairTerms {
  double s = 0.0;      //!< a_a += -m_b s x_ab / r [L^(Dim+1) / (M T^2)]
  double visc = 0.0;   //!< Pi_ab dWbar/dr: dA_a/dt sum += m_b visc w
  double v_sig = 0.0;  //!< signal velocity c_a + c_b - 3 min(w, 0) [L/T]
  double dw_a = 0.0;   //!< dW/dr(r, h_a) [1/L^(Dim+1)] (for the conduction terms)
  double dw_b = 0.0;   //!< dW/dr(r, h_b)
};

//! Pair terms of (a, b) (states from make_hydro_state<K>); swapping a and b
//! gives bitwise the same values.
template <Kernel K, Viscosity V>
[[gnu::always_inline]] inline PairTerms hydro_pair(const HydroState& a, const HydroState& b,
                                                   double r, double w, const V& viscosity) {
  const double ga = a.dw_norm * K::dw_q(r * a.hinv);
  const double gb = b.dw_norm * K::dw_q(r * b.hinv);
  PairTerms t;
  t.dw_a = ga;
  t.dw_b = gb;
  const double csum = a.c + b.c;
  t.v_sig = w < 0 ? csum - 3.0 * w : csum;
  double pi_ab = 0.0;
  if (w < 0) {
    const double rho_ab = 0.5 * (a.rho + b.rho);
    pi_ab = -0.5 * viscosity.alpha * t.v_sig * w / rho_ab * V::pair_switch(a.visc, b.visc);
  }
  t.visc = pi_ab * (0.5 * (ga + gb));
  // The two products pass through min/max so that no FMA can fuse one of them
  // into the sum (-march=native contracts a*b + c): the sum of the rounded
  // products is commutative, so (a, b) and (b, a) agree bitwise.
  const double pa = a.p_term * ga, pb = b.p_term * gb;
  t.s = (std::min(pa, pb) + std::max(pa, pb)) + t.visc;
  return t;
}

}  // namespace virial::sph
