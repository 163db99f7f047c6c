//! Accretion onto sinks (Bate, Bonnell & Price 1995, sec. 2.3; sinks/accretion.hpp).
#include "sinks/accretion.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "sinks/merge.hpp"

namespace virial::sinks {

std::vector<std::int64_t> accretion_targets(const ParticleStore<3>& s, const Box<3>& box,
                                            const Physics& g, std::span<const std::uint8_t> active,
                                            std::span<const std::uint8_t> removed) {
  const std::size_t n = s.size();
  std::vector<std::uint32_t> sinks;
  for (std::size_t k = 0; k < n; ++k)
    if (s.type[k] == ParticleType::Sink && (active.empty() || active[k]))
      sinks.push_back(static_cast<std::uint32_t>(k));
  std::vector<std::int64_t> target(n, -1);
  if (sinks.empty()) return target;
  const auto ns = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t j = 0; j < ns; ++j) {
    if (s.type[j] != ParticleType::Gas || (!removed.empty() && removed[j])) continue;
    if (!active.empty() && !active[j]) continue;
    double best = 0;
    for (const auto k : sinks) {
      const Vec<3> dx = box.separation(s.pos[j], s.pos[k]), dv = s.vel[j] - s.vel[k];
      const double r2 = dx.squaredNorm(), racc = s.accretion_radius[k];
      if (!(r2 < racc * racc)) continue;
      // The pair's relative orbit in the potential gravity moves it in.
      const double M = s.mass[k] + s.mass[j];
      const double e = 0.5 * dv.squaredNorm() + g.G * M * g.pair_potential(std::sqrt(r2));
      const double l2 = dx.cross(dv).squaredNorm();
      if (e < best && l2 < g.circular_j2(M, racc)) {
        best = e;
        target[j] = k;
      }
    }
  }
  return target;
}

std::size_t accrete(ParticleStore<3>& s, const Box<3>& box, const Physics& g,
                    std::span<const std::uint8_t> active, std::vector<std::uint8_t>& removed) {
  removed.resize(s.size(), 0);
  const auto target = accretion_targets(s, box, g, active, removed);
  std::size_t count = 0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (target[j] < 0) continue;
    absorb(s, box, static_cast<std::size_t>(target[j]), j);
    removed[j] = 1;
    ++count;
  }
  return count;
}

}  // namespace virial::sinks
