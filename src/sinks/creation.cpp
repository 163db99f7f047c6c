//! Sink creation (Bate, Bonnell & Price 1995, sec. 2.2; sinks/creation.hpp).
#include "sinks/creation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

#include "gravity/softening.hpp"
#include "sinks/merge.hpp"
#include "tree/neighbours.hpp"

namespace virial::sinks {

GroupEnergies group_energies(const ParticleStore<3>& s, std::span<const std::uint32_t> members,
                             double G, double softening) {
  GroupEnergies e;
  double M = 0;
  Vec<3> xc = Vec<3>::Zero(), vc = Vec<3>::Zero();
  for (const auto j : members) {
    M += s.mass[j];
    xc += s.mass[j] * s.pos[j];
    vc += s.mass[j] * s.vel[j];
  }
  xc /= M;
  vc /= M;
  const double h_s = gravity::spline_radius(softening);
  for (std::size_t a = 0; a < members.size(); ++a) {
    const auto j = members[a];
    const Vec<3> dx = s.pos[j] - xc, dv = s.vel[j] - vc;
    e.therm += s.mass[j] * s.u[j];
    e.kin += 0.5 * s.mass[j] * dv.squaredNorm();
    const double r2 = dx.squaredNorm();
    if (r2 > 0) e.rot += 0.5 * s.mass[j] * dx.cross(dv).squaredNorm() / r2;
    for (std::size_t b = a + 1; b < members.size(); ++b) {
      const auto k = members[b];
      e.grav += G * s.mass[j] * s.mass[k] *
                gravity::softened_potential((s.pos[j] - s.pos[k]).norm(), h_s);
    }
  }
  return e;
}

Verdict judge(const ParticleStore<3>& s, std::size_t i, std::span<const std::uint32_t> members,
              const SinkParams& p, const Gravity& g, std::span<const std::uint8_t> active) {
  if (s.type[i] != ParticleType::Gas || !(s.rho[i] > p.density_threshold)) return Verdict::NotDense;
  if (!(s.div_v[i] < 0)) return Verdict::Diverging;
  for (const auto j : members)
    if (!active.empty() && !active[j]) return Verdict::NotActive;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s.type[k] == ParticleType::Sink &&
        (s.pos[k] - s.pos[i]).squaredNorm() < s.accretion_radius[k] * s.accretion_radius[k])
      return Verdict::InsideSink;
  // The potential minimum among the group's dense members: a denser-than-
  // threshold member deeper in the potential is a candidate of its own
  // (tried in turn), a thin one is not (SPH noise puts the densest particle
  // a little off the minimum).
  for (const auto j : members)
    if (s.potential[j] < s.potential[i] && s.rho[j] > p.density_threshold)
      return Verdict::NotMinimum;
  const GroupEnergies e = group_energies(s, members, g.G, g.softening);
  if (!(e.grav < 0) || e.alpha() > 0.5) return Verdict::Hot;
  if (e.alpha() + e.beta() > 1) return Verdict::Rotating;
  if (!(e.total() < 0)) return Verdict::Unbound;
  return Verdict::Formed;
}

std::size_t form_sinks(ParticleStore<3>& s, const tree::Octree<3>& tree, const Box<3>& box,
                       const SinkParams& p, const Gravity& g, std::span<const std::uint8_t> active,
                       std::vector<std::uint8_t>& removed) {
  const std::size_t n = s.size();
  removed.resize(n, 0);
  std::vector<std::uint32_t> candidates;
  for (std::size_t i = 0; i < n; ++i)
    if (s.type[i] == ParticleType::Gas && !removed[i] && (active.empty() || active[i]) &&
        s.rho[i] > p.density_threshold)
      candidates.push_back(static_cast<std::uint32_t>(i));
  // Densest first; IDs break ties, so the order does not depend on the store's.
  std::sort(candidates.begin(), candidates.end(), [&](std::uint32_t a, std::uint32_t b) {
    return s.rho[a] != s.rho[b] ? s.rho[a] > s.rho[b] : s.id[a] < s.id[b];
  });
  std::size_t formed = 0;
  std::vector<std::uint32_t> cand, members;
  const double r2_acc = p.accretion_radius * p.accretion_radius;
  for (const auto i : candidates) {
    if (removed[i]) continue;  // absorbed by a sink formed in this pass
    cand.clear();
    tree::collect_candidates(tree, s, box, s.pos[i], s.pos[i], p.accretion_radius,
                             tree::NeighbourMode::Gather, cand);
    members.assign(1, i);
    for (const auto j : cand)
      if (j != i && !removed[j] && s.type[j] == ParticleType::Gas &&
          box.separation(s.pos[i], s.pos[j]).squaredNorm() < r2_acc)
        members.push_back(j);
    if (judge(s, i, members, p, g, active) != Verdict::Formed) continue;
    // The candidate becomes the sink and absorbs its group.
    s.type[i] = ParticleType::Sink;
    s.accretion_radius[i] = p.accretion_radius;
    s.spin[i].setZero();
    for (std::size_t a = 1; a < members.size(); ++a) {
      absorb(s, i, members[a]);
      removed[members[a]] = 1;
    }
    ++formed;
  }
  return formed;
}

}  // namespace virial::sinks
