#pragma once
//! Ideal smoothed particle magnetohydrodynamics as the hydro force pass
//! evaluates it (docs/physics.md §30; Price 2012, J. Comput. Phys. 231, 759,
//! and Phantom: Price et al. 2018, PASA 35, e031, §2.11): the per-particle
//! and pair terms of the magnetic stress, the Borve, Omang & Trulsen (2001)
//! correction, the induction equation for B, the artificial resistivity and
//! the constrained hyperbolic/parabolic divergence cleaning of Tricco & Price
//! (2012) and Tricco, Price & Bate (2016), evolving psi / c_h.
//!
//! Conventions: x_ab = x_a - x_b, rhat = x_ab / r, g_a = dW/dr(r, h_a) < 0
//! without the grad-h factor f_a (docs/physics.md §3), v_ab = v_a - v_b,
//! w = v_ab . rhat. B and the velocities here have three components in
//! every dimension: in 1D and 2D rhat has none out of the plane, and v_ab
//! carries the velocities out of it (1.5D / 2.5D MHD, docs/physics.md §30.1).
//! The variants are types (docs/architecture.md): NoMagneticField compiles
//! the terms away, IdealMhd evaluates them.
#include <algorithm>
#include <cmath>

#include "core/vec.hpp"
#include "mhd/mhd_params.hpp"

namespace virial::mhd {

//! What a pair term needs of one particle.
struct MagneticState {
  Vec3 b = Vec3::Zero();  //!< B
  double stress = 0;      //!< f / (mu_0 rho^2): B B's share of S / rho^2
  double resist = 0;      //!< f / rho^2
  double clean = 0;       //!< f psi / rho^2 with psi = c_h (psi / c_h)
};

//! The sums over one target's pairs.
struct MagneticSums {
  Vec3 anisotropic = Vec3::Zero();  //!< sum m_b (B B)/rho^2 . grad W terms
  Vec3 induction = Vec3::Zero();    //!< sum m_b g_a [v_ab (B_a . rhat) - B_a w]
  Vec3 resistive = Vec3::Zero();    //!< sum m_b v_sig,B (f g / rho^2)_ab (B_a - B_b)
  Vec3 grad_psi = Vec3::Zero();     //!< sum m_b (clean_a g_a + clean_b g_b) rhat
  double div_b_symmetric = 0;       //!< sum m_b (stress_a g_a B_a + stress_b g_b B_b) . rhat
  double div_b_difference = 0;      //!< sum m_b g_a (B_a - B_b) . rhat
  double heating = 0;               //!< sum m_b v_sig,B (f g / rho^2)_ab |B_a - B_b|^2
};

//! The rates of one target after its pairs.
struct MagneticRates {
  Vec3 acc = Vec3::Zero();    //!< the anisotropic stress and the correction [L/T^2]
  Vec3 db_dt = Vec3::Zero();  //!< dB/dt
  double div_b = 0;           //!< div B, difference form
  double dpsi_dt = 0;         //!< d(psi / c_h)/dt
  double du_dt = 0;           //!< resistive heating [L^2/T^3] (>= 0)
};

//! No magnetic field: the force pass compiles no magnetic term.
struct NoMagneticField {
  static constexpr bool enabled = false;
};

//! Ideal MHD with artificial resistivity and divergence cleaning.
struct IdealMhd {
  static constexpr bool enabled = true;
  double mu0 = 1;             //!< 1 in code units, 4 pi with [units] (B in Gauss)
  double alpha_b = 1;         //!< artificial resistivity
  double cleaning_speed = 1;  //!< c_h / v_fast
  double cleaning_decay = 1;  //!< sigma

  static IdealMhd from(const MhdParams& p, double mu0) {
    return IdealMhd{mu0, p.resistivity, p.cleaning_speed, p.cleaning_decay};
  }

  //! The isotropic fast magnetosonic speed sqrt(c^2 + v_A^2), v_A^2 = B^2 / (mu_0 rho).
  double fast_speed(double c, const Vec3& b, double rho) const {
    return std::sqrt(c * c + b.squaredNorm() / (mu0 * rho));
  }
  //! f B^2 / (2 mu_0 rho^2): the magnetic pressure's share of the isotropic
  //! pressure term f P / rho^2 of the momentum equation.
  double pressure_term(const Vec3& b, double rho, double f) const {
    return f * b.squaredNorm() / (2 * mu0 * rho * rho);
  }
  //! The particle's pair state; c_h = cleaning_speed v_fast.
  MagneticState state(const Vec3& b, double rho, double f, double psi_over_ch,
                      double v_fast) const {
    const double f_rho2 = f / (rho * rho);
    return {b, f_rho2 / mu0, f_rho2, f_rho2 * cleaning_speed * v_fast * psi_over_ch};
  }

  //! Adds the pair (a, b) to a's sums (m_b: b's mass).
  static void add_pair(MagneticSums& s, const MagneticState& a, const MagneticState& b,
                       const Vec3& rhat, const Vec3& dv, double w, double g_a, double g_b,
                       double m_b) {
    const double ba_r = a.b.dot(rhat), bb_r = b.b.dot(rhat);
    const double sa = a.stress * g_a, sb = b.stress * g_b;
    // S^ij = -(P + B^2 / 2 mu_0) delta^ij + B^i B^j / mu_0: the B B part
    // (Price 2012); the isotropic part rides on f P / rho^2.
    s.anisotropic += m_b * (a.b * (ba_r * sa) + b.b * (bb_r * sb));
    s.div_b_symmetric += m_b * (ba_r * sa + bb_r * sb);
    s.induction += m_b * g_a * (dv * ba_r - a.b * w);
    s.div_b_difference += m_b * g_a * (ba_r - bb_r);
    // Resistivity: signal speed |v_ab x rhat| (Price et al. 2018 §2.11).
    const double v_sig_b = (dv - w * rhat).norm();
    const double k = m_b * v_sig_b * (a.resist * g_a + b.resist * g_b);
    const Vec3 db = a.b - b.b;
    s.resistive += k * db;
    s.heating += k * db.squaredNorm();
    s.grad_psi += (m_b * (a.clean * g_a + b.clean * g_b)) * rhat;
  }

  //! The target's rates from its sums; p: its pressure, f: its grad-h
  //! factor, h: its support radius, div_v: its velocity divergence,
  //! psi_over_ch and v_fast as given to state().
  MagneticRates finish(const MagneticSums& s, const MagneticState& a, double rho, double p,
                       double f, double h, double div_v, double psi_over_ch, double v_fast) const {
    MagneticRates r;
    // Borve, Omang & Trulsen (2001): subtract B_a times the symmetric div B
    // where the field dominates (beta < 2), none above beta = 10, linear
    // between (Phantom's transition, Price et al. 2018 §2.11).
    const double b2 = a.b.squaredNorm();
    const double beta = b2 > 0 ? 2 * mu0 * p / b2 : 0;
    const double correction = b2 == 0 ? 0 : beta < 2 ? 1 : beta < 10 ? (10 - beta) / 8 : 0;
    r.acc = s.anisotropic - (correction * s.div_b_symmetric) * a.b;
    const double f_rho = f / rho;
    // dB_a/dt = -(f_a / rho_a) sum m_b [v_ab (B_a . grad_a W_a) - B_a (v_ab . grad_a W_a)]
    // (Price 2012), + resistivity, - grad psi.
    r.db_dt = -f_rho * s.induction + (0.5 * alpha_b * rho) * s.resistive - rho * s.grad_psi;
    r.div_b = -f_rho * s.div_b_difference;
    const double c_h = cleaning_speed * v_fast;
    // Tricco, Price & Bate (2016) for psi / c_h; tau = (h / 2) / (sigma c_h).
    r.dpsi_dt = -c_h * r.div_b - psi_over_ch * (cleaning_decay * c_h / (0.5 * h)) -
                0.5 * psi_over_ch * div_v;
    r.du_dt = -(0.25 * alpha_b / mu0) * s.heating;
    return r;
  }
};

}  // namespace virial::mhd
