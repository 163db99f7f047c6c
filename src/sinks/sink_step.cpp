//! Sinks at a synchronisation point (sinks/sink_step.hpp).
#include "sinks/sink_step.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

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
  r.accreted = accrete(s, box, g, active, removed);
  r.removed = remove_particles(s, removed);
  return r;
}

std::vector<SinkPoint> sink_points(const ParticleStore<3>& s) {
  std::vector<SinkPoint> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == ParticleType::Sink)
      out.push_back({{s.pos[i][0], s.pos[i][1], s.pos[i][2]}, s.mass[i], s.id[i]});
  return out;
}

void sink_timesteps(const ParticleStore<3>& s, std::span<const SinkPoint> sinks, const Box<3>& box,
                    const Physics& g, std::span<double> dt) {
  const double r_min = g.spline_radius();
  for (std::size_t a = 0; a < s.size(); ++a) {
    if (s.type[a] != ParticleType::Sink) continue;
    for (const SinkPoint& b : sinks) {
      if (b.id == s.id[a]) continue;
      const Vec<3> xb(b.x[0], b.x[1], b.x[2]);
      const double r = std::max(r_min, box.separation(s.pos[a], xb).norm());
      const double t_orb = 2 * std::numbers::pi * std::sqrt(r * r * r / (g.G * (s.mass[a] + b.m)));
      dt[a] = std::min(dt[a], kOrbitFraction * t_orb);
    }
  }
}

}  // namespace virial::sinks
