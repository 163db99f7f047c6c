#include "core/units.hpp"

#include <cmath>

namespace virial {

double UnitSystem::to_cgs(const Dimensions& d) const {
  return std::pow(length_in_cm, d.length) * std::pow(mass_in_g, d.mass) *
         std::pow(time_in_s(), d.time);
}

}  // namespace virial
