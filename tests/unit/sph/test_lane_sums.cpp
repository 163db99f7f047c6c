// The sums in lanes (src/sph/neighbour_sums.hpp, src/sph/pair_sums.hpp)
// against plain one-by-one sums of the same kernel and pair terms: the
// padding must add exact zeros and the entries beyond h nothing at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sph/neighbour_sums.hpp"
#include "sph/pair_sums.hpp"

namespace virial::sph {
namespace {

// A list of n random neighbours of a particle at the origin, r up to 1.3 h
// (so a quarter lie beyond h), self first at r = 0, with random velocities.
template <int Dim>
NeighbourList<Dim> random_list(std::size_t n, double h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  NeighbourList<Dim> nl;
  nl.reserve(n);
  for (std::size_t e = 0; e < n; ++e) {
    Vec<Dim> dx;
    do {
      for (int d = 0; d < Dim; ++d) dx[d] = 1.3 * h * u(rng);
    } while (dx.norm() > 1.3 * h);
    if (e == 0) dx.setZero();
    nl.r[e] = dx.squaredNorm();
    nl.m[e] = 1.0 + 0.5 * u(rng);
    nl.j[e] = static_cast<std::uint32_t>(e);
    for (int d = 0; d < Dim; ++d) nl.dx[d][e] = dx[d];
  }
  nl.finish(n);
  for (std::size_t e = 0; e < nl.padded; ++e) {
    const bool real = e < nl.n;
    for (int d = 0; d < Dim; ++d) nl.dv[d][e] = real ? u(rng) : 0.0;
    nl.sign[e] = real ? (u(rng) > 0 ? 1.0 : -1.0) : 0.0;
  }
  nl.staged = true;
  return nl;
}

template <int Dim>
void density_and_velocity_sums_match_one_by_one() {
  using K = QuinticSpline<Dim>;
  const double h = 0.7;
  // 37 entries: four full blocks of lanes and five padding entries.
  const NeighbourList<Dim> nl = random_list<Dim>(37, h, 11 + Dim);
  ASSERT_EQ(nl.padded, 40u);
  double rho = 0, drho = 0, sign_w = 0;
  int within = 0, distinct = 0;
  std::array<double, Dim * Dim> grad{};
  for (std::size_t e = 0; e < nl.n; ++e) {
    const double r = nl.r[e];
    if (r >= h) continue;
    ++within;
    distinct += r > 0;
    rho += nl.m[e] * K::W(r, h);
    drho += nl.m[e] * K::dW_dh(r, h);
    sign_w += nl.sign[e] * nl.m[e] * K::W(r, h);
    if (r == 0) continue;
    const double g = nl.m[e] * K::dW_dr(r, h) / r;
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) grad[a * Dim + b] += g * nl.dv[a][e] * nl.dx[b][e];
  }
  const DensitySums ds = density_sums<K>(nl, h);
  VelocitySums vs;
  ShearSums<Dim> ss;
  const DensitySums dv = density_and_velocity_sums<K>(nl, h, vs, ss);
  // Measured: relative differences of 0 to 4.4e-16 (the summation order);
  // one padding entry or one neighbour beyond h counted would be ~1e-2.
  for (const DensitySums& s : {ds, dv}) {
    EXPECT_EQ(s.n_within, within);
    EXPECT_EQ(s.n_distinct, distinct);
    EXPECT_NEAR(s.rho, rho, 1e-13 * rho);
    EXPECT_NEAR(s.drho_dh, drho, 1e-13 * std::abs(drho));
  }
  EXPECT_NEAR(ss.sign_w * K::w_norm(1.0 / h), sign_w, 1e-13 * rho);
  double scale = 0;
  for (double g : grad) scale = std::max(scale, std::abs(g));
  for (int c = 0; c < Dim * Dim; ++c) EXPECT_NEAR(ss.grad[c], grad[c], 1e-13 * scale) << c;
  double trace = 0;
  for (int a = 0; a < Dim; ++a) trace += grad[a * Dim + a];
  EXPECT_NEAR(vs.div, trace, 1e-13 * scale);
  if constexpr (Dim == 3) {
    EXPECT_NEAR(vs.curl.x(), grad[5] - grad[7], 1e-13 * scale);
    EXPECT_NEAR(vs.curl.y(), grad[6] - grad[2], 1e-13 * scale);
  }
  if constexpr (Dim >= 2) {
    EXPECT_NEAR(vs.curl.z(), grad[1] - grad[Dim], 1e-13 * scale);
  }
  std::printf("lane sums %dD: rho %.2g, drho/dh %.2g, grad %.2g (relative)\n", Dim,
              std::abs(ds.rho / rho - 1), std::abs(ds.drho_dh / drho - 1),
              std::abs(ss.grad[0] - grad[0]) / scale);
}

TEST(LaneSums, DensityAndVelocitySumsMatchOneByOne1D) {
  density_and_velocity_sums_match_one_by_one<1>();
}
TEST(LaneSums, DensityAndVelocitySumsMatchOneByOne2D) {
  density_and_velocity_sums_match_one_by_one<2>();
}
TEST(LaneSums, DensityAndVelocitySumsMatchOneByOne3D) {
  density_and_velocity_sums_match_one_by_one<3>();
}

TEST(LaneSums, AnEmptyListSumsToZero) {
  NeighbourList<3> nl;
  nl.reserve(0);
  nl.finish(0);
  const DensitySums s = density_sums<QuinticSpline<3>>(nl, 1.0);
  EXPECT_EQ(s.rho, 0.0);
  EXPECT_EQ(s.n_within, 0);
}

TEST(LaneSums, PairSumsMatchHydroPairOneByOne) {
  using K = QuinticSpline<3>;
  const CullenDehnenViscosity visc{};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const HydroState a = make_hydro_state<K>(0.6, 2.0, 0.3, 1.1, 0.4);
  const double u_a = 1.5, alpha_a = 0.3, fac_mu = 1.0;
  // 21 pairs within max(h_a, h_b): two blocks of lanes and three padding pairs.
  const std::size_t n = 21;
  PairList<3> pl;
  pl.reserve(n);
  std::vector<HydroState> b(n);
  for (std::size_t k = 0; k < n; ++k) {
    b[k] = make_hydro_state<K>(0.7 + 0.2 * u(rng), 2.0 + u(rng), 0.3 + 0.1 * u(rng),
                               1.0 + 0.2 * u(rng), 0.5 + 0.4 * u(rng));
    Vec3 dx;
    do {
      for (int d = 0; d < 3; ++d) dx[d] = 0.6 * u(rng);
    } while (dx.norm() >= std::max(a.h, b[k].h) || dx.norm() == 0);
    for (int d = 0; d < 3; ++d) {
      pl.dx[d][k] = dx[d];
      pl.dv[d][k] = u(rng);
    }
    pl.set_state(k, 1.0 + 0.3 * u(rng), b[k]);
    pl.u[k] = 1.5 + u(rng);
    pl.alpha_cond[k] = 0.5 + 0.5 * u(rng);
  }
  pl.finish(n, a.h, u_a);
  ASSERT_EQ(pl.padded, 24u);
  Vec3 acc = Vec3::Zero();
  double dA = 0, vsig = a.c, du = 0, lap = 0;
  for (std::size_t k = 0; k < n; ++k) {
    Vec3 dx, dv;
    for (int d = 0; d < 3; ++d) {
      dx[d] = pl.dx[d][k];
      dv[d] = pl.dv[d][k];
    }
    const double r = dx.norm(), w = dv.dot(dx) / r;
    const PairTerms pt = hydro_pair<K>(a, b[k], r, fac_mu * w, visc);
    acc -= (pl.m[k] * pt.s / r) * dx;
    dA += pl.m[k] * pt.visc * w;
    vsig = std::max(vsig, pt.v_sig);
    const double du_ab = u_a - pl.u[k];
    du += pl.m[k] * du_ab *
          Price08Conduction::pair_coefficient(alpha_a, pl.alpha_cond[k], w, pt.dw_a, pt.dw_b, a.rho,
                                              b[k].rho);
    lap += Price08Conduction::laplacian_term(pl.m[k], b[k].rho, du_ab, pt.dw_a, r);
  }
  const PairSums<3> s = hydro_pair_sums<K, CullenDehnenViscosity, Price08Conduction, false>(
      a, u_a, alpha_a, pl, fac_mu, visc);
  // Measured: relative differences of 0 to 5.6e-16; a padding pair that added
  // anything, or a pair left out, would move them by ~5 %.
  EXPECT_NEAR((s.acc - acc).norm(), 0.0, 1e-13 * acc.norm());
  EXPECT_NEAR(s.dA, dA, 1e-13 * std::abs(dA));
  EXPECT_NEAR(s.v_sig, vsig, 1e-14 * vsig);  // w's round-off: the lanes fuse dv . dx otherwise
  EXPECT_NEAR(s.du_cond, du, 1e-13 * std::abs(du));
  EXPECT_NEAR(s.lap_u, lap, 1e-13 * std::abs(lap));
  std::printf("pair sums: acc %.2g, dA %.2g, du %.2g, lap u %.2g (relative)\n",
              (s.acc - acc).norm() / acc.norm(), std::abs(s.dA / dA - 1),
              std::abs(s.du_cond / du - 1), std::abs(s.lap_u / lap - 1));
}

}  // namespace
}  // namespace virial::sph
