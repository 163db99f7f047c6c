// Sedov: exact energy sum, deposit around the centre, background state.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/errors.hpp"
#include "ics/sedov.hpp"

using namespace virial;
using namespace virial::ics;

namespace {

double thermal_energy(const ParticleStore<3>& s) {
  long double e = 0;
  for (std::size_t i = 0; i < s.size(); ++i) e += static_cast<long double>(s.mass[i]) * s.u[i];
  return static_cast<double>(e);
}

}  // namespace

TEST(IcsSedov, EnergySumIsExact) {
  SedovOptions o;
  o.n = 32768;
  const auto ic = sedov(o);
  const auto& s = ic.store;
  ASSERT_EQ(s.size(), 32768u);
  const double u_bg = 1e-6 / (2.0 / 3.0);
  EXPECT_NEAR(thermal_energy(s), 1.0 + u_bg * 1.0, 1e-13);
  std::set<std::uint64_t> ids(s.id.begin(), s.id.end());
  EXPECT_EQ(ids.size(), s.size());
  // heated particles lie within h of the centre and number about N_ngb
  const double m = s.mass[0];
  const double h = std::cbrt(50 * m / (4 * M_PI / 3));
  std::size_t heated = 0;
  double u_max = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_DOUBLE_EQ(s.mass[i], 1.0 / 32768);
    EXPECT_DOUBLE_EQ(s.rho[i], 1.0);
    const double r = (s.pos[i] - Vec<3>::Constant(0.5)).norm();
    if (s.u[i] > u_bg * (1 + 1e-9)) {
      ++heated;
      EXPECT_LT(r, h);
    } else {
      EXPECT_GE(r, h * (1 - 1e-12));
      EXPECT_DOUBLE_EQ(s.u[i], u_bg);
    }
    u_max = std::max(u_max, s.u[i]);
    EXPECT_NEAR(s.entropy[i], (2.0 / 3.0) * s.u[i], 1e-12 * s.u[i]);  // rho = 1
  }
  EXPECT_GT(heated, 25u);
  EXPECT_LT(heated, 100u);
  // the 8 particles nearest the centre (a cell corner) share the largest u
  std::size_t at_max = 0;
  for (double u : s.u) at_max += (u > u_max * (1 - 1e-12));
  EXPECT_EQ(at_max, 8u);
}

TEST(IcsSedov, OptionsAndGlass) {
  SedovOptions o;
  o.n = 4000;
  o.box = 2.0;
  o.rho = 2.0;
  o.energy = 3.0;
  o.p_background = 1e-5;
  o.gamma = 1.4;
  o.glass = true;
  o.n_ngb = 40;
  const auto ic = sedov(o);
  ASSERT_EQ(ic.store.size(), 4000u);
  const double u_bg = 1e-5 / (0.4 * 2.0);
  const double mass_total = 2.0 * 8.0;
  EXPECT_NEAR(thermal_energy(ic.store), 3.0 + u_bg * mass_total, 1e-12 * 3.0);
  EXPECT_DOUBLE_EQ(ic.box.size[0], 2.0);
  EXPECT_THROW(([&] {
                 auto b = o;
                 b.energy = 0;
                 sedov(b);
               })(),
               InputError);
  EXPECT_THROW(([&] {
                 auto b = o;
                 b.p_background = -1;
                 sedov(b);
               })(),
               InputError);
  EXPECT_THROW(([&] {
                 auto b = o;
                 b.n_ngb = 0;
                 sedov(b);
               })(),
               InputError);
}
