//! The magnetic field in a run (docs/physics.md §30): what a run with
//! [mhd] needs, the solver with the field, and the magnetic energy. The
//! kicks of B and psi / c_h ride with the entropy's (simulation.hpp).
#include <cmath>
#include <numbers>
#include <string>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "integrate/simulation.hpp"
#include "mhd/mhd_params.hpp"

namespace virial::integrate {

template <int Dim>
void Simulation<Dim>::setup_mhd() {
  const mhd::MhdParams& m = params_.mhd;
  if (!m.enabled) {
    // A field the ICs give and the run would drop silently.
    if (store_.holds(FieldGroup::Magnetic))
      for (std::size_t i = 0; i < store_.size(); ++i)
        if (store_.type[i] == ParticleType::Gas && store_.b_field[i].squaredNorm() > 0)
          throw InputError(
              "the IC file's gas carries a magnetic field (PartType0/MagneticFluxDensities is "
              "not zero) but mhd.enabled = false: set [mhd] enabled = true to evolve it, or "
              "write the ICs without the field");
    return;
  }
  m.validate();
  if (!params_.hydro.enabled)
    throw InputError("mhd.enabled = true needs hydro.enabled = true (the gas carries the field)");
  if (params_.cosmology.enabled)
    throw InputError(
        "mhd.enabled = true with cosmology.enabled = true is not supported yet: the comoving "
        "field's factors of a are not in the equations (run a box in physical coordinates)");
  // Gaussian units: P_mag = B^2 / (8 pi) with B in Gauss; code units: B^2 / 2.
  mu0_ = params_.units ? 4 * std::numbers::pi : 1.0;
}

template <int Dim>
std::unique_ptr<sph::HydroSolver<Dim>> Simulation<Dim>::make_hydro() const {
  if (!params_.mhd.enabled) return sph::make_hydro_solver<Dim>(params_.hydro);
  return sph::make_magnetic_hydro_solver<Dim>(params_.hydro,
                                              mhd::IdealMhd::from(params_.mhd, mu0_));
}

template <int Dim>
double Simulation<Dim>::magnetic_energy() const {
  if (!magnetic() || !store_.holds(FieldGroup::Magnetic)) return 0;
  double e = 0;
  for (std::size_t i = 0; i < store_.size(); ++i)
    if (store_.type[i] == ParticleType::Gas)
      e += store_.mass[i] * store_.b_field[i].squaredNorm() / store_.rho[i];
  return e / (2 * mu0_);
}

#define VIRIAL_INSTANTIATE(Dim)                                                        \
  template void Simulation<Dim>::setup_mhd();                                          \
  template std::unique_ptr<sph::HydroSolver<Dim>> Simulation<Dim>::make_hydro() const; \
  template double Simulation<Dim>::magnetic_energy() const;
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
