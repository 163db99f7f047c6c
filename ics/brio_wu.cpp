//! The Brio-Wu shock tube (ics/brio_wu.hpp).
#include "ics/brio_wu.hpp"

#include <sstream>
#include <utility>

#include "ics/two_state_tube.hpp"

namespace virial::ics {

template <int Dim>
InitialConditions<Dim> brio_wu(const BrioWuOptions& opt) {
  const TubeLayout layout{opt.n, opt.width, opt.n_ngb, opt.glass, opt.seed};
  Tube<Dim> t = two_state_tube<Dim>("brio-wu", layout, {kBrioWuRhoLeft, kBrioWuPLeft},
                                    {kBrioWuRhoRight, kBrioWuPRight}, opt.gamma);
  auto& s = t.ic.store;
  s.hold(FieldGroup::Magnetic);
  if constexpr (Dim < 3) s.hold(FieldGroup::OutOfPlane);  // v_y, v_z at rest
  for (std::size_t i = 0; i < s.size(); ++i)
    s.b_field[i] = Vec3(kBrioWuBx, i < t.n_left ? kBrioWuByLeft : kBrioWuByRight, 0.0);
  std::ostringstream d;
  d << "brio-wu " << Dim << "D, gamma " << opt.gamma
    << ", code units (mu_0 = 1): periodic tube of length 2 "
    << "in x, B_x = 0.75; left (rho, P, B_y) = (1, 1, 1) for x in [0, 1), right (0.125, 0.1, -1) "
    << "for x in [1, 2); B_y flips at x = 1 and at the wrapped x = 0 = 2; " << t.ic.description;
  t.ic.description = d.str();
  return std::move(t.ic);
}

// Dim 2 too: the command line's --dim dispatch reaches it, and two_state_tube refuses it.
template InitialConditions<1> brio_wu<1>(const BrioWuOptions&);
template InitialConditions<2> brio_wu<2>(const BrioWuOptions&);
template InitialConditions<3> brio_wu<3>(const BrioWuOptions&);

}  // namespace virial::ics
