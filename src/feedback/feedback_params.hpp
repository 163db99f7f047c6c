#pragma once
//! [feedback]: the energy of the supernovae of star particles, returned to
//! the gas around them (docs/physics.md §29), with its rows
//! (core/param_rows.hpp).
#include <span>
#include <string>
#include <string_view>

#include "core/param_rows.hpp"

namespace virial::feedback {

struct FeedbackParams {
  static constexpr std::string_view section = "feedback";
  bool enabled = false;
  //! The feedback model (feedback_model.hpp: FeedbackModels' names).
  std::string model = "thermal-stochastic";
  // Dalla Vecchia & Schaye (2012), their fiducial choices (EAGLE's too,
  // Schaye et al. 2015).
  double heating_temperature = 3.16228e7;  //!< Delta T [K] of a heated particle: 10^7.5
  double delay_myr = 30;                   //!< a star's age at its supernovae [Myr]
  //! Core-collapse supernovae per solar mass of stars formed: a Chabrier
  //! (2003) IMF over 0.1-100 Msun, progenitors of 6-100 Msun.
  double supernovae_per_solar_mass = 1.736e-2;
  double supernova_energy_erg = 1e51;  //!< energy of one supernova [erg]
  double energy_fraction = 1;          //!< f_th: the fraction of that energy the gas receives
  int n_ngb = 48;                      //!< gas neighbours of a star that may be heated

  //! The rows of [feedback].
  static std::span<const ParamRow<FeedbackParams>> rows();
  //! Checks every key against its row (InputError naming the key).
  void validate() const;
};

}  // namespace virial::feedback
