// Hydro forces (src/sph/forces.hpp): pair antisymmetry, momentum and energy
// conservation to round-off, an independent O(N^2) reference, a uniform
// lattice at rest, thread-count independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "sph/density.hpp"
#include "sph/eos.hpp"
#include "sph/forces.hpp"
#include "sph/timestep.hpp"
#include "sph_test_util.hpp"

namespace virial::sph {
namespace {

using testing::compute_density;
using testing::compute_hydro_forces;
using testing::courant_timestep;
using testing::courant_timesteps;
using testing::update_eos;

using testing::build_tree;
using testing::test_params;

//! Density, EOS, h_max update and forces: what the integrator does per step.
template <int Dim>
void hydro_step(ParticleStore<Dim>& s, const Box<Dim>& box, const HydroParams& p) {
  auto t = build_tree(s, box);
  compute_density(s, t, box, p);
  update_eos(s, p);
  tree::update_h_max(t, s);
  compute_hydro_forces(s, t, box, p);
}

//! Independent O(N^2) evaluation of docs/physics.md §5-6 (momentum, viscosity, dA/dt) and
//! of the pressure part of du/dt = f_i P_i / rho_i^2 sum_j m_j v_ij . grad_i W(h_i).
template <Kernel K, int Dim>
struct Reference {
  std::vector<Vec<Dim>> acc;
  std::vector<double> dA, du_pressure, du_visc, v_sig;
  Reference(const ParticleStore<Dim>& s, const Box<Dim>& box, const HydroParams& p) {
    const std::size_t n = s.size();
    acc.assign(n, Vec<Dim>::Zero());
    dA.assign(n, 0.0);
    du_pressure.assign(n, 0.0);
    du_visc.assign(n, 0.0);
    v_sig.assign(n, 0.0);
    const double g = p.gamma;
    auto c = [&](std::size_t i) { return std::sqrt(g * s.pressure[i] / s.rho[i]); };
    auto fb = [&](std::size_t i) {
      if (p.viscosity == "constant") return 1.0;
      const double a = std::abs(s.div_v[i]);
      return a / (a + std::abs(s.curl_v[i]) + 1e-4 * c(i) / s.h[i]);
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (s.type[i] != ParticleType::Gas) continue;
      v_sig[i] = c(i);
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i || s.type[j] != ParticleType::Gas) continue;
        const Vec<Dim> x = box.separation(s.pos[i], s.pos[j]);
        const double r = x.norm();
        if (r == 0.0 || r >= std::max(s.h[i], s.h[j])) continue;
        const Vec<Dim> v = s.vel[i] - s.vel[j];
        const Vec<Dim> gi = K::dW_dr(r, s.h[i]) / r * x;
        const Vec<Dim> gj = K::dW_dr(r, s.h[j]) / r * x;
        const Vec<Dim> gbar = 0.5 * (gi + gj);
        const double w = v.dot(x) / r;
        double Pi = 0.0;
        if (w < 0) {
          const double vs = c(i) + c(j) - 3 * w;
          Pi = -0.5 * p.alpha * vs * w / (0.5 * (s.rho[i] + s.rho[j])) * 0.5 * (fb(i) + fb(j));
          v_sig[i] = std::max(v_sig[i], vs);
        } else {
          v_sig[i] = std::max(v_sig[i], c(i) + c(j));
        }
        const double Ai = s.grad_h[i] * s.pressure[i] / (s.rho[i] * s.rho[i]);
        const double Aj = s.grad_h[j] * s.pressure[j] / (s.rho[j] * s.rho[j]);
        acc[i] -= s.mass[j] * (Ai * gi + Aj * gj + Pi * gbar);
        dA[i] += 0.5 * (g - 1) / std::pow(s.rho[i], g - 1) * s.mass[j] * Pi * v.dot(gbar);
        du_pressure[i] += Ai * s.mass[j] * v.dot(gi);
        du_visc[i] += 0.5 * s.mass[j] * Pi * v.dot(gbar);
      }
    }
  }
};

template <int Dim>
ParticleStore<Dim> random_set(std::size_t n, unsigned seed) {
  auto s = testing::random_gas<Dim>(n, 1.0, seed);
  return s;
}

template <int Dim>
void check_against_reference(const std::string& kernel, double alpha) {
  SCOPED_TRACE(kernel + " Dim " + std::to_string(Dim) + " alpha " + std::to_string(alpha));
  const Box<Dim> box = Box<Dim>::cubic(1.0);
  auto s = random_set<Dim>(Dim == 1 ? 300 : Dim == 2 ? 600 : 1200, 17 + Dim);
  HydroParams p = test_params<Dim>();
  p.kernel = kernel;
  p.alpha = alpha;
  hydro_step(s, box, p);
  with_kernel<Dim>(kernel, [&](auto k) {
    const Reference<decltype(k), Dim> ref(s, box, p);
    double amax = 0, dAmax = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      amax = std::max(amax, ref.acc[i].norm());
      dAmax = std::max(dAmax, std::abs(ref.dA[i]));
    }
    for (std::size_t i = 0; i < s.size(); ++i) {
      ASSERT_LT((s.acc[i] - ref.acc[i]).norm(), 1e-12 * amax) << "i = " << i;
      ASSERT_NEAR(s.dentropy_dt[i], ref.dA[i], 1e-12 * dAmax + 1e-300) << "i = " << i;
      ASSERT_NEAR(s.v_sig[i], ref.v_sig[i], 1e-12 * ref.v_sig[i]) << "i = " << i;
    }
    if (alpha > 0) {
      EXPECT_GT(dAmax, 0.0);
    }
  });
}

TEST(HydroForces, MatchesDirectSumReference1D) {
  check_against_reference<1>("cubic", 0.8);
}
TEST(HydroForces, MatchesDirectSumReference2D) {
  check_against_reference<2>("quintic", 0.8);
}
TEST(HydroForces, MatchesDirectSumReference3D) {
  check_against_reference<3>("cubic", 0.8);
  check_against_reference<3>("wendland-c4", 1.0);
}

TEST(HydroForces, PairTermsAreBitwiseSymmetric) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const HydroState a = make_hydro_state<CubicSpline<3>>(u(rng), u(rng), u(rng), u(rng), u(rng));
    const HydroState b = make_hydro_state<CubicSpline<3>>(u(rng), u(rng), u(rng), u(rng), u(rng));
    const double r = u(rng) * std::max(a.h, b.h), w = u(rng) - 0.5;
    const PairTerms ab = hydro_pair<CubicSpline<3>>(a, b, r, w, BalsaraViscosity{0.8});
    const PairTerms ba = hydro_pair<CubicSpline<3>>(b, a, r, w, BalsaraViscosity{0.8});
    ASSERT_EQ(ab.s, ba.s);
    ASSERT_EQ(ab.visc, ba.visc);
    ASSERT_EQ(ab.v_sig, ba.v_sig);
  }
}

// sum m a = 0 to round-off, and d(E_kin + E_int)/dt = 0 to round-off: with
// alpha = 0 from the pressure part alone (a strong test of the grad-h terms),
// with alpha > 0 including the viscous heating from dA/dt.
template <int Dim>
void conservation(double alpha) {
  SCOPED_TRACE("Dim " + std::to_string(Dim) + " alpha " + std::to_string(alpha));
  const Box<Dim> box = Box<Dim>::cubic(1.0);
  auto s = random_set<Dim>(Dim == 1 ? 500 : Dim == 2 ? 1000 : 2000, 5 + Dim);
  HydroParams p = test_params<Dim>();
  p.alpha = alpha;
  hydro_step(s, box, p);
  const Reference<CubicSpline<Dim>, Dim> ref(s, box, p);
  Vec<Dim> mom = Vec<Dim>::Zero();
  double mom_abs = 0, e_dot = 0, e_abs = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    mom += s.mass[i] * s.acc[i];
    mom_abs += s.mass[i] * s.acc[i].norm();
    const double du_visc = std::pow(s.rho[i], p.gamma - 1) / (p.gamma - 1) * s.dentropy_dt[i];
    const double terms[3] = {s.mass[i] * s.vel[i].dot(s.acc[i]), s.mass[i] * ref.du_pressure[i],
                             s.mass[i] * du_visc};
    for (double x : terms) {
      e_dot += x;
      e_abs += std::abs(x);
    }
  }
  EXPECT_LT(mom.norm() / mom_abs, 1e-13);
  EXPECT_LT(std::abs(e_dot) / e_abs, 1e-13);
  // The test can fail: dropping the grad-h factors breaks the energy balance.
  double broken = 0;
  for (std::size_t i = 0; i < s.size(); ++i) broken += s.mass[i] * ref.du_pressure[i] / s.grad_h[i];
  double e_dot_broken = broken;
  for (std::size_t i = 0; i < s.size(); ++i) {
    e_dot_broken += s.mass[i] * s.vel[i].dot(s.acc[i]) +
                    s.mass[i] * std::pow(s.rho[i], p.gamma - 1) / (p.gamma - 1) * s.dentropy_dt[i];
  }
  std::printf("energy balance: %.3g; without grad-h factors %.3g\n", std::abs(e_dot) / e_abs,
              std::abs(e_dot_broken) / e_abs);
  // Measured: balance 1e-17 .. 5e-17 with the grad-h factors, 0.011 .. 0.20
  // without (per kernel). Bound 1e-6, far between the two.
  EXPECT_GT(std::abs(e_dot_broken) / e_abs, 1e-6);
}

TEST(HydroForces, ConservesMomentumAndEnergy1D) {
  conservation<1>(0.0);
  conservation<1>(1.0);
}
TEST(HydroForces, ConservesMomentumAndEnergy2D) {
  conservation<2>(0.0);
  conservation<2>(1.0);
}
TEST(HydroForces, ConservesMomentumAndEnergy3D) {
  conservation<3>(0.0);
  conservation<3>(1.0);
}

TEST(HydroForces, UniformLatticeAtRestFeelsNoForce) {
  const Box<3> box = Box<3>::cubic(1.0);
  auto s = testing::lattice<3>(12, 1.0, 0.0);
  HydroParams p = test_params<3>();
  hydro_step(s, box, p);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double scale = s.pressure[i] / (s.rho[i] * s.h[i]);
    ASSERT_LT(s.acc[i].norm(), 1e-6 * scale) << "i = " << i;
    ASSERT_EQ(s.dentropy_dt[i], 0.0);
  }
}

TEST(HydroForces, NonGasAccelerationIsUntouched) {
  const Box<2> box = Box<2>::cubic(1.0);
  auto s = random_set<2>(500, 9);
  for (std::size_t i = 0; i < 500; i += 5) {
    s.type[i] = ParticleType::Collisionless;
    s.acc[i] = Vec<2>(1.5, -2.5);
  }
  hydro_step(s, box, test_params<2>());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] == ParticleType::Collisionless) {
      ASSERT_EQ(s.acc[i], Vec<2>(1.5, -2.5));
    }
  }
}

TEST(HydroForces, ThreadCountDoesNotChangeResults) {
  const Box<3> box = Box<3>::cubic(1.0);
  auto s1 = random_set<3>(3000, 21);
  auto s2 = s1;
  const int nt = omp_get_max_threads();
  omp_set_num_threads(1);
  hydro_step(s1, box, test_params<3>());
  omp_set_num_threads(2);
  hydro_step(s2, box, test_params<3>());
  omp_set_num_threads(nt);
  for (std::size_t i = 0; i < s1.size(); ++i) {
    ASSERT_EQ(s1.acc[i], s2.acc[i]);
    ASSERT_EQ(s1.dentropy_dt[i], s2.dentropy_dt[i]);
    ASSERT_EQ(s1.v_sig[i], s2.v_sig[i]);
    ASSERT_EQ(s1.force_cost[i], s2.force_cost[i]);  // the decomposition's measured cost
  }
}

TEST(HydroForces, OpenBoxMatchesReference) {
  const Box<3> box = Box<3>::open();
  auto s = random_set<3>(800, 33);
  HydroParams p = test_params<3>();
  hydro_step(s, box, p);
  const Reference<CubicSpline<3>, 3> ref(s, box, p);
  double amax = 0;
  for (auto& a : ref.acc) amax = std::max(amax, a.norm());
  for (std::size_t i = 0; i < s.size(); ++i)
    ASSERT_LT((s.acc[i] - ref.acc[i]).norm(), 1e-12 * amax);
}

TEST(Timestep, CourantIsMinOverGasOfChOverVsig) {
  const Box<3> box = Box<3>::cubic(1.0);
  auto s = random_set<3>(1000, 4);
  s.type[0] = ParticleType::Collisionless;
  HydroParams p = test_params<3>();
  hydro_step(s, box, p);
  std::vector<double> dt(s.size());
  courant_timesteps(s, p, std::span<double>(dt));
  double dt_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != ParticleType::Gas) {
      EXPECT_TRUE(std::isinf(dt[i]));
      continue;
    }
    const double c = std::sqrt(p.gamma * s.pressure[i] / s.rho[i]);
    EXPECT_GE(s.v_sig[i], c);
    EXPECT_DOUBLE_EQ(dt[i], p.courant * s.h[i] / s.v_sig[i]);
    dt_min = std::min(dt_min, dt[i]);
  }
  EXPECT_EQ(courant_timestep(s, p), dt_min);
  EXPECT_DOUBLE_EQ(courant_dt(2.0, 0.5, 4.0, 0.1), 0.05);  // v_sig below c: c is used
  EXPECT_TRUE(std::isinf(courant_dt(1.0, 0.0, 0.0, 0.1)));
}

}  // namespace
}  // namespace virial::sph
