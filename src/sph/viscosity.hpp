#pragma once
//! Artificial viscosity variants (docs/physics.md §6; Monaghan 1997 signal
//! velocity form as in Springel 2005, MNRAS 364, 1105, eqs. 13-14; Balsara
//! 1995, J. Comput. Phys. 121, 357). The pair term of the force loop is
//!   Pi_ab = -(alpha / 2) v_sig w_ab / rho_ab * S(s_a, s_b)   for w_ab < 0,
//! where s_a is the particle's switch state (computed once per particle per
//! step) and S the pair's symmetric combination. A variant supplies alpha, the
//! per-particle state and S; the time-dependent switch of Cullen & Dehnen
//! (2010; sph/cullen_dehnen.hpp) fits the same shape with alpha = 1 and its
//! evolved per-particle alpha_i as s_i, S = (alpha_a + alpha_b) / 2.
//! Each variant also updates the stored alpha_visc of the particles whose
//! forces are computed (`update`), once per force computation, after their
//! density pass: the constant ones store their alpha, Cullen & Dehnen evolve it
//! (in physical quantities: in comoving runs through sph/comoving_viscosity.hpp).
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <span>
#include <string_view>

#include "core/particle_store.hpp"
#include "core/type_list.hpp"
#include "sph/comoving_viscosity.hpp"
#include "sph/cullen_dehnen.hpp"
#include "sph/hydro_params.hpp"

namespace virial::sph {

//! A viscosity variant: global coefficient, per-particle switch, pair combination.
template <class V>
concept Viscosity = requires(const V& v, const HydroParams& p, double x) {
  { V::name } -> std::convertible_to<std::string_view>;
  { V::evolves } -> std::convertible_to<bool>;
  { V::from(p) } -> std::same_as<V>;
  { v.alpha } -> std::convertible_to<double>;
  //! s_i from div v, |curl v|, the sound speed, h and the stored alpha_visc of particle i.
  { v.particle_switch(x, x, x, x, x) } -> std::same_as<double>;
  //! S(s_a, s_b), symmetric in its arguments bit for bit.
  { V::pair_switch(x, x) } -> std::same_as<double>;
  //! How far the particle's viscosity is switched on, in [0, 1], from its
  //! alpha_visc: the share of its ceiling a shock-detecting switch has
  //! raised; 0 for the constant-alpha variants, which detect no shocks. The
  //! conduction switch is held below alpha_u_max (1 - share) (docs/physics.md §25).
  { v.shock_share(x) } -> std::same_as<double>;
};

//! Balsara (1995) factor |div v| / (|div v| + |curl v| + 1e-4 c / h) (0 if all vanish).
inline double balsara_factor(double div_v, double curl_v, double c, double h) {
  const double den = std::abs(div_v) + std::abs(curl_v) + 1e-4 * c / h;
  return den > 0 ? std::abs(div_v) / den : 0.0;
}

//! alpha_visc = alpha for the targets (the constant variants' coefficient, in snapshots).
template <int Dim>
void store_constant_alpha(ParticleStore<Dim>& s, std::span<const std::uint8_t> active,
                          double alpha) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == ParticleType::Gas && (active.empty() || active[i])) s.alpha_visc[i] = alpha;
}

//! Constant alpha (Monaghan 1992): S = 1 for every pair.
struct ConstantViscosity {
  static constexpr std::string_view name = "constant";
  static constexpr bool evolves = false;  //!< no per-particle state in time
  double alpha = 0.8;
  static ConstantViscosity from(const HydroParams& p) { return {p.alpha}; }
  double particle_switch(double, double, double, double, double) const { return 1.0; }
  static double pair_switch(double, double) { return 1.0; }
  double shock_share(double) const { return 0.0; }
  template <int Dim>
  void update(ParticleStore<Dim>& s, std::span<const std::uint8_t> active, std::span<const double>,
              double, bool, const ComovingViscosity&) const {
    store_constant_alpha(s, active, alpha);
  }
};

//! Constant alpha with the Balsara shear switch, S = (f_a + f_b) / 2 (GADGET-2's default).
struct BalsaraViscosity {
  static constexpr std::string_view name = "balsara";
  static constexpr bool evolves = false;
  double alpha = 0.8;
  static BalsaraViscosity from(const HydroParams& p) { return {p.alpha}; }
  double particle_switch(double div_v, double curl_v, double c, double h, double) const {
    return balsara_factor(div_v, curl_v, c, h);
  }
  static double pair_switch(double fa, double fb) { return 0.5 * (fa + fb); }
  double shock_share(double) const { return 0.0; }
  template <int Dim>
  void update(ParticleStore<Dim>& s, std::span<const std::uint8_t> active, std::span<const double>,
              double, bool, const ComovingViscosity&) const {
    store_constant_alpha(s, active, alpha);
  }
};

//! The time-dependent switch of Cullen & Dehnen (2010): Pi_ab with alpha = 1
//! and S = (alpha_a + alpha_b) / 2 of the particles' evolved alpha_visc.
struct CullenDehnenViscosity {
  static constexpr std::string_view name = "cullen-dehnen";
  static constexpr bool evolves = true;
  static constexpr double alpha = 1.0;
  CullenDehnenConstants constants;
  static CullenDehnenViscosity from(const HydroParams& p) {
    return {{p.alpha_min, p.alpha_max, p.decay_ell}};
  }
  double particle_switch(double, double, double, double, double alpha_i) const { return alpha_i; }
  static double pair_switch(double aa, double ab) { return 0.5 * (aa + ab); }
  double shock_share(double alpha_i) const {
    return std::clamp(alpha_i / constants.alpha_max, 0.0, 1.0);
  }
  //! alpha_visc of the gas particles with active[i] != 0 (all when empty) at
  //! the physical time `time` [T] (cosmic time in comoving runs), from their
  //! div v, visc_limiter and h (this step's density pass), sound speed c[i]
  //! and the v_sig of their last force pass, over the time since their last
  //! update; `first`: the run's first evaluation (the ICs' alpha_visc,
  //! clamped: alpha_min when absent). `frame` turns the stored comoving
  //! quantities into physical ones (sph/comoving_viscosity.hpp), so the law
  //! of sph/cullen_dehnen.hpp sees the physical div v with the Hubble flow,
  //! h and speeds. Records the physical div v and the time for the next update.
  template <int Dim>
  void update(ParticleStore<Dim>& s, std::span<const std::uint8_t> active,
              std::span<const double> c, double time, bool first,
              const ComovingViscosity& frame) const {
    const auto n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (s.type[i] != ParticleType::Gas || !(active.empty() || active[i])) continue;
      const double dt = first ? 0.0 : time - s.t_div_v_prev[i];
      // CD10's v_sig,i = max_j (c_ij - min(0, w_ij)), c_ij the pair's mean
      // sound speed, taken as half the last force pass's max_j (c_i + c_j -
      // 3 min(0, w_ij)) (the approach speed weighted 1.5, not 1), at least c_i.
      const double v_sig =
          std::max(frame.physical_speed(c[i]), 0.5 * frame.physical_speed(s.v_sig[i]));
      const double div_v = frame.physical_div_v<Dim>(s.div_v[i]);
      s.alpha_visc[i] = cd_update(s.alpha_visc[i], div_v, s.div_v_prev[i], dt, s.visc_limiter[i],
                                  frame.physical_length(s.h[i]), v_sig, constants);
      s.div_v_prev[i] = div_v;
      s.t_div_v_prev[i] = time;
    }
  }
};

static_assert(Viscosity<ConstantViscosity> && Viscosity<BalsaraViscosity> &&
              Viscosity<CullenDehnenViscosity>);

//! Every viscosity variant (hydro.viscosity), default first.
using Viscosities = TypeList<CullenDehnenViscosity, BalsaraViscosity, ConstantViscosity>;

}  // namespace virial::sph
