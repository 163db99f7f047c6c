//! Courant time steps (PHYSICS.md "Time steps"; Springel 2005 eq. 16).
#include "sph/timestep.hpp"

#include <stdexcept>
#include <vector>

#include "sph/eos.hpp"

namespace virial::sph {

template <int Dim>
void courant_timesteps(const ParticleStore<Dim>& s, const HydroParams& params,
                       std::span<double> dt) {
  if (dt.size() != s.size())
    throw std::invalid_argument("courant_timesteps: dt has the wrong size");
  const double inf = std::numeric_limits<double>::infinity();
  if (s.count(ParticleType::Gas) == 0) {
    std::fill(dt.begin(), dt.end(), inf);
    return;
  }
  with_eos(params, [&](const auto eos) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      dt[i] = s.type[i] == ParticleType::Gas
                  ? courant_dt(s.h[i], s.v_sig[i], eos.sound_speed(s.pressure[i], s.rho[i]),
                               params.courant)
                  : inf;
    }
  });
}

template <int Dim>
double courant_timestep(const ParticleStore<Dim>& s, const HydroParams& params) {
  std::vector<double> dt(s.size());
  courant_timesteps(s, params, std::span<double>(dt));
  double m = std::numeric_limits<double>::infinity();
  for (double x : dt) m = std::min(m, x);
  return m;
}

template double courant_timestep<1>(const ParticleStore<1>&, const HydroParams&);
template double courant_timestep<2>(const ParticleStore<2>&, const HydroParams&);
template double courant_timestep<3>(const ParticleStore<3>&, const HydroParams&);
template void courant_timesteps<1>(const ParticleStore<1>&, const HydroParams&, std::span<double>);
template void courant_timesteps<2>(const ParticleStore<2>&, const HydroParams&, std::span<double>);
template void courant_timesteps<3>(const ParticleStore<3>&, const HydroParams&, std::span<double>);

}  // namespace virial::sph
