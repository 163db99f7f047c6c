#include "cooling/metal_cooling.hpp"

#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace virial::cooling {

double metal_line_cooling_rate(double /*T*/, double metallicity) {
  if (!std::isfinite(metallicity) || metallicity < 0) {
    throw InputError("[cooling] metallicity = " + std::to_string(metallicity) +
                     ": the metal mass fraction must be a finite number >= 0");
  }
  if (metallicity == 0) return 0.0;
  throw InputError("[cooling] metallicity = " + std::to_string(metallicity) +
                   ": metal-line cooling is not available (no collisional-ionisation-equilibrium "
                   "metal table is compiled in; docs/notes/cooling_rates.md); supported: "
                   "metallicity = 0 and ICs without a nonzero Metallicity dataset");
}

}  // namespace virial::cooling
