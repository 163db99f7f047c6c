//! Sink creation (Bate, Bonnell & Price 1995, sec. 2.2; sinks/creation.hpp).
#include "sinks/creation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "sinks/merge.hpp"
#include "tree/neighbours.hpp"

namespace virial::sinks {

GroupEnergies group_energies(const ParticleStore<3>& s, const Box<3>& box,
                             std::span<const std::uint32_t> members, const Physics& g) {
  GroupEnergies e;
  if (members.empty()) return e;
  // Offsets from the candidate to each member's nearest image: the group is
  // within r_acc of it, far less than half a periodic box.
  const Vec<3> x0 = s.pos[members[0]];
  std::vector<Vec<3>> r(members.size());
  double M = 0;
  Vec<3> xc = Vec<3>::Zero(), vc = Vec<3>::Zero();
  for (std::size_t a = 0; a < members.size(); ++a) {
    const auto j = members[a];
    r[a] = box.separation(s.pos[j], x0);
    M += s.mass[j];
    xc += s.mass[j] * r[a];
    vc += s.mass[j] * s.vel[j];
  }
  xc /= M;
  vc /= M;
  for (std::size_t a = 0; a < members.size(); ++a) {
    const auto j = members[a];
    const Vec<3> dx = r[a] - xc, dv = s.vel[j] - vc;
    e.therm += g.thermal == ThermalEnergy::Evolved ? s.mass[j] * s.u[j]
                                                   : 1.5 * s.mass[j] * s.pressure[j] / s.rho[j];
    e.kin += 0.5 * s.mass[j] * dv.squaredNorm();
    const double r2 = dx.squaredNorm();
    if (r2 > 0) e.rot += 0.5 * s.mass[j] * dx.cross(dv).squaredNorm() / r2;
    for (std::size_t b = a + 1; b < members.size(); ++b)
      e.grav += g.G * s.mass[j] * s.mass[members[b]] * g.pair_potential((r[a] - r[b]).norm());
  }
  return e;
}

double acceleration_divergence(const ParticleStore<3>& s, const Box<3>& box, std::size_t i,
                               std::span<const std::uint32_t> members, const Physics& g) {
  if (g.kernel_gradient == nullptr)
    throw std::invalid_argument("sinks::acceleration_divergence: Physics::kernel_gradient not set");
  const double h = s.h[i];
  double sum = 0;
  for (const auto j : members) {
    if (j == i) continue;
    const Vec<3> dx = box.separation(s.pos[i], s.pos[j]);
    const double r = dx.norm();
    if (!(r < h) || r == 0) continue;
    sum += s.mass[j] * (s.acc[i] - s.acc[j]).dot(dx) * g.kernel_gradient(r, h) / r;
  }
  return -s.grad_h[i] / s.rho[i] * sum;
}

Verdict judge(const ParticleStore<3>& s, const Box<3>& box, std::size_t i,
              std::span<const std::uint32_t> members, const SinkParams& p, const Physics& g,
              std::span<const std::uint8_t> active) {
  if (s.type[i] != ParticleType::Gas || !(s.rho[i] > p.density_threshold)) return Verdict::NotDense;
  // The group holds the candidate's own SPH neighbours (Phantom's creation
  // test asks 2h < h_acc, its h half our kernel support).
  if (!(s.h[i] < p.accretion_radius)) return Verdict::Unresolved;
  if (!(s.div_v[i] < 0)) return Verdict::Diverging;
  // BBP95's div a < 0, when asked for: the gas is not only converging but
  // its accelerations converge too, so pressure is not about to halt the
  // collapse (a bounce).
  if (p.acceleration_test && !(acceleration_divergence(s, box, i, members, g) < 0))
    return Verdict::AccelerationDiverging;
  // The candidate's own step ends now (its velocity is a full-step value);
  // members in mid-step enter with the state drift_bins predicted for this
  // tick (position, velocity, density, pressure: integrate/block_step.cpp).
  if (!active.empty() && !active[i]) return Verdict::NotActive;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s.type[k] == ParticleType::Sink && box.separation(s.pos[k], s.pos[i]).squaredNorm() <
                                               s.accretion_radius[k] * s.accretion_radius[k])
      return Verdict::InsideSink;
  // The density peak of its group: a denser member is a candidate of its
  // own, tried first. Not the potential minimum: in a fragment orbiting the
  // cloud's centre the centre's pull moves the minimum of Phi off the
  // density peak towards the axis (balanced by the orbit, not by the
  // fragment's own gravity): at N = 1e4 half the outer fragments' tests
  // failed on it (docs/physics.md §24.2).
  for (const auto j : members)
    if (s.rho[j] > s.rho[i]) return Verdict::NotDensest;
  const GroupEnergies e = group_energies(s, box, members, g);
  if (!(e.grav < 0) || e.alpha() > 0.5) return Verdict::Hot;
  if (e.alpha() + e.beta() > 1) return Verdict::Rotating;
  if (!(e.total() < 0)) return Verdict::Unbound;
  return Verdict::Formed;
}

std::size_t form_sinks(ParticleStore<3>& s, const tree::Octree<3>& tree, const Box<3>& box,
                       const SinkParams& p, const Physics& g, std::span<const std::uint8_t> active,
                       std::vector<std::uint8_t>& removed) {
  const NeighbourSearch near = [&](const Vec<3>& x, double r, std::vector<std::uint32_t>& out) {
    tree::collect_candidates(tree, s, box, x, x, r, tree::NeighbourMode::Gather, out);
  };
  return form_sinks(s, near, box, p, g, active, removed);
}

std::size_t form_sinks(ParticleStore<3>& s, const NeighbourSearch& near, const Box<3>& box,
                       const SinkParams& p, const Physics& g, std::span<const std::uint8_t> active,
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
    near(s.pos[i], p.accretion_radius, cand);
    members.assign(1, i);
    for (const auto j : cand)
      if (j != i && !removed[j] && s.type[j] == ParticleType::Gas &&
          box.separation(s.pos[i], s.pos[j]).squaredNorm() < r2_acc)
        members.push_back(j);
    // Store order (the tree's walk gives it already): the energies' sums and
    // the absorptions then run in one order on any number of processes,
    // where the store is the processes' pieces in rank order.
    std::sort(members.begin() + 1, members.end());
    if (judge(s, box, i, members, p, g, active) != Verdict::Formed) continue;
    // The candidate becomes the sink and absorbs its group.
    s.type[i] = ParticleType::Sink;
    s.accretion_radius[i] = p.accretion_radius;
    s.spin[i].setZero();
    for (std::size_t a = 1; a < members.size(); ++a) {
      absorb(s, box, i, members[a]);
      removed[members[a]] = 1;
    }
    ++formed;
  }
  return formed;
}

}  // namespace virial::sinks
