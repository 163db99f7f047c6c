#pragma once
//! The star-formation laws: types with a `name` that satisfy
//! StarFormationModel, listed in StarFormationModels (the choices of
//! star_formation.model), one of them chosen once by
//! make_star_formation_solver (star_formation_solver.hpp).
#include <concepts>
#include <string_view>

#include "core/type_list.hpp"
#include "star_formation/schmidt.hpp"
#include "star_formation/springel_hernquist.hpp"

namespace virial::star_formation {

//! A law in cgs, made from the parameters, the adiabatic index and the
//! cooling of gas without a UV background: its physical threshold density,
//! and its verdict on gas of density rho and specific energy u;
//! needs_primordial_cooling: the law asks the primordial cooling function;
//! multiphase_at(rho): its multiphase model holds gas of density rho (which
//! the cooling then neither updates nor limits the steps of);
//! holds_supernova_energy: the law returns its stars' supernova energy
//! itself (feedback would count it twice).
template <class M>
concept StarFormationModel =
    std::constructible_from<M, const StarFormationParams&, double, const GasRates&> &&
    requires(const M& m, double rho, double u, const GasRates& rates) {
  { M::name } -> std::convertible_to<std::string_view>;
  { M::needs_primordial_cooling } -> std::convertible_to<bool>;
  { M::holds_supernova_energy } -> std::convertible_to<bool>;
  { m.threshold_density() } -> std::same_as<double>;
  { m.multiphase_at(rho) } -> std::same_as<bool>;
  { m.evaluate(rho, u, rates) } -> std::same_as<StarFormingGas>;
};

using StarFormationModels = TypeList<SpringelHernquist, Schmidt>;

static_assert(StarFormationModel<SpringelHernquist>);
static_assert(StarFormationModel<Schmidt>);

}  // namespace virial::star_formation
