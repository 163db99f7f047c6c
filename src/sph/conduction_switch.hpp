#pragma once
//! The per-particle update of the conduction switch alpha_u (sph/conduction.hpp;
//! docs/physics.md "Artificial conduction (Price 2008)"), called by the
//! integrator for the gas particles that start a step.
#include <cstddef>
#include <span>

#include "core/particle_store.hpp"
#include "sph/conduction.hpp"

namespace virial::sph {

//! Advances alpha_cond of every gas particle with dt[i] > 0 over dt[i] (the
//! step it starts, in the time of the rates: physical time in Newtonian runs),
//! from the source alpha_cond_source, h and v_sig of its last force pass,
//! below the ceiling alpha_u_max (1 - share) that the viscosity's shock share
//! of alpha_visc leaves (Borrow et al. 2022's limiter, docs/physics.md §25).
//! Other particles keep theirs. Per particle: independent of the thread count.
template <int Dim, class V>
void advance_conduction_switch(ParticleStore<Dim>& s, const Price08Conduction& c,
                               const V& viscosity, std::span<const double> dt) {
  const auto n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (s.type[i] != ParticleType::Gas || !(dt[i] > 0)) continue;
    const double ceiling = c.alpha_max * (1.0 - viscosity.shock_share(s.alpha_visc[i]));
    s.alpha_cond[i] =
        c.advance(s.alpha_cond[i], s.alpha_cond_source[i], s.h[i], s.v_sig[i], dt[i], ceiling);
  }
}

}  // namespace virial::sph
