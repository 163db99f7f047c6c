// Artificial conduction (src/sph/conduction.hpp, conduction_switch.hpp; docs/physics.md
// "Artificial conduction (Price 2008)"): the pair term's symmetry and energy
// conservation, no conduction in gas at rest, the Brookshaw laplacian, the
// switch law, the refusal for gas whose entropy is not evolved, thread-count
// independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "core/errors.hpp"
#include "sph/conduction.hpp"
#include "sph/eos.hpp"
#include "sph/hydro_solver.hpp"
#include "sph_test_util.hpp"

namespace virial::sph {
namespace {

using testing::build_tree;
using testing::test_params;

//! Random gas (random u through A) with conduction on and viscosity off, so
//! that dentropy_dt is the conduction's alone; alpha_cond random in [0, 1].
template <int Dim>
ParticleStore<Dim> conducting_gas(std::size_t n, unsigned seed) {
  auto s = testing::random_gas<Dim>(n, 1.0, seed);
  std::mt19937_64 rng(seed + 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) s.alpha_cond[i] = u(rng);
  return s;
}

template <int Dim>
HydroParams conduction_params() {
  HydroParams p = test_params<Dim>();
  p.conduction = "price08";
  p.viscosity = "constant";
  p.alpha = 0.0;
  return p;
}

//! Density, EOS, h_max and forces with the solver of p (the integrator's order).
template <int Dim>
void hydro_step(ParticleStore<Dim>& s, const Box<Dim>& box, const HydroParams& p) {
  const auto solver = make_hydro_solver<Dim>(p);
  auto t = build_tree(s, box);
  solver->density(s, t, box);
  solver->update_eos(s);
  tree::update_h_max(t, s);
  solver->forces(s, t, box);
}

//! du/dt of gas particle i from its dA/dt (adiabatic gas).
template <int Dim>
double du_dt(const ParticleStore<Dim>& s, std::size_t i, double gamma) {
  return std::pow(s.rho[i], gamma - 1) / (gamma - 1) * s.dentropy_dt[i];
}

TEST(Conduction, PairCoefficientIsBitwiseSymmetric) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const double aa = u(rng), ab = u(rng), w = u(rng) - 0.5, ga = -u(rng), gb = -u(rng),
                 ra = 0.1 + u(rng), rb = 0.1 + u(rng);
    const double cab = Price08Conduction::pair_coefficient(aa, ab, w, ga, gb, ra, rb);
    const double cba = Price08Conduction::pair_coefficient(ab, aa, -w, gb, ga, rb, ra);
    ASSERT_EQ(cab, cba);
    ASSERT_LE(cab, 0.0);  // with (u_a - u_b): the hotter particle cools
  }
}

// sum_a m_a du_a/dt = 0 to round-off (the pair term is antisymmetric), and the
// heat flows from hot to cold: sum_a m_a u_a du_a/dt < 0 (the conduction
// decreases sum m u^2 at fixed sum m u).
template <int Dim>
void conserves_energy() {
  SCOPED_TRACE("Dim " + std::to_string(Dim));
  const Box<Dim> box = Box<Dim>::cubic(1.0);
  auto s = conducting_gas<Dim>(Dim == 1 ? 500 : Dim == 2 ? 1000 : 2000, 11 + Dim);
  const HydroParams p = conduction_params<Dim>();
  hydro_step(s, box, p);
  double sum = 0, sum_abs = 0, dissipation = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.mass[i] * du_dt(s, i, p.gamma);
    sum += x;
    sum_abs += std::abs(x);
    dissipation += x * s.u[i];
  }
  std::printf("Dim %d: |sum m du/dt| / sum |m du/dt| = %.3g\n", Dim, std::abs(sum) / sum_abs);
  // Measured 3.2e-17 / 6.5e-18 / 3.5e-18 (1D / 2D / 3D); alpha_u,ab = alpha_u,a
  // instead of the mean breaks the antisymmetry: 0.041 / 0.017 / 0.0065. Bound 1e-13.
  EXPECT_GT(sum_abs, 0.0);
  EXPECT_LT(std::abs(sum) / sum_abs, 1e-13);
  EXPECT_LT(dissipation, 0.0);
}

TEST(Conduction, ConservesEnergy1D) {
  conserves_energy<1>();
}
TEST(Conduction, ConservesEnergy2D) {
  conserves_energy<2>();
}
TEST(Conduction, ConservesEnergy3D) {
  conserves_energy<3>();
}

// Gas at rest does not conduct, whatever its temperature differences: the
// signal velocity is |v_ab . r_ab| / r (Wadsley et al. 2008), so a hydrostatic
// self-gravitating atmosphere keeps its entropy. With Price's sqrt(|P_a - P_b|
// / rho_ab), or |w| + 0.1 (checked), every pair of this set would conduct.
TEST(Conduction, GasAtRestDoesNotConduct) {
  const Box<3> box = Box<3>::cubic(1.0);
  auto s = conducting_gas<3>(2000, 5);
  for (auto& v : s.vel) v.setZero();
  hydro_step(s, box, conduction_params<3>());
  for (std::size_t i = 0; i < s.size(); ++i) ASSERT_EQ(s.dentropy_dt[i], 0.0) << "i = " << i;
}

// The switch's source h |lap u| / sqrt(u) with Brookshaw's lap u: on a
// lattice with u = 1 + x^2 (lap u = 2) away from the periodic seam.
TEST(Conduction, LaplacianOfAQuadraticProfile) {
  const Box<3> box = Box<3>::cubic(1.0);
  auto s = testing::lattice<3>(16, 1.0, 0.0);
  const HydroParams p = conduction_params<3>();
  auto t = build_tree(s, box);
  const auto solver = make_hydro_solver<3>(p);
  solver->density(s, t, box);
  // A set for u = 1 + (x - 1/2)^2 at the lattice's density.
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.pos[i][0] - 0.5;
    s.entropy[i] = entropy_from_u(1.0 + x * x, s.rho[i], p.gamma);
  }
  solver->update_eos(s);
  tree::update_h_max(t, s);
  solver->forces(s, t, box);
  double worst = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.pos[i][0] - 0.5;
    if (std::abs(x) > 0.3) continue;  // the seam at x = 0, 1 has lap u = -inf there
    const double lap = s.alpha_cond_source[i] * std::sqrt(s.u[i]) / s.h[i];
    worst = std::max(worst, std::abs(lap / 2.0 - 1.0));
    ++n;
  }
  std::printf("lap u on the lattice: worst relative error %.3g over %d particles\n", worst, n);
  // Measured 0.0146 (cubic spline, 50 neighbours); without the factor 2 of
  // Brookshaw's form it is 0.5. Bound 0.03.
  ASSERT_GT(n, 1000);
  EXPECT_LT(worst, 0.03);
}

// The switch law: exact relaxation towards S tau with tau = h / (0.1 v_sig),
// bounded to [0, alpha_max].
TEST(Conduction, SwitchRelaxesTowardsSourceTimesDecayTime) {
  const Price08Conduction c{1.0};
  const double h = 0.1, v_sig = 2.0, tau = h / (0.1 * v_sig);  // 0.5
  // No source: decays as exp(-dt / tau).
  EXPECT_NEAR(c.advance(0.8, 0.0, h, v_sig, 0.25, 1.0), 0.8 * std::exp(-0.5), 1e-15);
  // Source S: tends to S tau, from below and from above.
  EXPECT_NEAR(c.advance(0.0, 1.0, h, v_sig, 100 * tau, 1.0), 0.5, 1e-15);
  EXPECT_NEAR(c.advance(0.9, 1.0, h, v_sig, 100 * tau, 1.0), 0.5, 1e-15);
  EXPECT_NEAR(c.advance(0.0, 1.0, h, v_sig, 0.1, 1.0), 0.5 * (1 - std::exp(-0.2)), 1e-15);
  // Bounds.
  EXPECT_EQ(c.advance(0.5, 100.0, h, v_sig, 10.0, 1.0), 1.0);
  EXPECT_EQ(Price08Conduction{0.3}.advance(0.0, 100.0, h, v_sig, 10.0, 1.0), 0.3);
  EXPECT_GE(c.advance(0.0, 0.0, h, v_sig, 10.0, 1.0), 0.0);
  // Without a signal velocity: the source integrates linearly.
  EXPECT_NEAR(c.advance(0.1, 2.0, h, 0.0, 0.1, 1.0), 0.3, 1e-15);
  // The store loop: only gas particles starting a step (dt > 0) change.
  ParticleStore<1> s;
  s.resize(3, true);
  for (std::size_t i = 0; i < 3; ++i) {
    s.type[i] = ParticleType::Gas;
    s.alpha_cond[i] = 0.2;
    s.alpha_cond_source[i] = 1.0;
    s.h[i] = h;
    s.v_sig[i] = v_sig;
  }
  s.type[2] = ParticleType::Collisionless;
  const double dt[3] = {0.1, 0.0, 0.1};
  make_hydro_solver<1>(conduction_params<1>())->advance_switches(s, dt);
  EXPECT_EQ(s.alpha_cond[0], c.advance(0.2, 1.0, h, v_sig, 0.1, 1.0));
  EXPECT_EQ(s.alpha_cond[1], 0.2);
  EXPECT_EQ(s.alpha_cond[2], 0.2);
}

// The viscosity limiter (Borrow et al. 2022): with the Cullen-Dehnen switch
// alpha_u stays below alpha_u_max (1 - alpha_visc / alpha_max), so a
// particle in a shock, where viscosity heats, does not also conduct; the
// constant-alpha variants detect no shock and leave alpha_u_max. Mutation:
// a ceiling of alpha_u_max for every viscosity leaves the shocked particle at
// the unlimited 0.5 and fails the first check.
TEST(Conduction, SwitchStaysBelowTheShareTheViscosityLeaves) {
  const double h = 0.1, v_sig = 2.0, tau = h / (0.1 * v_sig);
  ParticleStore<1> s;
  s.resize(3, true);
  for (std::size_t i = 0; i < 3; ++i) {
    s.type[i] = ParticleType::Gas;
    s.alpha_cond[i] = 0.0;
    s.alpha_cond_source[i] = 1.0;  // alone it relaxes to S tau = 0.5
    s.h[i] = h;
    s.v_sig[i] = v_sig;
  }
  s.alpha_visc = {0.8, 0.2, 1.0};  // of alpha_max = 1: ceilings 0.2, 0.8, 0
  const double dt[3] = {100 * tau, 100 * tau, 100 * tau};
  HydroParams p = conduction_params<1>();
  p.viscosity = "cullen-dehnen";
  make_hydro_solver<1>(p)->advance_switches(s, dt);
  EXPECT_NEAR(s.alpha_cond[0], 0.2, 1e-12);
  EXPECT_NEAR(s.alpha_cond[1], 0.5, 1e-12);
  EXPECT_EQ(s.alpha_cond[2], 0.0);
  for (const char* v : {"balsara", "constant"}) {
    ParticleStore<1> t = s;
    t.alpha_cond = {0.0, 0.0, 0.0};
    t.alpha_visc = {0.8, 0.8, 0.8};
    HydroParams q = conduction_params<1>();
    q.viscosity = v;
    make_hydro_solver<1>(q)->advance_switches(t, dt);
    EXPECT_NEAR(t.alpha_cond[0], 0.5, 1e-12) << v;
  }
}

TEST(Conduction, InertForGasWithoutEvolvedEntropy) {
  // Isothermal and barotropic gas have no thermal energy of their own to
  // conduct: price08 (the default) builds the scheme without conduction
  // there, so it has no switch to advance. Mutation: instantiating
  // Price08Conduction for every EOS makes has_switches() true.
  for (const char* eos : {"isothermal", "barotropic"}) {
    HydroParams p = conduction_params<3>();
    p.eos = eos;
    EXPECT_FALSE(make_hydro_solver<3>(p)->has_switches()) << eos;
  }
  HydroParams p = conduction_params<3>();
  EXPECT_TRUE(make_hydro_solver<3>(p)->has_switches());
  p.conduction = "wadsley";
  EXPECT_THROW(make_hydro_solver<3>(p), InputError);
}

TEST(Conduction, ThreadCountDoesNotChangeResults) {
  const Box<3> box = Box<3>::cubic(1.0);
  auto s1 = conducting_gas<3>(3000, 21);
  auto s2 = s1;
  const int nt = omp_get_max_threads();
  omp_set_num_threads(1);
  hydro_step(s1, box, conduction_params<3>());
  omp_set_num_threads(2);
  hydro_step(s2, box, conduction_params<3>());
  omp_set_num_threads(nt);
  for (std::size_t i = 0; i < s1.size(); ++i) {
    ASSERT_EQ(s1.dentropy_dt[i], s2.dentropy_dt[i]);
    ASSERT_EQ(s1.alpha_cond_source[i], s2.alpha_cond_source[i]);
  }
}

}  // namespace
}  // namespace virial::sph
