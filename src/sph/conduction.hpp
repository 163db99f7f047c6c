#pragma once
//! Artificial conduction variants (docs/physics.md "Artificial conduction
//! (Price 2008)"; Price 2008, J. Comput. Phys. 227, 10040, sec. 3-4). The
//! pair term of the force loop adds to the thermal energy of particle a
//!   du_a/dt = sum_b m_b alpha_u,ab v_sig,ab^u (u_a - u_b) / rho_ab * Fbar_ab,
//! with Fbar_ab = (dW/dr(r, h_a) + dW/dr(r, h_b)) / 2 <= 0 (heat flows from
//! the hotter to the colder particle), rho_ab = (rho_a + rho_b) / 2 and
//! alpha_u,ab = (alpha_u,a + alpha_u,b) / 2. Everything but (u_a - u_b) is
//! symmetric in a and b bit for bit, so sum_a m_a du_a/dt = 0 to round-off.
//! The signal velocity is the approach or recession speed along the pair,
//!   v_sig,ab^u = |v_ab . r_ab| / |r_ab|
//! (Wadsley, Veeravalli & Couchman 2008, MNRAS 387, 427; Price 2008 sec. 4):
//! gas at rest does not conduct, so hydrostatic self-gravitating gas keeps its
//! entropy profile, where Price's sqrt(|P_a - P_b| / rho_ab) would conduct
//! along the equilibrium pressure gradient.
//! The per-particle alpha_u follows Price 2008's switch
//!   d alpha_u / dt = h |lap u| / sqrt(u) - alpha_u v_sig / (0.1 h),
//! lap u from the pair sum of Brookshaw (1985),
//!   lap u_a = 2 sum_b (m_b / rho_b) (u_a - u_b) dW/dr(r, h_a) / r,
//! integrated over a step with the source held constant (exactly, so the
//! decay is stable for any step) and bounded to [0, alpha_u_max].
#include <algorithm>
#include <cmath>
#include <concepts>
#include <string_view>

#include "core/type_list.hpp"
#include "sph/hydro_params.hpp"

namespace virial::sph {

//! A conduction variant: `enabled` says whether the force pass adds its pair
//! term (the "none" variant compiles it out); `from` reads [hydro].
template <class C>
concept Conduction = requires(const HydroParams& p) {
  { C::name } -> std::convertible_to<std::string_view>;
  { C::enabled } -> std::convertible_to<bool>;
  { C::from(p) } -> std::same_as<C>;
};

//! No conduction: the classic entropy-conserving scheme (Springel & Hernquist 2002).
struct NoConduction {
  static constexpr std::string_view name = "none";
  static constexpr bool enabled = false;
  static NoConduction from(const HydroParams&) { return {}; }
};

//! Price (2008) artificial conduction with a velocity signal speed and a
//! per-particle switch alpha_u in [0, alpha_max].
struct Price08Conduction {
  static constexpr std::string_view name = "price08";
  static constexpr bool enabled = true;
  //! Decay constant of the switch: tau = h / (kDecay v_sig) (Price 2008 sec. 3.2,
  //! after Morris & Monaghan 1997, C = 0.1).
  static constexpr double kDecay = 0.1;
  double alpha_max = 1.0;  //!< upper bound of alpha_u (Price 2008: 1)
  static Price08Conduction from(const HydroParams& p) { return {p.alpha_u_max}; }

  //! The symmetric factor of the pair (a, b): alpha_u,ab v_sig^u Fbar_ab / rho_ab
  //! [L^(Dim+1) / (M T)], from the two switches, w = v_ab . r_ab / r, the two
  //! kernel gradients dW/dr (<= 0) and the two densities. du_a/dt gets
  //! m_b coefficient (u_a - u_b); swapping a and b gives bitwise the same value.
  static double pair_coefficient(double alpha_a, double alpha_b, double w, double dw_a, double dw_b,
                                 double rho_a, double rho_b) {
    const double alpha_ab = 0.5 * (alpha_a + alpha_b);
    const double fbar = 0.5 * (dw_a + dw_b);
    const double rho_ab = 0.5 * (rho_a + rho_b);
    return alpha_ab * std::abs(w) * fbar / rho_ab;
  }

  //! Pair b's share of lap u_a (Brookshaw 1985): 2 (m_b / rho_b) (u_a - u_b) dW/dr(r, h_a) / r.
  static double laplacian_term(double m_b, double rho_b, double du_ab, double dw_a, double r) {
    return 2.0 * m_b / rho_b * du_ab * dw_a / r;
  }

  //! The switch's source h |lap u| / sqrt(u) [1/T] (Price 2008 sec. 3.2); 0 for u <= 0.
  static double source(double h, double lap_u, double u) {
    return u > 0 ? h * std::abs(lap_u) / std::sqrt(u) : 0.0;
  }

  //! alpha_u after a step dt of d alpha/dt = S - alpha / tau with S the
  //! source and tau = h / (kDecay v_sig), S held constant: alpha relaxes
  //! exponentially towards S tau, stable for any dt; bounded to [0, ceiling],
  //! ceiling <= alpha_max (the viscosity limiter of advance_conduction_switch).
  double advance(double alpha, double source_rate, double h, double v_sig, double dt,
                 double ceiling) const {
    const double decay_rate = v_sig > 0 ? kDecay * v_sig / h : 0.0;
    double next;
    if (decay_rate * dt > 1e-12) {
      const double target = source_rate / decay_rate;
      next = target + (alpha - target) * std::exp(-decay_rate * dt);
    } else {
      next = alpha + source_rate * dt;
    }
    return std::clamp(next, 0.0, std::min(ceiling, alpha_max));
  }
};

static_assert(Conduction<NoConduction> && Conduction<Price08Conduction>);

//! Every conduction variant (hydro.conduction), default first.
using Conductions = TypeList<Price08Conduction, NoConduction>;

}  // namespace virial::sph
