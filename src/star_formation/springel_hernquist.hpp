#pragma once
//! The effective multiphase model of Springel & Hernquist (2003, MNRAS 339,
//! 289; docs/physics.md §28.1), `star_formation.model = "springel-hernquist"`.
//! Above the threshold density rho_th, gas is hot ambient gas (u_h) in
//! pressure equilibrium with cold clouds (u_c) that hold the fraction x of
//! its mass; clouds form stars on t_* = t_0^* (rho / rho_th)^-1/2, of which
//! the fraction beta explodes at once, heats the hot phase by u_SN per unit
//! mass and evaporates clouds with efficiency A = A_0 (rho / rho_th)^-4/5.
//! Self-regulation fixes (their sec. 3)
//!   u_h = u_SN / (1 + A) + u_c,
//!   y   = t_* Lambda_net(rho, u_h) / (rho [beta u_SN - (1 - beta) u_c]),
//!   x   = 1 + 1 / (2 y) - sqrt(1 / y + 1 / (4 y^2)),
//! with Lambda_net / rho = -du/dt the net cooling of the hot phase (at the
//! total density, as GADGET evaluates it); the gas then has the effective
//! specific energy u_eff = (1 - x) u_h + x u_c and pressure
//!   P_eff = (gamma - 1) rho u_eff,
//! and forms stars at rho_dot_* = (1 - beta) x rho / t_*.
//! The threshold is where x reaches the cloud fraction x_th of gas at 10^4 K
//! (their eq. 23):
//!   rho_th = x_th / (1 - x_th)^2 [beta u_SN - (1 - beta) u_c] / (t_0^* Lambda_0),
//!   x_th   = 1 + (A_0 + 1) (u_c - u_4) / u_SN,
//! Lambda_0 = Lambda_net(rho, u_h(rho_th)) / rho^2 of gas without a UV
//! background (collisional equilibrium, where Lambda / rho^2 does not depend
//! on rho). u_SN, u_4 are energies of fully ionised gas at T_SN and 10^4 K,
//! u_c of neutral gas at T_c (GADGET's choice).
#include <string_view>

#include "star_formation/star_formation_params.hpp"
#include "star_formation/star_forming_gas.hpp"

namespace virial::star_formation {

class SpringelHernquist {
 public:
  static constexpr std::string_view name = "springel-hernquist";
  static constexpr bool needs_primordial_cooling = true;
  //! The effective model returns the supernova energy of its massive stars
  //! at once (beta u_SN per unit mass formed, SH03 eq. 6).
  static constexpr bool holds_supernova_energy = true;

  //! The model of `p` for gas of adiabatic index gamma; `no_uv` gives the
  //! cooling of gas without a UV background, from which rho_th follows when
  //! p.density_threshold = 0.
  SpringelHernquist(const StarFormationParams& p, double gamma, const GasRates& no_uv);

  //! The physical threshold density rho_th [g/cm^3].
  double threshold_density() const { return rho_th_; }
  //! Gas denser than rho_th is multiphase.
  bool multiphase_at(double rho) const { return rho >= rho_th_; }
  //! The specific energies [erg/g] of the supernovae, the clouds and gas at 10^4 K.
  double u_sn() const { return u_sn_; }
  double u_c() const { return u_c_; }
  double u_4() const { return u_4_; }
  //! The hot phase's specific energy at density rho >= rho_th [erg/g].
  double hot_energy(double rho) const;
  //! The cloud fraction x of gas at rho >= rho_th whose hot phase cools by
  //! `cooling` = Lambda_net / rho [erg g^-1 s^-1] (0 when it does not cool).
  double cold_fraction(double rho, double cooling) const;
  //! P_eff(rho) [erg/cm^3] with the net heating of `rates` (0 below rho_th).
  double effective_pressure(double rho, const GasRates& rates) const;
  //! The verdict on gas at rho and u (cgs).
  StarFormingGas evaluate(double rho, double u, const GasRates& rates) const;

 private:
  double gamma_, beta_, a0_, t0_;
  double u_sn_, u_c_, u_4_;
  double rho_th_ = 0;
};

}  // namespace virial::star_formation
