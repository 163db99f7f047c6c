//! The rows of [hydro] (sph/hydro_params.hpp).
#include "sph/hydro_params.hpp"

#include <array>

#include "core/errors.hpp"
#include "sph/conduction.hpp"
#include "sph/eos.hpp"
#include "sph/kernels.hpp"
#include "sph/viscosity.hpp"

namespace virial::sph {
namespace {

constexpr auto kKernelNames = Kernels<3>::names;
constexpr auto kEosNames = EquationsOfState::names;
constexpr auto kViscosityNames = Viscosities::names;
constexpr auto kConductionNames = Conductions::names;
using P = HydroParams;

// clang-format off
const std::array kRows{
  param_row<&P::enabled>("enabled", any_value(), "compute SPH forces on gas"),
  param_row<&P::gamma>("gamma", open_closed(1, 10),
                       "adiabatic index (not given: the IC file's, from the Entropy units of "
                       "virial's files; 5/3 for other files)"),
  param_row<&P::kernel>("kernel", any_value(), "SPH kernel (docs/physics.md §2)", kKernelNames),
  param_row<&P::n_ngb>("n_ngb", closed(0, 10000),
      "neighbour number of the h constraint c_D h^D rho = N_ngb m (docs/physics.md §3); 0 = the kernel's "
      "default in the dimension: cubic 5 / 20 / 50 (1D / 2D / 3D), quintic 8 / 50 / 110, wendland-c2 "
      "7 / 50 / 100, wendland-c4 10 / 100 / 200, wendland-c6 12 / 150 / 300"),
  param_row<&P::alpha>("alpha", closed(0, 10),
      "artificial viscosity coefficient of the balsara and constant viscosities"),
  param_row<&P::viscosity>("viscosity", any_value(),
      "viscosity switch: balsara (Balsara 1995 shear limiter), constant alpha, or cullen-dehnen "
      "(per-particle alpha, Cullen & Dehnen 2010; docs/physics.md)", kViscosityNames),
  param_row<&P::alpha_min>("alpha_min", closed(0, 10),
      "cullen-dehnen: floor of the per-particle viscosity alpha"),
  param_row<&P::alpha_max>("alpha_max", open_closed(0, 10),
      "cullen-dehnen: ceiling of the per-particle viscosity alpha (docs/physics.md §6.1)"),
  param_row<&P::decay_ell>("decay_ell", open_closed(0, 1),
      "cullen-dehnen: l of the decay time tau = h / (2 l v_sig) of alpha (docs/physics.md §6.1)"),
  param_row<&P::courant>("courant", open_closed(0, 1), "Courant factor (with the support-radius h)"),
  param_row<&P::eos>("eos", any_value(),
                     "equation of state (cosmological runs: adiabatic or isothermal)", kEosNames),
  param_row<&P::sound_speed>("sound_speed", greater_than(0),
      "isothermal / barotropic low-density sound speed"),
  param_row<&P::rho_crit>("rho_crit", greater_than(0),
      "barotropic: density where the gas turns adiabatic"),
  param_row<&P::medium_sound_speed>("medium_sound_speed", at_least(0),
      "barotropic: sound speed of gas below medium_density, a warm medium in pressure equilibrium "
      "with a cold cloud (e.g. sound_speed x sqrt(30) for a density contrast of 30); log-linear in "
      "rho to sound_speed between medium_density and twice it (docs/physics.md §4.1); 0 = none"),
  param_row<&P::medium_density>("medium_density", at_least(0),
      "barotropic: the density below which the gas has medium_sound_speed (above the medium's, "
      "below half the cloud's)"),
  param_row<&P::h_tolerance>("h_tolerance", open_closed(0, 0.1),
      "relative tolerance of the h iteration"),
  param_row<&P::h_max_iterations>("h_max_iterations", closed(1, 1000),
      "Newton/bisection steps of the h iteration before giving up"),
  param_row<&P::conduction>("conduction", any_value(),
      "artificial conduction of u (docs/physics.md, Price 2008): price08 (velocity signal speed, "
      "per-particle switch alpha_u) or none; inert for isothermal and barotropic gas", kConductionNames),
  param_row<&P::alpha_u_max>("alpha_u_max", closed(0, 10),
      "upper bound of the conduction switch alpha_u (Price 2008: 1)"),
};
// clang-format on

}  // namespace

std::span<const ParamRow<HydroParams>> HydroParams::rows() {
  return kRows;
}

void HydroParams::validate() const {
  check_rows(*this);
  if (n_ngb != 0 && !(n_ngb > 1))
    throw InputError(
        "parameter hydro.n_ngb = " + format_double(n_ngb) +
        " is out of range: it must be 0 (the kernel's default in the dimension) or > 1");
  if (alpha_min > alpha_max)
    throw InputError("parameters hydro.alpha_min = " + format_double(alpha_min) +
                     " and hydro.alpha_max = " + format_double(alpha_max) +
                     " are inconsistent: alpha_min must not exceed alpha_max");
  if (medium_sound_speed > 0 && eos != "barotropic")
    throw InputError("parameter hydro.medium_sound_speed = " + format_double(medium_sound_speed) +
                     " needs hydro.eos = \"barotropic\" (it is the warm medium of the barotropic "
                     "equation of state); set it to 0 for eos = \"" +
                     eos + "\"");
  if (medium_sound_speed > 0 && !(medium_density > 0))
    throw InputError("parameter hydro.medium_sound_speed = " + format_double(medium_sound_speed) +
                     " needs hydro.medium_density > 0: the density below which the gas is the "
                     "warm medium (e.g. twice the medium's density)");
}

double default_n_ngb(int dim, std::string_view kernel) {
  auto of = [&](auto k) { return decltype(k)::default_neighbours; };
  return dim == 1   ? with_kernel<1>(kernel, of)
         : dim == 2 ? with_kernel<2>(kernel, of)
                    : with_kernel<3>(kernel, of);
}

double HydroParams::neighbours(int dim) const {
  return n_ngb > 0 ? n_ngb : default_n_ngb(dim, kernel);
}

}  // namespace virial::sph
