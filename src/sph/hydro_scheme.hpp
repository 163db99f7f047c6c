#pragma once
//! The hydro solver of one (kernel, EOS, viscosity, conduction) combination,
//! and the factory that picks it by name from the type lists (sph::Kernels,
//! sph::EquationsOfState, sph::Viscosities, sph::Conductions). Included by the
//! three hydro_solver_Nd.cpp files only: each instantiates every combination
//! of its dimension, so adding a variant to a list is the only edit a new
//! variant needs. Conduction changes u, so it exists only for the equation of
//! state that evolves the entropy: the other combinations are an input error
//! and are never compiled. The magnetic schemes (M = mhd::IdealMhd) are made
//! by make_magnetic_hydro_solver, in files of their own (hydro_solver_mhd_Nd.cpp).
#include <limits>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "mhd/mhd_params.hpp"
#include "sph/conduction.hpp"
#include "sph/conduction_switch.hpp"
#include "sph/density_pass.hpp"
#include "sph/eos.hpp"
#include "sph/force_pass.hpp"
#include "sph/hydro_solver.hpp"
#include "sph/timestep.hpp"
#include "sph/viscosity.hpp"

namespace virial::sph {

template <Kernel K, EquationOfState E, Viscosity V, Conduction C = NoConduction,
          class M = mhd::NoMagneticField>
class HydroScheme final : public HydroSolver<K::dim> {
  static constexpr int Dim = K::dim;
  static_assert(!C::enabled || E::evolves_entropy, "conduction needs an evolved entropy");

 public:
  explicit HydroScheme(const HydroParams& p, const M& field = {})
      : params_(p),
        eos_(E::from(p)),
        viscosity_(V::from(p)),
        conduction_(C::from(p)),
        field_(field) {}
  const HydroParams& params() const override { return params_; }
  using HydroSolver<Dim>::density;
  DensityStats density(ParticleStore<Dim>& s, const tree::Octree<Dim>& t, const Box<Dim>& b,
                       std::span<const std::uint8_t> active,
                       std::span<std::uint8_t> neighbours) const override {
    return compute_density<K>(s, t, b, params_, active, neighbours, this->comoving_);
  }
  void entropy_from_internal_energy(ParticleStore<Dim>& s) const override {
    sph::entropy_from_internal_energy(s, params_.gamma);
  }
  void update_eos(ParticleStore<Dim>& s) const override { sph::update_eos(s, eos_); }
  void forces(ParticleStore<Dim>& s, const tree::Octree<Dim>& t, const Box<Dim>& b,
              std::span<const std::uint8_t> active, const StepLimiterData* limiter) const override {
    std::vector<double> c;
    sound_speeds(s, eos_, c);
    compute_hydro_forces<K>(s, t, b, viscosity_, std::span<const double>(c), E::evolves_entropy,
                            params_.gamma, active, limiter, this->comoving_, conduction_, field_);
  }
  void update_viscosity(ParticleStore<Dim>& s, std::span<const std::uint8_t> active, double time,
                        bool first) const override {
    std::vector<double> c;
    if constexpr (V::evolves) sound_speeds(s, eos_, c);
    viscosity_.update(s, active, std::span<const double>(c), time, first, this->comoving_);
  }
  bool viscosity_evolves() const override { return V::evolves; }
  void advance_switches(ParticleStore<Dim>& s, std::span<const double> dt) const override {
    if constexpr (C::enabled) advance_conduction_switch(s, conduction_, viscosity_, dt);
  }
  bool has_switches() const override { return C::enabled; }
  bool evolves_entropy() const override { return E::evolves_entropy; }
  typename HydroSolver<Dim>::KernelGradient kernel_gradient() const override { return &K::dW_dr; }
  double comoving_gamma() const override { return eos_.comoving_gamma(); }
  void timesteps(const ParticleStore<Dim>& s, std::span<double> dt) const override {
    courant_timesteps(s, eos_, params_.courant, dt);
  }

 private:
  HydroParams params_;
  E eos_;
  V viscosity_;
  C conduction_;
  M field_;
};

template <int Dim>
double HydroSolver<Dim>::timestep(const ParticleStore<Dim>& store) const {
  std::vector<double> dt(store.size());
  timesteps(store, std::span<double>(dt));
  double m = std::numeric_limits<double>::infinity();
  for (double x : dt) m = std::min(m, x);
  return m;
}

namespace detail {

//! The scheme of p's kernel, equation of state, viscosity and conduction
//! with the field variant `field` (p.n_ngb resolved and validated).
template <int Dim, class M>
std::unique_ptr<HydroSolver<Dim>> select_hydro_scheme(const HydroParams& p, const M& field) {
  return Kernels<Dim>::select(p.kernel, "hydro.kernel", [&](auto k) {
    return EquationsOfState::select(p.eos, "hydro.eos", [&](auto e) {
      return Viscosities::select(p.viscosity, "hydro.viscosity", [&](auto v) {
        return Conductions::select(p.conduction, "hydro.conduction", [&](auto c) {
          using E = typename decltype(e)::type;
          // Isothermal and barotropic gas take u from the density: there is
          // no thermal energy to conduct, so the conduction is inert there
          // (docs/physics.md §25).
          using C =
              std::conditional_t<E::evolves_entropy, typename decltype(c)::type, NoConduction>;
          using S = HydroScheme<typename decltype(k)::type, E, typename decltype(v)::type, C, M>;
          return std::unique_ptr<HydroSolver<Dim>>(std::make_unique<S>(p, field));
        });
      });
    });
  });
}

//! p with n_ngb resolved for Dim, validated.
template <int Dim>
HydroParams resolved_hydro_params(const HydroParams& given) {
  HydroParams p = given;
  p.n_ngb = given.neighbours(Dim);
  p.validate();
  return p;
}

}  // namespace detail

template <int Dim>
std::unique_ptr<HydroSolver<Dim>> make_hydro_solver(const HydroParams& given) {
  return detail::select_hydro_scheme<Dim>(detail::resolved_hydro_params<Dim>(given),
                                          mhd::NoMagneticField{});
}

template <int Dim>
std::unique_ptr<HydroSolver<Dim>> make_magnetic_hydro_solver(const HydroParams& given,
                                                             const mhd::IdealMhd& field) {
  return detail::select_hydro_scheme<Dim>(detail::resolved_hydro_params<Dim>(given), field);
}

}  // namespace virial::sph
