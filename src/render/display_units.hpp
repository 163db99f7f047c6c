#pragma once
//! The units a `virial render` picture is shown in: with physical /Units the
//! colour bar in cgs (g cm^-2, g cm^-3, K, or a field's own cgs unit; stellar
//! mass surface densities in Msun pc^-2) and the
//! axes in cm, km, AU, pc, kpc or Mpc chosen by the window's width; in
//! cosmological snapshots physical cgs values on comoving axes in the
//! snapshot's length unit per h (GADGET's convention); code units without
//! /Units.
#include <string>

#include "render/gas_input.hpp"
#include "render/render.hpp"

namespace virial::render {

//! How a picture's numbers are shown.
struct ShownUnits {
  bool physical = false;     //!< the values are converted to cgs
  double value_factor = 1;   //!< shown value = map value x value_factor
  std::string value_unit;    //!< e.g. "g cm^-2"; the code-unit text when not physical
  double length_factor = 1;  //!< shown length = code length x length_factor
  std::string length_unit;   //!< e.g. "AU", "kpc/h, comoving", "code units"
  double length_to_cm = 0;   //!< physical cm per code length (0: code units)
};

//! The units of `pic` rendered from `g`. Column density and density are
//! converted with /Units to cgs, stellar mass surface density to Msun pc^-2
//! (and a^-2 h, a^-3 h^2 in cosmological snapshots,
//! a = header Time, h = HubbleParam); temperatures are in K already
//! (read_gas); another field with the dataset attribute "Conversion factor to
//! physical CGS (including cosmological corrections)" and "L^l M^m t^t" units
//! by that factor; anything else stays in code units.
ShownUnits shown_units(const GasInput& g, const Picture& pic);

//! `pic` with its values and extent multiplied by the factors of `u` and its
//! label in the shown unit.
Picture as_shown(Picture pic, const ShownUnits& u);

//! The axis unit for a window `width_cm` wide: the largest of Mpc, kpc, pc,
//! AU, km, cm of which the window holds at least one; {cm per unit, name}.
std::pair<double, std::string> length_unit_for(double width_cm);

}  // namespace virial::render
