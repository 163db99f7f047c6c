// Boss-Bodenheimer cloud: mass, radius, rotation, the m = 2 amplitude, units.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "ics/boss_bodenheimer.hpp"

using namespace virial;
using namespace virial::ics;

TEST(BossBodenheimer, AzimuthMapping) {
  // phi + (A/2) sin 2 phi = phi0, and the mapping is monotonic.
  for (double phi0 = -3.1; phi0 < 3.1; phi0 += 0.1) {
    const double phi = perturbed_azimuth(phi0, 0.1);
    EXPECT_NEAR(phi + 0.05 * std::sin(2 * phi), phi0, 1e-14);
  }
  EXPECT_NEAR(perturbed_azimuth(std::numbers::pi / 2, 0.1), std::numbers::pi / 2, 1e-15);
}

TEST(BossBodenheimer, MassRadiusRotationPerturbation) {
  BossBodenheimerOptions o;
  o.n = 20000;
  const auto ic = boss_bodenheimer(o);
  const auto& s = ic.store;
  const UnitSystem& u = kBossBodenheimerUnits;
  double m = 0, r_max = 0, c2 = 0, s2 = 0;
  Vec<3> L = Vec<3>::Zero();
  double I_zz = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    m += s.mass[i];
    r_max = std::max(r_max, s.pos[i].norm());
    const Vec<3>& x = s.pos[i];
    L += s.mass[i] * x.cross(s.vel[i]);
    I_zz += s.mass[i] * (x[0] * x[0] + x[1] * x[1]);
    const double phi = std::atan2(x[1], x[0]);
    c2 += s.mass[i] * std::cos(2 * phi);
    s2 += s.mass[i] * std::sin(2 * phi);
    EXPECT_NEAR(s.vel[i][2], 0.0, 0.0);
  }
  EXPECT_NEAR(m * u.mass_in_g, 1.989e33, 1e-12 * 1.989e33);
  // The outermost lattice point lies within a spacing of R (measured 4.97e16 cm).
  EXPECT_LT(r_max * u.length_in_cm, 5e16);
  EXPECT_GT(r_max * u.length_in_cm, 4.9e16);
  // Solid body: L_z / I_zz = Omega exactly (each particle has v = Omega z x r).
  EXPECT_NEAR(L[2] / I_zz / u.time_in_s(), 7.2e-13, 1e-12 * 7.2e-13);
  EXPECT_NEAR(L[0], 0.0, 1e-12 * L[2]);
  // <cos 2 phi> of rho0 (1 + A cos 2 phi) is A/2 (measured 0.05022 for n = 20000 on the lattice;
  // the margin 0.002 is 4 % of A/2 and fails A = 0.09 or 0.11).
  EXPECT_NEAR(c2 / m, 0.05, 0.002);
  EXPECT_NEAR(s2 / m, 0.0, 0.002);
  // Isothermal sound speed: P / rho = c_s^2 = (gamma - 1) u.
  const double cs = std::sqrt((o.gamma - 1) * s.u[0]) * u.velocity_in_cm_per_s;
  EXPECT_NEAR(cs, 1.66e4, 1e-9 * 1.66e4);
  // The mean density in cgs: 1 Msun / (4/3 pi (5e16 cm)^3) = 3.80e-18 g/cm^3.
  const double rho0_cgs = s.rho[0] /
                          (1 + 0.1 * std::cos(2 * std::atan2(s.pos[0][1], s.pos[0][0]))) *
                          u.to_cgs({-3, 1, 0});
  EXPECT_NEAR(rho0_cgs, 3.7987e-18, 1e-4 * 3.8e-18);  // measured 3.79871e-18
}
