// The magnetised set-ups against their analytic definitions, SPH-free:
// Brio-Wu states, Orszag-Tang energies, the field loop's |B| and curl, and
// the field of a given mass-to-flux ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "ics/brio_wu.hpp"
#include "ics/cloud_field.hpp"
#include "ics/field_loop.hpp"
#include "ics/orszag_tang.hpp"
#include "ics/sod.hpp"

using namespace virial;
using namespace virial::ics;

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

TEST(BrioWu, StatesOnEachSideOfTheInterfaces) {
  const auto ic = brio_wu<3>(BrioWuOptions{.n = 5000});
  const auto& s = ic.store;
  ASSERT_TRUE(s.holds(FieldGroup::Magnetic));
  ASSERT_TRUE(ic.box.periodic);
  EXPECT_DOUBLE_EQ(ic.box.size[0], 2.0);
  EXPECT_DOUBLE_EQ(ic.gamma, 2.0);
  std::size_t n_left = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool left = s.pos[i][0] < 1.0;
    n_left += left;
    const double rho = left ? 1.0 : 0.125, p = left ? 1.0 : 0.1, by = left ? 1.0 : -1.0;
    EXPECT_DOUBLE_EQ(s.rho[i], rho);
    EXPECT_NEAR(s.pressure[i], p, 1e-14);
    EXPECT_NEAR(s.u[i], p / ((2.0 - 1) * rho), 1e-14);  // gamma = 2
    EXPECT_EQ(s.b_field[i], Vec<3>(0.75, by, 0.0)) << "particle " << i << " x " << s.pos[i][0];
    EXPECT_EQ(s.vel[i], Vec<3>::Zero());
    EXPECT_EQ(s.id[i], i + 1);
  }
  EXPECT_EQ(n_left, 8 * (s.size() - n_left));  // equal masses, density ratio 8
}

TEST(BrioWu, SharesTheSodLayoutAndRefusesBadOptions) {
  BrioWuOptions b;
  b.n = 5000;
  SodOptions so;
  so.n = 5000;
  const auto bw = brio_wu<3>(b);
  const auto sod3 = sod<3>(so);
  ASSERT_EQ(bw.store.size(), sod3.store.size());
  for (std::size_t i = 0; i < bw.store.size(); ++i) {
    EXPECT_EQ(bw.store.pos[i], sod3.store.pos[i]);
    EXPECT_EQ(bw.store.mass[i], sod3.store.mass[i]);
  }
  EXPECT_EQ(bw.box.size, sod3.box.size);
  b.gamma = 1;
  EXPECT_THROW(brio_wu<3>(b), InputError);
  b.gamma = 2;
  b.n = 3;
  EXPECT_THROW(brio_wu<3>(b), InputError);
  SodOptions flat;
  EXPECT_THROW(sod<2>(flat), InputError);  // the shared layout keeps sod's 2D refusal
}

TEST(OrszagTang, FieldVelocityAndTheirEnergies) {
  OrszagTangOptions o;
  o.n = 4096;  // 64^2
  const auto ic = orszag_tang(o);
  const auto& s = ic.store;
  ASSERT_EQ(s.size(), 4096u);
  ASSERT_TRUE(s.holds(FieldGroup::Magnetic));
  const double b0 = 1 / std::sqrt(4 * kPi);
  const double rho = 25 / (36 * kPi), p = 5 / (12 * kPi);
  double e_mag = 0, e_kin = 0, mass = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.pos[i][0], y = s.pos[i][1];
    EXPECT_NEAR(s.b_field[i][0], -b0 * std::sin(2 * kPi * y), 1e-15);
    EXPECT_NEAR(s.b_field[i][1], b0 * std::sin(4 * kPi * x), 1e-15);
    EXPECT_NEAR(s.vel[i][0], -std::sin(2 * kPi * y), 1e-15);
    EXPECT_NEAR(s.vel[i][1], std::sin(2 * kPi * x), 1e-15);
    EXPECT_DOUBLE_EQ(s.rho[i], rho);
    EXPECT_NEAR(s.pressure[i], p, 1e-15);
    e_mag += s.mass[i] / s.rho[i] * 0.5 * s.b_field[i].squaredNorm();
    e_kin += 0.5 * s.mass[i] * s.vel[i].squaredNorm();
    mass += s.mass[i];
  }
  // Integrals over the unit box: E_mag = B0^2 (1/2 + 1/2) / 2 = 1 / (8 pi),
  // E_kin = rho / 2, M = rho. The lattice sums are exact for k = 64 (k does
  // not divide 2 or 4) up to the round-off of 4096 terms: measured 9e-16
  // (E_mag) and 1.0e-13 (M) relative, bound 1e-12 relative.
  std::printf("orszag-tang 64^2: E_mag %.17g (1/(8 pi) %.17g), E_kin %.17g\n", e_mag, 1 / (8 * kPi),
              e_kin);
  EXPECT_NEAR(e_mag, 1 / (8 * kPi), 1e-12 / (8 * kPi));
  EXPECT_NEAR(e_kin, rho / 2, 1e-12 * rho);
  EXPECT_NEAR(mass, rho, 1e-12 * rho);
  o.n = 16;
  EXPECT_THROW(orszag_tang(o), InputError);
}

TEST(FieldLoop, FieldIsTheCurlOfTheLoopPotential) {
  FieldLoopOptions o;
  o.n = 20000;  // 200 x 100
  const auto ic = field_loop<2>(o);
  const auto& s = ic.store;
  ASSERT_EQ(s.size(), 20000u);
  ASSERT_TRUE(s.holds(FieldGroup::Magnetic));
  EXPECT_EQ(ic.box.size, Vec<2>(2.0, 1.0));
  const Vec<2> centre(1.0, 0.5);
  const double a0 = 1e-3, radius = 0.3;
  // A_z = A0 (R - r) inside, 0 outside, written out here on its own.
  const auto a_z = [&](const Vec<2>& x) {
    const double r = (x - centre).norm();
    return r < radius ? a0 * (radius - r) : 0.0;
  };
  std::size_t inside = 0;
  double e_mag = 0, max_curl_error = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec<2> d = s.pos[i] - centre;
    const double r = d.norm();
    const Vec3& b = s.b_field[i];
    EXPECT_EQ(s.vel[i], Vec<2>(2.0, 1.0));
    EXPECT_DOUBLE_EQ(s.rho[i], 1.0);
    EXPECT_NEAR(s.pressure[i], 1.0, 1e-15);
    e_mag += s.mass[i] / s.rho[i] * 0.5 * b.squaredNorm();
    if (r >= radius) {
      EXPECT_EQ(b, Vec3::Zero()) << "r = " << r;
      continue;
    }
    ++inside;
    EXPECT_NEAR(b.norm(), a0, 1e-18) << "r = " << r;
    // B = curl(A_z e_z) = (dA_z/dy, -dA_z/dx), central differences away
    // from the centre and the edge (A_z is linear in r there: error ~h^2 / r).
    if (r > 0.02 && r < radius - 0.02) {
      const double h = 1e-5;
      const Vec<2> ex(h, 0), ey(0, h);
      const Vec<2> curl((a_z(s.pos[i] + ey) - a_z(s.pos[i] - ey)) / (2 * h),
                        -(a_z(s.pos[i] + ex) - a_z(s.pos[i] - ex)) / (2 * h));
      max_curl_error = std::max(max_curl_error, (curl - b.head<2>()).norm() / a0);
    }
  }
  // Measured: curl error 5.6e-8 A0 (the differences' truncation near r =
  // 0.02), bound 1e-6 A0.
  std::printf("field-loop: %zu inside, max |curl A - B| / A0 = %.3g, E_mag %.6g\n", inside,
              max_curl_error, e_mag);
  EXPECT_LT(max_curl_error, 1e-6);
  // E_mag = pi R^2 A0^2 / 2 within the lattice's count of cells in the
  // circle: at most the cells the rim crosses, 2 pi R / a of area a^2.
  const double exact = kPi * radius * radius * a0 * a0 / 2;
  const double a = 0.01;
  EXPECT_NEAR(e_mag, exact, 2 * kPi * radius * a * a0 * a0 / 2);
}

TEST(FieldLoop, ThreeDimensionalSlabRepeatsThePlane) {
  FieldLoopOptions o;
  o.n = 12 * 40 * 40;
  const auto flat = field_loop<2>(FieldLoopOptions{.n = 2 * 40 * 40});
  const auto slab = field_loop<3>(o);
  const auto& s = slab.store;
  ASSERT_EQ(s.size(), 6 * flat.store.size());
  ASSERT_TRUE(s.holds(FieldGroup::Magnetic));
  EXPECT_EQ(slab.box.size, Vec<3>(2.0, 1.0, 6.0 / 40));
  // Six copies of the plane (lattice order x fastest, z slowest: layer l
  // holds particles l N_2 to (l + 1) N_2 - 1).
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::size_t j = i % flat.store.size();
    EXPECT_EQ(s.pos[i][0], flat.store.pos[j][0]);
    EXPECT_EQ(s.pos[i][1], flat.store.pos[j][1]);
    EXPECT_EQ(s.b_field[i], Vec<3>(flat.store.b_field[j][0], flat.store.b_field[j][1], 0.0));
    EXPECT_EQ(s.vel[i], Vec<3>(2.0, 1.0, 0.0));
  }
  // The slab is thicker than a kernel's support diameter (2 h = 4.57 a for
  // 50 neighbours), so no particle meets its own periodic image in z.
  EXPECT_LT(2 * s.h[0], slab.box.size[2]);
  EXPECT_THROW(field_loop<1>(o), InputError);
}

TEST(CloudField, PriceAndBateCloudAndCodeUnits) {
  // (M / Phi)_crit = (0.53 / (3 pi)) sqrt(5 / G) = 486.73 g G^-1 cm^-2 (cgs).
  EXPECT_NEAR(critical_mass_to_flux(kNewtonG_cgs), 486.7286, 1e-3);
  // Price & Bate (2007) cloud, M = 1 Msun, R = 4e16 cm, mu = 5:
  // B = M / (5 x 486.73 x pi R^2) = 1.6260e-4 G (162.6 micro-Gauss; the
  // 163 micro-Gauss quoted for their mu = 5 cloud). Bound 0.01 %.
  const double b = gaussian_field_for_mass_to_flux(1.989e33, 4e16, 5, kNewtonG_cgs);
  std::printf("Price & Bate cloud, mu = 5: B = %.6g G\n", b);
  EXPECT_NEAR(b, 1.625953e-4, 1e-8);
  // Code units (G = 1, mu_0 = 1): the critical ratio of Price & Monaghan
  // (2004) and Phantom's sphere set-ups is (2/3) c1 sqrt(5 / pi) = sqrt(4 pi)
  // x the Gaussian one, so B_code = M / (mu (2/3) c1 sqrt(5/pi) pi R^2).
  const double mass = 3, radius = 2, mu = 10;
  const double phantom_form =
      mass / (mu * (2.0 / 3) * 0.53 * std::sqrt(5 / kPi) * kPi * radius * radius);
  EXPECT_NEAR(code_field_for_mass_to_flux(mass, radius, mu, UnitSystem{}), phantom_form,
              1e-14 * phantom_form);
}
