// Density, h iteration, grad-h factor, velocity divergence/curl
// (src/sph/density.hpp), against exact lattice values and O(N^2) sums.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "sph/density.hpp"
#include "sph_test_util.hpp"

namespace virial::sph {
namespace {

using testing::compute_density;
using testing::compute_hydro_forces;
using testing::courant_timestep;
using testing::courant_timesteps;
using testing::update_eos;

using testing::build_tree;
using testing::lattice;
using testing::rho_at;
using testing::test_params;

template <int Dim>
double constraint_residual(const ParticleStore<Dim>& s, std::size_t i, const HydroParams& p) {
  return kVolumeFactor<Dim> * std::pow(s.h[i], Dim) * s.rho[i] / (p.n_ngb * s.mass[i]) - 1.0;
}

// The cubic spline's lattice sum deviates from the continuum by an N_ngb-
// dependent aliasing error (3D: 3.5e-3 at N_ngb = 50, 8e-4 at 58; 1D: 2.6e-3
// at 5, 7e-4 at 7; 2D: 5e-4 at 20; an independent numpy sum gives the same
// figures): the N_ngb below keep it under 1e-3.
template <int Dim>
void lattice_density(int n, double h0, double n_ngb) {
  SCOPED_TRACE("Dim " + std::to_string(Dim));
  const Box<Dim> box = Box<Dim>::cubic(1.0);
  auto s = lattice<Dim>(n, 1.0, h0);
  auto t = build_tree(s, box);
  HydroParams p = test_params<Dim>();
  p.n_ngb = n_ngb;
  const DensityStats st = compute_density(s, t, box, p);
  EXPECT_EQ(st.n_gas, s.size());
  EXPECT_EQ(st.n_capped, 0u);
  EXPECT_EQ(st.n_floored, 0u);
  // Lattice h from the constraint with rho = 1: (N_ngb m / c_D)^(1/D).
  const double h_exact = std::pow(p.n_ngb * s.mass[0] / kVolumeFactor<Dim>, 1.0 / Dim);
  double worst_f = 0;
  for (std::size_t i = 0; i < s.size(); ++i) worst_f = std::max(worst_f, std::abs(s.grad_h[i] - 1));
  std::printf("%dD lattice: max |f - 1| = %.3g, mean neighbours %.1f\n", Dim, worst_f,
              st.mean_neighbours);
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_NEAR(s.rho[i], 1.0, 1e-3) << "i = " << i;
    ASSERT_NEAR(s.h[i] / h_exact, 1.0, 1e-3);
    ASSERT_LT(std::abs(constraint_residual(s, i, p)), 4 * Dim * p.h_tolerance);
    ASSERT_NEAR(s.rho[i], rho_at<CubicSpline<Dim>>(s, box, i, s.h[i]), 1e-12);
    // Measured max |f - 1| = 0.015 (1D, 7 neighbours), 0.004 (2D), 0.020 (3D).
    // Bound 0.05, 2.5 times the largest (on a lattice f - 1 is aliasing only).
    ASSERT_NEAR(s.grad_h[i], 1.0, 0.05);
  }
  EXPECT_GT(st.mean_neighbours, 0.5 * p.n_ngb);
}

TEST(Density, PeriodicLattice1D) {
  lattice_density<1>(200, 0.0, 7);
}
TEST(Density, PeriodicLattice2D) {
  lattice_density<2>(40, 0.3, 20);
}
TEST(Density, PeriodicLattice3D) {
  lattice_density<3>(16, 0.0, 58);
}

// f_i against a central finite difference of the O(N^2) rho(h), on a
// jittered lattice (f != 1), with every kernel.
template <int Dim>
void grad_h_vs_fd(const std::string& kernel) {
  SCOPED_TRACE(kernel + " Dim " + std::to_string(Dim));
  const Box<Dim> box = Box<Dim>::cubic(1.0);
  auto s = lattice<Dim>(Dim == 1 ? 64 : Dim == 2 ? 20 : 9, 1.0, 0.0, 0.8, 7);
  auto t = build_tree(s, box);
  HydroParams p = test_params<Dim>();
  p.kernel = kernel;
  if (kernel != "cubic") p.n_ngb *= 2;
  compute_density(s, t, box, p);
  with_kernel<Dim>(kernel, [&](auto k) {
    using K = decltype(k);
    double max_dev = 0.0;
    for (std::size_t i = 0; i < s.size(); i += 7) {
      const double h = s.h[i], e = 1e-6 * h;
      const double drho = (rho_at<K>(s, box, i, h + e) - rho_at<K>(s, box, i, h - e)) / (2 * e);
      const double f = 1.0 / (1.0 + h * drho / (Dim * s.rho[i]));
      EXPECT_NEAR(s.grad_h[i], f, 1e-6) << "i = " << i;
      max_dev = std::max(max_dev, std::abs(f - 1.0));
    }
    EXPECT_GT(max_dev, 1e-3);  // the jitter makes f differ from 1: the test can fail
  });
}

TEST(Density, GradHFactorMatchesFiniteDifference1D) {
  grad_h_vs_fd<1>("cubic");
}
TEST(Density, GradHFactorMatchesFiniteDifference2D) {
  grad_h_vs_fd<2>("wendland-c2");
}
TEST(Density, GradHFactorMatchesFiniteDifference3D) {
  for (const char* k : {"cubic", "quintic", "wendland-c2", "wendland-c4", "wendland-c6"})
    grad_h_vs_fd<3>(k);
}

// A linear velocity field v = A x (open box, interior particles): div v = tr A,
// |curl v| = |antisymmetric part|.
TEST(Density, VelocityDivergenceAndCurlOfLinearField3D) {
  const Box<3> box = Box<3>::open();
  auto s = lattice<3>(14, 1.0, 0.0);
  Eigen::Matrix3d A;
  A << 0.3, -0.7, 0.2, 0.5, -0.1, 0.4, -0.6, 0.9, 0.6;
  for (std::size_t i = 0; i < s.size(); ++i) s.vel[i] = A * s.pos[i];
  auto t = build_tree(s, box);
  compute_density(s, t, box, test_params<3>());
  const Vec3 curl(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1));
  int checked = 0;
  double worst_div = 0, worst_curl = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec<3> x = s.pos[i];
    if ((x.array() < 0.3).any() || (x.array() > 0.7).any()) continue;
    worst_div = std::max(worst_div, std::abs(s.div_v[i] - A.trace()) / A.norm());
    worst_curl = std::max(worst_curl, std::abs(s.curl_v[i] - curl.norm()) / A.norm());
  }
  std::printf("linear field: max div error %.3g, curl error %.3g (of |A|)\n", worst_div,
              worst_curl);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec<3> x = s.pos[i];
    if ((x.array() < 0.3).any() || (x.array() > 0.7).any()) continue;
    // Measured 1.1e-15 and 1.4e-15 of |A|: exact for a linear field on a
    // lattice interior. Bound 2e-3 also allows a jittered set-up.
    EXPECT_NEAR(s.div_v[i], A.trace(), 2e-3 * A.norm());
    EXPECT_NEAR(s.curl_v[i], curl.norm(), 2e-3 * A.norm());
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(Density, VelocityCurl2DIsScalarRotation) {
  const Box<2> box = Box<2>::cubic(1.0);
  auto s = lattice<2>(40, 1.0, 0.0);
  // Periodic shear flow v_x = sin(2 pi y): curl = -2 pi cos(2 pi y), div = 0.
  const double k = 2.0 * std::numbers::pi;
  for (std::size_t i = 0; i < s.size(); ++i) s.vel[i] = Vec<2>(std::sin(k * s.pos[i][1]), 0.0);
  auto t = build_tree(s, box);
  compute_density(s, t, box, test_params<2>());
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    worst = std::max(worst, std::abs(s.curl_v[i] - std::abs(k * std::cos(k * s.pos[i][1]))) / k);
  std::printf("2D shear: max curl error %.3g k\n", worst);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.div_v[i], 0.0, 1e-10);
    // Measured 0.0063 k, the kernel-smoothing error of a sine with 40
    // particles per wavelength (~(k h)^2 / 10). Bound 0.02 k, three times that.
    EXPECT_NEAR(s.curl_v[i], std::abs(k * std::cos(k * s.pos[i][1])), 0.02 * k);
  }
}

// A dense clump (contrast 1e6) in a sparse periodic background, every h
// starting at the background value: the clump's h must shrink by ~100.
TEST(Density, ConvergesAtDensityContrast1e6) {
  const Box<3> box = Box<3>::cubic(1.0);
  auto bg = lattice<3>(10, 1.0, 0.0);
  const std::size_t nb = bg.size(), nc = 1000;
  ParticleStore<3> s;
  s.resize(nb + nc, true);
  const double m = bg.mass[0];
  for (std::size_t k = 0; k < nb; ++k) testing::set_gas(s, k, bg.pos[k], m, 0.2);
  // Clump: 10^3 lattice of side 0.01 -> number density 1e9 vs 1e3.
  for (std::size_t k = 0; k < nc; ++k) {
    const Vec<3> x(0.5 + 0.001 * (k % 10 + 0.5) - 0.005,
                   0.5 + 0.001 * ((k / 10) % 10 + 0.5) - 0.005,
                   0.5 + 0.001 * (k / 100 + 0.5) - 0.005);
    testing::set_gas(s, nb + k, Vec<3>(x + Vec<3>(0.013, 0.027, 0.041)), m, 0.2);
  }
  auto t = build_tree(s, box);
  HydroParams p = test_params<3>();
  const DensityStats st = compute_density(s, t, box, p);
  EXPECT_EQ(st.n_capped + st.n_floored, 0u);
  EXPECT_LE(st.max_iterations, p.h_max_iterations);
  double rho_max = 0, rho_min = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_LT(std::abs(constraint_residual(s, i, p)), 12 * p.h_tolerance) << "i = " << i;
    ASSERT_NEAR(s.rho[i], rho_at<CubicSpline<3>>(s, box, i, s.h[i]), 1e-10 * s.rho[i]);
    rho_max = std::max(rho_max, s.rho[i]);
    rho_min = std::min(rho_min, s.rho[i]);
  }
  EXPECT_GT(rho_max / rho_min, 3e5);
}

// One particle far from a small cluster (open box): its h must grow until
// N_ngb is met from the cluster.
TEST(Density, IsolatedParticleGrowsToReachNeighbours) {
  const Box<3> box = Box<3>::open();
  auto cl = lattice<3>(5, 0.1, 0.0);
  ParticleStore<3> s;
  s.resize(cl.size() + 1, true);
  for (std::size_t k = 0; k < cl.size(); ++k) testing::set_gas(s, k, cl.pos[k], 1.0, 0.0);
  testing::set_gas(s, cl.size(), Vec<3>(10.0, 0.05, 0.05), 1.0, 0.01);
  const std::uint64_t far_id = s.id[cl.size()];
  auto t = build_tree(s, box);
  HydroParams p = test_params<3>();
  p.n_ngb = 40;
  const DensityStats st = compute_density(s, t, box, p);
  EXPECT_EQ(st.n_capped, 0u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_LT(std::abs(constraint_residual(s, i, p)), 12 * p.h_tolerance);
    if (s.id[i] == far_id) {
      EXPECT_GT(s.h[i], 9.9);
      EXPECT_NEAR(s.rho[i], rho_at<CubicSpline<3>>(s, box, i, s.h[i]), 1e-12 * s.rho[i]);
    }
  }
}

// The only gas particle in an open box: capped at its previous h; in a
// periodic box: capped just below L/2. rho is then the self term.
TEST(Density, LoneParticleIsCapped) {
  for (bool periodic : {false, true}) {
    const Box<2> box = periodic ? Box<2>::cubic(2.0) : Box<2>::open();
    ParticleStore<2> s;
    s.resize(1, true);
    testing::set_gas(s, 0, Vec<2>(0.3, 0.4), 2.0, 0.25);
    auto t = build_tree(s, box);
    const DensityStats st = compute_density(s, t, box, test_params<2>());
    EXPECT_EQ(st.n_capped, 1u);
    const double h_expect = periodic ? 1.0 : 0.25;
    EXPECT_NEAR(s.h[0], h_expect, 1e-5);
    EXPECT_DOUBLE_EQ(s.rho[0], 2.0 * CubicSpline<2>::W(0.0, s.h[0]));
    EXPECT_TRUE(std::isfinite(s.grad_h[0]));
  }
}

// k particles at one position inside a periodic lattice background.
void coincident(int k, bool expect_floor) {
  SCOPED_TRACE("coincident " + std::to_string(k));
  const Box<3> box = Box<3>::cubic(1.0);
  auto bg = lattice<3>(8, 1.0, 0.0);
  ParticleStore<3> s;
  s.resize(bg.size() + k, true);
  for (std::size_t j = 0; j < bg.size(); ++j) testing::set_gas(s, j, bg.pos[j], bg.mass[0], 0.0);
  const Vec<3> x0(0.51, 0.52, 0.53);
  for (int j = 0; j < k; ++j) testing::set_gas(s, bg.size() + j, x0, bg.mass[0], 0.0);
  auto t = build_tree(s, box);
  HydroParams p = test_params<3>();
  const DensityStats st = compute_density(s, t, box, p);
  EXPECT_EQ(st.n_floored, expect_floor ? std::size_t(k) : 0u);
  // At the floor only the k coincident particles lie inside h: rho = k m W(0, h)
  // and h / (D rho) d rho / d h = -1, so the grad-h bracket is 0 and f is
  // clamped (f = 10) for exactly those k; with 3 coincident particles their h
  // reaches the background and f stays unclamped.
  EXPECT_EQ(st.n_grad_h_clamped, expect_floor ? std::size_t(k) : 0u);
  double r1 = 1e300;  // nearest background particle
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double r = box.separation(s.pos[j], x0).norm();
    if (r > 0) r1 = std::min(r1, r);
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_TRUE(std::isfinite(s.rho[i]) && std::isfinite(s.h[i]) && std::isfinite(s.grad_h[i]));
    ASSERT_NEAR(s.rho[i], rho_at<CubicSpline<3>>(s, box, i, s.h[i]), 1e-10 * s.rho[i]);
    const bool at_x0 = box.separation(s.pos[i], x0).norm() == 0.0;
    if (at_x0 && expect_floor) {
      EXPECT_DOUBLE_EQ(s.h[i], r1);
    } else {
      EXPECT_LT(std::abs(constraint_residual(s, i, p)), 12 * p.h_tolerance);
    }
  }
}

TEST(Density, TenParticlesAtOnePositionHitTheFloor) {
  coincident(10, true);
}
TEST(Density, ThreeParticlesAtOnePositionConverge) {
  coincident(3, false);
}

TEST(Density, NonGasParticlesAreIgnored) {
  const Box<2> box = Box<2>::cubic(1.0);
  auto gas = lattice<2>(20, 1.0, 0.0, 0.5, 3);
  auto t0 = build_tree(gas, box);
  compute_density(gas, t0, box, test_params<2>());
  ParticleStore<2> s;
  s.resize(gas.size() + 50, true);
  std::map<std::uint64_t, double> rho_gas_only;
  for (std::size_t j = 0; j < gas.size(); ++j) {
    testing::set_gas(s, j, gas.pos[j], gas.mass[j], 0);
    s.id[j] = gas.id[j];
    rho_gas_only[gas.id[j]] = gas.rho[j];
  }
  for (std::size_t j = 0; j < 50; ++j) {
    testing::set_gas(s, gas.size() + j, Vec<2>(0.02 * j, 0.5), 100.0, -1.0);
    s.type[gas.size() + j] = ParticleType::Collisionless;
  }
  auto t = build_tree(s, box);
  const DensityStats st = compute_density(s, t, box, test_params<2>());
  EXPECT_EQ(st.n_gas, gas.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != ParticleType::Gas) {
      EXPECT_EQ(s.h[i], -1.0);
      continue;
    }
    ASSERT_NEAR(s.rho[i], rho_gas_only.at(s.id[i]), 1e-7);  // h tolerance 1e-8
    ASSERT_NEAR(s.rho[i], rho_at<CubicSpline<2>>(s, box, i, s.h[i]), 1e-12);
  }
}

TEST(Density, NonConvergenceNamesTheParticle) {
  const Box<3> box = Box<3>::cubic(1.0);
  auto s = lattice<3>(8, 1.0, 0.0, 0.5, 5);
  auto t = build_tree(s, box);
  HydroParams p = test_params<3>();
  p.h_max_iterations = 1;
  p.h_tolerance = 1e-15;
  try {
    compute_density(s, t, box, p);
    FAIL() << "no exception";
  } catch (const RuntimeFailure& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("ID "), std::string::npos);
    EXPECT_NE(msg.find("rho = "), std::string::npos);
    EXPECT_NE(msg.find("neighbours"), std::string::npos);
  }
}

TEST(Density, ThreadCountDoesNotChangeResults) {
  const Box<3> box = Box<3>::cubic(1.0);
  auto s1 = testing::random_gas<3>(3000, 1.0, 11);
  auto s2 = s1;
  auto t1 = build_tree(s1, box);
  auto t2 = build_tree(s2, box);
  const int nt = omp_get_max_threads();
  omp_set_num_threads(1);
  compute_density(s1, t1, box, test_params<3>());
  omp_set_num_threads(2);
  compute_density(s2, t2, box, test_params<3>());
  omp_set_num_threads(nt);
  for (std::size_t i = 0; i < s1.size(); ++i) {
    ASSERT_EQ(s1.h[i], s2.h[i]);
    ASSERT_EQ(s1.rho[i], s2.rho[i]);
    ASSERT_EQ(s1.grad_h[i], s2.grad_h[i]);
    ASSERT_EQ(s1.div_v[i], s2.div_v[i]);
    ASSERT_EQ(s1.curl_v[i], s2.curl_v[i]);
  }
}

TEST(Density, MarksTheParticlesWithinHOfTheTargets) {
  // Individual time steps refresh the inactive particles within h of an
  // active one (docs/physics.md §18): the marks must be exactly that set,
  // by the O(N^2) test at the targets' final h, whatever the thread count.
  const Box<3> box = Box<3>::cubic(1.0);
  auto s = testing::random_gas<3>(2000, 1.0, 5);
  auto t = build_tree(s, box);
  compute_density(s, t, box, test_params<3>());
  std::vector<std::uint8_t> active(s.size(), 0);
  for (std::size_t i = 0; i < s.size(); i += 37) active[i] = 1;  // 55 targets, spread out
  const auto solver = make_hydro_solver<3>(test_params<3>());
  std::vector<std::vector<std::uint8_t>> marks;
  const int nt = omp_get_max_threads();
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    marks.emplace_back(s.size(), 0);
    solver->density(s, t, box, active, marks.back());
  }
  omp_set_num_threads(nt);
  std::size_t marked = 0, wrong = 0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    bool near = false;
    for (std::size_t i = 0; i < s.size() && !near; ++i)
      near = active[i] && box.separation(s.pos[i], s.pos[j]).norm() < s.h[i];
    marked += near;
    wrong += marks[0][j] != near || marks[1][j] != marks[0][j];
  }
  std::printf("%zu of %zu particles within h of a target\n", marked, s.size());
  // Measured 1556 of 2000 (55 x ~50 neighbours, overlapping): a test with
  // none or all marked would not tell marks from no marks.
  EXPECT_GT(marked, 1000u);
  EXPECT_LT(marked, 1900u);
  EXPECT_EQ(wrong, 0u) << "particles marked other than within h of a target";
}

}  // namespace
}  // namespace virial::sph
