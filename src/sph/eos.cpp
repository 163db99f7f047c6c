//! Equation-of-state drivers (Springel & Hernquist 2002, eq. 11.29 of the seed chapter).
#include "sph/eos.hpp"

#include <vector>

namespace virial::sph {

template <int Dim>
void update_eos(ParticleStore<Dim>& s, const HydroParams& params) {
  with_eos(params, [&](const auto eos) {
    using E = std::decay_t<decltype(eos)>;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (s.type[i] != ParticleType::Gas) continue;
      const double rho = s.rho[i];
      const double p = eos.pressure(s.entropy[i], rho);
      s.pressure[i] = p;
      s.u[i] = eos.internal_energy(p, rho);
      if constexpr (!E::evolves_entropy) {
        if (rho > 0) s.entropy[i] = p / std::pow(rho, eos.gamma);
      }
    }
  });
}

template <int Dim>
void sound_speeds(const ParticleStore<Dim>& s, const HydroParams& params, std::vector<double>& c) {
  c.assign(s.size(), 0.0);
  with_eos(params, [&](const auto eos) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (s.type[i] == ParticleType::Gas) c[i] = eos.sound_speed(s.pressure[i], s.rho[i]);
    }
  });
}

template void update_eos<1>(ParticleStore<1>&, const HydroParams&);
template void update_eos<2>(ParticleStore<2>&, const HydroParams&);
template void update_eos<3>(ParticleStore<3>&, const HydroParams&);
template void sound_speeds<1>(const ParticleStore<1>&, const HydroParams&, std::vector<double>&);
template void sound_speeds<2>(const ParticleStore<2>&, const HydroParams&, std::vector<double>&);
template void sound_speeds<3>(const ParticleStore<3>&, const HydroParams&, std::vector<double>&);

}  // namespace virial::sph
