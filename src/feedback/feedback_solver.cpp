//! make_feedback_solver and the solver template over the models
//! (feedback/feedback_solver.hpp).
#include "feedback/feedback_solver.hpp"

#include "core/astronomical_units.hpp"
#include "core/hash.hpp"
#include "feedback/feedback_model.hpp"

namespace virial::feedback {
namespace {

template <FeedbackModel M>
class Solver final : public FeedbackSolver {
 public:
  Solver(const FeedbackParams& p, double gamma, const FeedbackUnits& units)
      : FeedbackSolver(p, units), model_(p, gamma, units.energy_in_erg_per_g) {}
  double heating_energy() const override { return model_.heating_energy(); }

 private:
  double received_for(double energy, double neighbour_mass, double draw) const override {
    return model_.received(energy, neighbour_mass, draw);
  }
  M model_;
};

}  // namespace

FeedbackSolver::FeedbackSolver(const FeedbackParams& p, const FeedbackUnits& units)
    : params_(p),
      delay_(p.delay_myr * kSecondsPerMyr / units.time_in_s),
      // erg per gram of stars, in code units of specific energy.
      energy_per_mass_(p.energy_fraction * p.supernovae_per_solar_mass * p.supernova_energy_erg /
                       kSolarMass_cgs / units.energy_in_erg_per_g) {}

double FeedbackSolver::received(double energy, double neighbour_mass, std::uint64_t star_id,
                                std::uint64_t gas_id) const {
  // One draw per (star, gas) pair: each star goes off once.
  const double draw = unit_interval(mix64(mix64(star_id) ^ gas_id));
  return received_for(energy, neighbour_mass, draw);
}

std::unique_ptr<FeedbackSolver> make_feedback_solver(const FeedbackParams& params, double gamma,
                                                     const FeedbackUnits& units) {
  params.validate();
  return FeedbackModels::select(
      params.model, "feedback.model",
      [&]<class M>(std::type_identity<M>) -> std::unique_ptr<FeedbackSolver> {
        return std::make_unique<Solver<M>>(params, gamma, units);
      });
}

}  // namespace virial::feedback
