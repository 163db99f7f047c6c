#pragma once
//! The astronomical units the gas-physics modules state their parameters in
//! (star formation's Gyr and Msun/yr, feedback's Myr and erg per solar mass).
namespace virial {

//! The Julian year [s], and a megayear and a gigayear of them.
inline constexpr double kSecondsPerYear = 3.15576e7;
inline constexpr double kSecondsPerMyr = 1e6 * kSecondsPerYear;
inline constexpr double kSecondsPerGyr = 1e9 * kSecondsPerYear;
//! The solar mass [g] (IAU 2015 nominal G M_sun over CODATA 2018 G).
inline constexpr double kSolarMass_cgs = 1.98841e33;

}  // namespace virial
