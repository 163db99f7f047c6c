#pragma once
//! The feedback models: types with a `name` that satisfy FeedbackModel,
//! listed in FeedbackModels (the choices of feedback.model), one of them
//! chosen once by make_feedback_solver (feedback_solver.hpp).
#include <concepts>
#include <string_view>

#include "core/type_list.hpp"
#include "feedback/thermal_stochastic.hpp"

namespace virial::feedback {

//! A model in code units, made from the parameters, the adiabatic index and
//! the code unit of specific energy [erg/g]: the specific energy each of a
//! star's neighbours receives when energy E goes to neighbours of total
//! mass M, given the neighbour's uniform draw in [0, 1), and its expected
//! value's building block, the probability of a heating.
template <class M>
concept FeedbackModel = std::constructible_from<M, const FeedbackParams&, double, double> &&
    requires(const M& m, double e, double mass, double draw) {
  { M::name } -> std::convertible_to<std::string_view>;
  { m.heating_energy() } -> std::same_as<double>;
  { m.probability(e, mass) } -> std::same_as<double>;
  { m.received(e, mass, draw) } -> std::same_as<double>;
};

using FeedbackModels = TypeList<ThermalStochastic>;

static_assert(FeedbackModel<ThermalStochastic>);

}  // namespace virial::feedback
