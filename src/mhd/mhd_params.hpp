#pragma once
//! [mhd]: ideal smoothed particle magnetohydrodynamics (docs/physics.md §30),
//! with its rows (core/param_rows.hpp). The defaults are Phantom's (Price et
//! al. 2018, PASA 35, e031, §2.11: alpha_B = 1, psidecayfac = 1,
//! overcleanfac = 1).
#include <span>
#include <string_view>

#include "core/param_rows.hpp"

namespace virial::mhd {

struct MhdParams {
  static constexpr std::string_view section = "mhd";
  bool enabled = false;
  //! alpha_B of the artificial resistivity, whose signal velocity is the
  //! pair's transverse velocity |v_ab x r_ab| / r_ab (Price et al. 2018 §2.11).
  double resistivity = 1.0;
  //! c_h / v_fast: the divergence-cleaning speed over the fast magnetosonic
  //! speed sqrt(c^2 + v_A^2) (Tricco & Price 2012; Phantom's overcleanfac).
  double cleaning_speed = 1.0;
  //! sigma of the parabolic decay 1/tau = sigma c_h / (h/2), h the support
  //! radius (Tricco & Price 2012; Phantom's psidecayfac).
  double cleaning_decay = 1.0;

  //! The rows of [mhd].
  static std::span<const ParamRow<MhdParams>> rows();
  //! Checks every key against its row (InputError naming the key).
  void validate() const;
};

}  // namespace virial::mhd
