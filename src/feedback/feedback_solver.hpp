#pragma once
//! The feedback of a run in code units (docs/physics.md §29): when a star's
//! supernovae go off, how much energy they have, how many gas neighbours
//! share it and what each receives; make_feedback_solver chooses the model
//! once.
#include <cstdint>
#include <memory>

#include "feedback/feedback_params.hpp"

namespace virial::feedback {

//! The code units feedback converts its parameters with.
struct FeedbackUnits {
  double mass_in_g = 1;
  double energy_in_erg_per_g = 1;  //!< of u
  double time_in_s = 1;
};

class FeedbackSolver {
 public:
  virtual ~FeedbackSolver() = default;
  //! A star's age at its supernovae [code time].
  double delay() const { return delay_; }
  //! The energy its supernovae give the gas [code units]: f_th n_SN E_SN
  //! per unit initial mass.
  double energy(double initial_mass) const { return energy_per_mass_ * initial_mass; }
  //! The gas neighbours that share it.
  int neighbours() const { return params_.n_ngb; }
  //! The specific energy [code units] neighbour `gas_id` of star `star_id`
  //! receives when `energy` goes to neighbours of total mass
  //! `neighbour_mass`: the model's verdict on the pair's own draw, the same
  //! on any number of threads or processes.
  double received(double energy, double neighbour_mass, std::uint64_t star_id,
                  std::uint64_t gas_id) const;
  //! The model's specific energy of one heating [code units] (the expected
  //! energy per neighbour is at most this).
  virtual double heating_energy() const = 0;
  const FeedbackParams& params() const { return params_; }

 protected:
  FeedbackSolver(const FeedbackParams& p, const FeedbackUnits& units);
  //! The model's verdict for a uniform draw in [0, 1).
  virtual double received_for(double energy, double neighbour_mass, double draw) const = 0;

 private:
  FeedbackParams params_;
  double delay_, energy_per_mass_;
};

//! The solver of params.model for gas of adiabatic index gamma in `units`.
//! Throws InputError naming feedback.model when it is unknown and the key
//! of any parameter out of its range.
std::unique_ptr<FeedbackSolver> make_feedback_solver(const FeedbackParams& params, double gamma,
                                                     const FeedbackUnits& units);

}  // namespace virial::feedback
