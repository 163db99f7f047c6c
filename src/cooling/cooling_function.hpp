#pragma once
//! The cooling functions: types with a `name` that satisfy CoolingFunction,
//! listed in CoolingFunctions (the choices of cooling.function), one of them
//! chosen once by make_cooling_solver (cooling_solver.hpp).
#include <concepts>
#include <string_view>

#include "cooling/cooling_params.hpp"
#include "cooling/gas_state.hpp"
#include "cooling/koyama_inutsuka.hpp"
#include "cooling/primordial.hpp"
#include "core/type_list.hpp"

namespace virial::cooling {

//! A cooling function in cgs: made from the parameters and the adiabatic
//! index; at(z) gives its rates at redshift z (looked up once per particle
//! update): the temperature of specific energy u [erg/g] at density rho
//! [g/cm^3] (and the energy of a temperature, for the floor), the net heating
//! rate du/dt [erg g^-1 s^-1] (< 0 cools) and the gas state.
template <class F>
concept CoolingFunction = std::constructible_from<F, const CoolingParams&, double> &&
    requires(const F& f, double rho, double u, double z) {
  { F::name } -> std::convertible_to<std::string_view>;
  { f.at(z).temperature(rho, u) } -> std::same_as<double>;
  { f.at(z).energy(rho, u) } -> std::same_as<double>;
  { f.at(z).net_heating(rho, u) } -> std::same_as<double>;
  { f.at(z).state(rho, u) } -> std::same_as<GasState>;
};

using CoolingFunctions = TypeList<Primordial, KoyamaInutsuka>;

static_assert(CoolingFunction<Primordial>);

static_assert(CoolingFunction<KoyamaInutsuka>);

}  // namespace virial::cooling
