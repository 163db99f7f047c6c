#pragma once
//! Metal-line cooling of gas in collisional ionisation equilibrium,
//! Lambda_Z / n_H^2 [erg cm^3 s^-1] (docs/physics.md §26.4).
//!
//! This build ships no metal cooling table: a published
//! collisional-ionisation-equilibrium table (Sutherland & Dopita 1993,
//! solar minus zero-metal net cooling, scaled with Z / Z_sun) has not been
//! added to data/cooling/. Metal-free gas (metallicity 0) is exact; any
//! metallicity > 0 is refused (InputError); `kMetalLineCoolingAvailable`
//! lets a parameter check refuse `[cooling] metallicity > 0` and ICs with a
//! nonzero `Metallicity` before a run starts.
namespace virial::cooling {

//! False while no metal cooling table is compiled in.
inline constexpr bool kMetalLineCoolingAvailable = false;

//! Lambda_Z / n_H^2 at temperature T [K] and absolute metallicity Z (metal
//! mass fraction): 0 for Z = 0. Throws InputError for Z > 0 (no table) and
//! for Z < 0 or not finite.
double metal_line_cooling_rate(double T, double metallicity);

}  // namespace virial::cooling
