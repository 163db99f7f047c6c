//! Conserved quantities of a run (integrate/diagnostics.hpp).
#include "integrate/diagnostics.hpp"

#include <Eigen/Geometry>

#include "core/dims.hpp"

namespace virial::integrate {

template <int Dim>
Conserved measure(const ParticleStore<Dim>& s) {
  return measure(s, std::span<const double>(s.potential));
}

template <int Dim>
Conserved measure(const ParticleStore<Dim>& s, std::span<const double> potential) {
  Conserved c;
  const bool gas = s.has_gas_fields();
  // 1D / 2D MHD: the velocities out of the plane carry momentum and energy too.
  const bool out_of_plane = s.holds(FieldGroup::OutOfPlane);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double m = s.mass[i];
    const Vec3 x = to_vec3<Dim>(s.pos[i]);
    const Vec3 v =
        out_of_plane ? Vec3(to_vec3<Dim>(s.vel[i]) + s.vel_out[i]) : to_vec3<Dim>(s.vel[i]);
    c.E_kin += 0.5 * m * v.squaredNorm();
    c.mass += m;
    c.n_sinks += s.type[i] == ParticleType::Sink;
    if (s.type[i] == ParticleType::Star) c.M_stars += m;
    c.E_pot += 0.5 * m * potential[i];
    if (gas && s.type[i] == ParticleType::Gas) c.E_int += m * s.u[i];
    const Vec3 mom = m * v;
    // Sinks carry the angular momentum of their accreted gas as spin.
    const Vec3 ang =
        x.cross(mom) + (s.spin.size() == s.size() ? to_vec3<Dim>(s.spin[i]) : Vec3::Zero());
    for (int k = 0; k < 3; ++k) {
      c.p[k] += mom[k];
      c.L[k] += ang[k];
    }
  }
  return c;
}

#define VIRIAL_INSTANTIATE(Dim)                               \
  template Conserved measure<Dim>(const ParticleStore<Dim>&); \
  template Conserved measure<Dim>(const ParticleStore<Dim>&, std::span<const double>);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
