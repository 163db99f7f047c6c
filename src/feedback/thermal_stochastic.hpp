#pragma once
//! Stochastic thermal feedback (Dalla Vecchia & Schaye 2012, MNRAS 426, 140,
//! sec. 2; docs/physics.md §29): the energy E of a star's supernovae goes to
//! its gas neighbours in fixed portions. Each neighbour j is heated by
//! Delta T, the specific energy
//!   Delta u = k_B Delta T / ((gamma - 1) mu m_p)    (mu of ionised gas),
//! with the probability
//!   p = E / (Delta u sum_j m_j)                     (their eq. 8),
//! so that the expected energy is E while each heated particle is hot enough
//! (10^7.5 K) for its cooling time to exceed its sound-crossing time: the
//! energy does work before it is radiated. A star of mass m_* heats on
//! average 1.31 (m_* / m_gas) (Delta T / 10^7.5 K)^-1 particles for the
//! fiducial 1.736e49 erg per solar mass (their "about 1.3"). Where p would
//! exceed 1 every neighbour takes E / sum_j m_j instead (the energy is then
//! exact, the temperature above Delta T).
#include <string_view>

#include "core/primordial_gas.hpp"
#include "feedback/feedback_params.hpp"

namespace virial::feedback {

class ThermalStochastic {
 public:
  static constexpr std::string_view name = "thermal-stochastic";

  //! From the parameters, the adiabatic index of the gas and the code unit
  //! of specific energy [erg/g].
  ThermalStochastic(const FeedbackParams& p, double gamma, double energy_in_erg_per_g)
      : heating_(energy_of_temperature(p.heating_temperature, gamma,
                                       mean_molecular_weight(Ionisation::FullyIonised)) /
                 energy_in_erg_per_g) {}

  //! Delta u [code units]: the specific energy a heated particle gains.
  double heating_energy() const { return heating_; }
  //! The probability that each neighbour is heated when energy E goes to
  //! neighbours of total mass M (code units; capped at 1).
  double probability(double energy, double neighbour_mass) const {
    const double p = energy / (heating_ * neighbour_mass);
    return p < 1 ? p : 1.0;
  }
  //! The specific energy neighbour j receives, given its uniform draw in
  //! [0, 1): Delta u with the probability above, or E / M for all when that
  //! reaches 1.
  double received(double energy, double neighbour_mass, double draw) const {
    const double per_mass = energy / neighbour_mass;
    if (per_mass >= heating_) return per_mass;
    return draw < per_mass / heating_ ? heating_ : 0.0;
  }

 private:
  double heating_;
};

}  // namespace virial::feedback
