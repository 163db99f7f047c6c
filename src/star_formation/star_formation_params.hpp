#pragma once
//! [star_formation]: turning dense gas into star particles (docs/physics.md
//! §28), with its rows (core/param_rows.hpp).
#include <span>
#include <string>
#include <string_view>

#include "core/param_rows.hpp"

namespace virial::star_formation {

struct StarFormationParams {
  static constexpr std::string_view section = "star_formation";
  bool enabled = false;
  //! The star-formation law (star_formation_model.hpp: StarFormationModels' names).
  std::string model = "springel-hernquist";
  // Springel & Hernquist (2003): their fiducial parameters (GADGET's
  // MaxSfrTimescale, TempSupernova, TempClouds, FactorSN, FactorEVP).
  double t_star_gyr = 2.1;             //!< t_0^*, the star-formation time scale at threshold [Gyr]
  double supernova_temperature = 1e8;  //!< T_SN [K]: u_SN, the supernova energy per unit mass
  double cloud_temperature = 1000;     //!< T_c [K]: u_c of the cold clouds
  double beta = 0.1;                   //!< mass fraction of massive stars (returned at once)
  double evaporation_a0 = 1000;        //!< A_0 of the cloud evaporation A = A_0 (rho/rho_th)^-4/5
  //! n_H [cm^-3] above which gas forms stars; 0: springel-hernquist derives
  //! it (their eq. 23), schmidt takes Stinson et al. (2006)'s 0.1.
  double density_threshold = 0;
  // The Schmidt law (Stinson et al. 2006).
  double efficiency = 0.05;              //!< eps_ff: stars formed per free-fall time (their c_*)
  double temperature_threshold = 15000;  //!< [K]: only gas as cold as this forms stars
  //! Comoving runs: gas forms stars only above this multiple of the mean
  //! baryon density (GADGET's CritOverDensity), so that the dense but
  //! unbound gas of the early universe does not.
  double overdensity_threshold = 57.7;
  //! Star particles per gas particle: each of mass m_gas,0 / generations
  //! (GADGET's GENERATIONS), the last one takes what is left.
  int generations = 2;

  //! The rows of [star_formation].
  static std::span<const ParamRow<StarFormationParams>> rows();
  //! Checks every key against its row (InputError naming the key).
  void validate() const;
};

//! The schmidt law's density threshold where density_threshold = 0 (Stinson et al. 2006) [cm^-3].
inline constexpr double kSchmidtDefaultThreshold = 0.1;

}  // namespace virial::star_formation
