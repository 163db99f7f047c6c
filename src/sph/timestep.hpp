#pragma once
//! Courant time step for SPH with support-radius h (PHYSICS.md "Time steps";
//! Springel 2005 eq. 16 in our h convention): dt_i = C h_i / v_sig_i, with
//! v_sig_i the maximum signal velocity over neighbours (set by
//! compute_hydro_forces) and never below the sound speed c_i.
#include <algorithm>
#include <limits>
#include <span>

#include "core/params.hpp"
#include "core/particle_store.hpp"

namespace virial::sph {

//! dt = C h / max(v_sig, c); +infinity when both speeds vanish.
inline double courant_dt(double h, double v_sig, double c, double courant) {
  const double v = std::max(v_sig, c);
  return v > 0 ? courant * h / v : std::numeric_limits<double>::infinity();
}

//! The smallest Courant step over gas particles (+infinity without gas).
template <int Dim>
double courant_timestep(const ParticleStore<Dim>& store, const HydroParams& params);

//! Per-particle Courant steps (for block steps): dt[i] for gas, +infinity for
//! other particles; dt.size() must equal store.size().
template <int Dim>
void courant_timesteps(const ParticleStore<Dim>& store, const HydroParams& params,
                       std::span<double> dt);

}  // namespace virial::sph
