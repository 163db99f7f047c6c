//! The tree gravity solver and the factory of gravity/gravity_solver.hpp.
#include "gravity/gravity_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "gravity/opening.hpp"
#include "gravity/periodic/periodic_solvers.hpp"
#include "gravity/timestep.hpp"

namespace virial::gravity {
namespace {

//! Barnes-Hut tree gravity with open boundaries and opening criterion O.
template <class O>
class TreeGravitySolver final : public GravitySolver {
 public:
  explicit TreeGravitySolver(const GravityParams& p) : params_(p), opening_(O::from(p)) {}
  const GravityParams& params() const override { return params_; }
  void set_softening(double eps) override { params_.softening = checked_softening(eps); }
  GravityStats accelerations(ParticleStore<3>& store, const tree::Octree<3>& tree, bool first,
                             std::span<const std::uint8_t> active) const override {
    return with_usable_opening(opening_, params_, first, store, [&](const auto& opening) {
      return tree_gravity(store, tree, params_, opening, FarField::Single, OpenLaw{}, active);
    });
  }

 private:
  GravityParams params_;
  O opening_;
};

}  // namespace

double checked_softening(double eps) {
  if (!(eps > 0) || !std::isfinite(eps))
    throw std::invalid_argument("GravitySolver::set_softening: eps = " + format_double(eps) +
                                " is not a length > 0");
  return eps;
}

double GravitySolver::timestep(const ParticleStore<3>& store) const {
  // The largest |a| gives the smallest step: one square root instead of N.
  double a_max = 0;
  for (const auto& a : store.acc) a_max = std::max(a_max, a.norm());
  return gravity_dt(a_max, params().eta, params().softening);
}

std::unique_ptr<GravitySolver> make_gravity_solver(const GravityParams& p, const Box<3>& box) {
  p.validate();
  if (!(p.softening > 0))
    throw InputError(
        "parameter gravity.softening = 0 with gravity on: the gravity time step sqrt(2 eta eps / "
        "|a|) would be 0; set gravity.softening > 0 (the Plummer-equivalent softening length, "
        "e.g. 0.04 for the Evrard sphere of radius 1)");
  if (box.periodic) return make_periodic_solver(p, box);
  return OpeningCriteria::select(p.opening, "gravity.opening", [&](auto o) {
    using O = typename decltype(o)::type;
    return std::unique_ptr<GravitySolver>(std::make_unique<TreeGravitySolver<O>>(p));
  });
}

}  // namespace virial::gravity
