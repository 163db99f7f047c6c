//! Sinks at a synchronisation point (sinks/sink_step.hpp).
#include "sinks/sink_step.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "gravity/softening.hpp"
#include "sinks/accretion.hpp"
#include "sinks/merge.hpp"
#include "tree/neighbours.hpp"

namespace virial::sinks {

SinkPass form_and_accrete(ParticleStore<3>& s, const tree::Octree<3>& tree, const Box<3>& box,
                          const SinkParams& p, const Physics& g,
                          std::span<const std::uint8_t> active) {
  const NeighbourSearch near = [&](const Vec<3>& x, double r, std::vector<std::uint32_t>& out) {
    tree::collect_candidates(tree, s, box, x, x, r, tree::NeighbourMode::Gather, out);
  };
  return form_and_accrete(s, near, box, p, g, active);
}

SinkPass form_and_accrete(ParticleStore<3>& s, const NeighbourSearch& near, const Box<3>& box,
                          const SinkParams& p, const Physics& g,
                          std::span<const std::uint8_t> active) {
  SinkPass r;
  if (!p.enabled) return r;
  std::vector<std::uint8_t> removed(s.size(), 0);
  r.formed = form_sinks(s, near, box, p, g, active, removed);
  r.accreted = accrete(s, box, g.G, active, removed);
  r.removed = remove_particles(s, removed);
  return r;
}

void sink_timesteps(const ParticleStore<3>& s, const Physics& g, std::span<double> dt) {
  std::vector<std::size_t> sinks;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == ParticleType::Sink) sinks.push_back(i);
  const double r_min = gravity::spline_radius(g.softening);
  for (const auto a : sinks)
    for (const auto b : sinks) {
      if (a == b) continue;
      const double r = std::max(r_min, (s.pos[a] - s.pos[b]).norm());
      const double t_orb =
          2 * std::numbers::pi * std::sqrt(r * r * r / (g.G * (s.mass[a] + s.mass[b])));
      dt[a] = std::min(dt[a], kOrbitFraction * t_orb);
    }
}

}  // namespace virial::sinks
