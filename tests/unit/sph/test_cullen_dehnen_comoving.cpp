//! The Cullen & Dehnen (2010) switch in comoving coordinates
//! (sph/comoving_viscosity.hpp; docs/physics.md §6.1, §22): one physical
//! state seen in Newtonian variables and in comoving ones at a scale factor
//! a and Hubble rate H gives the same alpha after an update.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "sph/hydro_solver.hpp"
#include "sph_test_util.hpp"

namespace virial::sph {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGamma = 1.4;  // fac_mu = a^(3 (gamma - 1) / 2 - 1) != 1
constexpr int kSide = 16;       // lattice points per side of the unit (physical) cube

//! The physical flow at one instant: a Hubble flow about the centre plus a
//! plane compression, v = H (r - c) - (U / 2 pi) sin(2 pi (x - 1/2)) e_x:
//! div v = 3 H - U cos(2 pi (x - 1/2)), converging near x = 1/2 for U > 3 H.
struct Flow {
  double t, H, U;  //!< physical time, Hubble rate, compression amplitude
  Vec<3> velocity(const Vec<3>& r) const {
    Vec<3> v = H * (r - Vec<3>::Constant(0.5));
    v[0] -= U / (2 * kPi) * std::sin(2 * kPi * (r[0] - 0.5));
    return v;
  }
};

//! The frame of an evaluation: Newtonian (a = 1, no comoving terms) or
//! comoving at scale factor a with the flow's H.
struct Frame {
  bool comoving;
  double a;
  ComovingViscosity terms(double H) const {
    if (!comoving) return {};
    return {a * a * H, std::pow(a, 1.5 * (kGamma - 1) - 1), a};
  }
};

//! Sets the store to `flow` at physical positions r (by id) in `frame`: x =
//! r / a, p = a (v - H (r - c)) (the peculiar velocity times a), h = h_phys
//! / a (a start for the iteration), then the passes as the integrator runs
//! them: density, eos, the switch's update at the flow's time, forces.
void evaluate(ParticleStore<3>& s, const std::map<std::uint64_t, Vec<3>>& r_of_id, const Flow& flow,
              const Frame& frame, HydroSolver<3>& solver, bool first) {
  const double a = frame.comoving ? frame.a : 1.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec<3> r = r_of_id.at(s.id[i]);
    s.pos[i] = r / a;
    const Vec<3> v = flow.velocity(r);
    s.vel[i] = frame.comoving ? Vec<3>(a * (v - flow.H * (r - Vec<3>::Constant(0.5)))) : v;
  }
  const Box<3> box = Box<3>::open();
  auto tree = testing::build_tree(s, box);
  solver.set_comoving_viscosity(frame.terms(flow.H));
  solver.density(s, tree, box);
  tree::update_h_max(tree, s);
  solver.update_eos(s);
  solver.update_viscosity(s, {}, flow.t, first);
  solver.forces(s, tree, box);
}

//! alpha by id of the particles at least `margin` inside the cube (whose
//! sums reach no edge).
using Alphas = std::map<std::uint64_t, double>;
Alphas inner_alphas(const ParticleStore<3>& s, const std::map<std::uint64_t, Vec<3>>& r_of_id,
                    double margin) {
  Alphas out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec<3> r = r_of_id.at(s.id[i]);
    if (r.minCoeff() >= margin && r.maxCoeff() <= 1 - margin) out[s.id[i]] = s.alpha_visc[i];
  }
  return out;
}

//! The start (t = 1), a quick strengthening of the compression (t = 1.002:
//! alpha rises near x = 1/2) and a long step of the same compression (t =
//! 1.5: alpha decays), each in `frame`; the alphas after the last two.
struct Updates {
  Alphas rise, decay;
};
Updates alpha_updates(const Frame& frame, double margin) {
  ParticleStore<3> s = testing::lattice<3>(kSide, 1.0, 0.0);
  std::map<std::uint64_t, Vec<3>> r_of_id;
  for (std::size_t i = 0; i < s.size(); ++i) {
    r_of_id[s.id[i]] = s.pos[i];
    s.alpha_visc[i] = 0.5;
  }
  HydroParams p = testing::test_params<3>();
  p.gamma = kGamma;
  p.viscosity = "cullen-dehnen";
  auto solver = make_hydro_solver<3>(p);
  evaluate(s, r_of_id, {1.0, 2.0, 10.0}, frame, *solver, true);
  Updates u;
  evaluate(s, r_of_id, {1.002, 1.999, 12.0}, frame, *solver, false);
  u.rise = inner_alphas(s, r_of_id, margin);
  evaluate(s, r_of_id, {1.5, 1.5, 12.0}, frame, *solver, false);
  u.decay = inner_alphas(s, r_of_id, margin);
  return u;
}

struct Comparison {
  double max_diff = 0, lo = 1e300, hi = -1e300;
};
Comparison compare(const Alphas& phys, const Alphas& com) {
  Comparison c;
  EXPECT_EQ(phys.size(), com.size());
  for (const auto& [id, alpha] : phys) {
    c.max_diff = std::max(c.max_diff, std::abs(com.at(id) - alpha));
    c.lo = std::min(c.lo, alpha);
    c.hi = std::max(c.hi, alpha);
  }
  return c;
}

TEST(CullenDehnenComoving, UpdateEqualsThePhysicalOneForTheSameState) {
  // A 16^3 lattice (cubic spline, 50 neighbours, gamma = 1.4, A = 1, rho =
  // 1) in an open box, alpha = 0.5 at the start; the Newtonian run sees the
  // flows as they are, the comoving one at a = 0.5 with each flow's H
  // (sph/comoving_viscosity.hpp). Compared inside 0.3 of the edges (2 h: the
  // grad-h divergence of the Hubble flow is exact on the lattice there).
  // The scale factor is the same at every update: the switch converts the
  // v_sig of the last force pass with the current a (docs/physics.md §6.1).
  // Measured: max |alpha_comoving - alpha_physical| 8.9e-16 after the rise
  // (alpha 0.498-0.741), 2.8e-16 after the decay (alpha 0.204-0.268); bound
  // 1e-12. Mutations (each checked to fail; the largest difference): the
  // Hubble flow left out of the switch's div v (0.15); h not made physical
  // (0.30); the speeds without their factor 1 / (a fac_mu) (0.18); the
  // limiter's div v without the Hubble flow (4.4e-3); div_v_prev stored as
  // the divergence of p (0.080).
  const double margin = 0.3;
  const Updates phys = alpha_updates({false, 1.0}, margin);
  const Updates com = alpha_updates({true, 0.5}, margin);
  ASSERT_GT(phys.rise.size(), 100u);
  const Comparison rise = compare(phys.rise, com.rise), decay = compare(phys.decay, com.decay);
  std::printf(
      "%zu particles: after the rise alpha in [%.6f, %.6f], max |comoving - physical| "
      "%.3e; after the decay [%.6f, %.6f], %.3e\n",
      phys.rise.size(), rise.lo, rise.hi, rise.max_diff, decay.lo, decay.hi, decay.max_diff);
  EXPECT_LT(rise.max_diff, 1e-12);
  EXPECT_LT(decay.max_diff, 1e-12);
  // Both branches of the law are exercised: a rise above the start, then a decay.
  EXPECT_GT(rise.hi, 0.6);
  EXPECT_LT(decay.hi, 0.8 * rise.hi);
}

}  // namespace
}  // namespace virial::sph
