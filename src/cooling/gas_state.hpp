#pragma once
//! What a cooling function says of a gas element besides its rate: the
//! snapshot fields Temperature, ElectronAbundance, NeutralHydrogenAbundance.

namespace virial::cooling {

struct GasState {
  double temperature = 0;         //!< [K]
  double mu = 0;                  //!< mean mass per free particle [m_p]
  double electron_abundance = 0;  //!< n_e / n_H
  double neutral_hydrogen = 0;    //!< n_HI / n_H
};

}  // namespace virial::cooling
