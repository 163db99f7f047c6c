//! The SWIFT-style unit attributes of the Entropy field: A = P / rho^gamma
//! has dimensions L^(D gamma + 2 - D) M^(1 - gamma) t^-2 (3D: L^(3 gamma - 1)
//! M^(1 - gamma) t^-2), so the exponents depend on the gas's gamma,
//! SnapshotMeta::gamma (runs set hydro.gamma, `virial ic` the problem's).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/hdf5_util.hpp"
#include "io/snapshot.hpp"
#include "io_test_util.hpp"

namespace virial::io {
namespace {

using test::random_store;
using test::TempDir;

//! The unit exponents (L, M, t) and cgs factor of a dataset, read back.
struct Units {
  double L, M, t, cgs;
};

Units read_units(const std::string& file, const std::string& dataset) {
  h5::QuietErrors q;
  h5::Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  EXPECT_TRUE(f.valid()) << file;
  h5::Handle ds(H5Dopen2(f.get(), dataset.c_str(), H5P_DEFAULT));
  EXPECT_TRUE(ds.valid()) << dataset;
  const auto one = [&](const char* name) {
    const auto v = h5::read_attr_doubles(ds.get(), name);
    EXPECT_TRUE(v && v->size() == 1) << dataset << " " << name;
    return v && !v->empty() ? (*v)[0] : std::nan("");
  };
  return {one("U_L exponent"), one("U_M exponent"), one("U_t exponent"),
          one("Conversion factor to CGS (not including cosmological corrections)")};
}

// Exponents are sums of a few products of small numbers: exact to round-off.
constexpr double kTol = 1e-12;

template <int Dim>
void expect_entropy_units(const std::string& file, double gamma, const UnitSystem& u) {
  const Units a = read_units(file, "/PartType0/Entropy");
  // The closed form L^(D gamma + 2 - D) M^(1 - gamma) t^-2 ...
  EXPECT_NEAR(a.L, Dim * gamma + 2 - Dim, kTol) << Dim << "D, gamma " << gamma;
  EXPECT_NEAR(a.M, 1 - gamma, kTol);
  EXPECT_NEAR(a.t, -2.0, kTol);
  // ... agrees with P / rho^gamma from the file's own Pressure and Density.
  const Units p = read_units(file, "/PartType0/Pressure");
  const Units rho = read_units(file, "/PartType0/Density");
  EXPECT_NEAR(a.L, p.L - gamma * rho.L, kTol);
  EXPECT_NEAR(a.M, p.M - gamma * rho.M, kTol);
  EXPECT_NEAR(a.t, p.t - gamma * rho.t, kTol);
  // The cgs factor is that of those exponents.
  const double cgs =
      std::pow(u.length_in_cm, a.L) * std::pow(u.mass_in_g, a.M) * std::pow(u.time_in_s(), a.t);
  EXPECT_NEAR(a.cgs / cgs, 1.0, kTol);
  EXPECT_NEAR(a.cgs, p.cgs / std::pow(rho.cgs, gamma), 1e-12 * a.cgs);
}

UnitSystem some_units() {
  UnitSystem u;
  u.length_in_cm = 3.086e21;  // kpc
  u.mass_in_g = 1.989e43;     // 1e10 solar masses
  u.velocity_in_cm_per_s = 1e5;
  return u;
}

TEST(EntropyUnits, FromGammaIn3D) {
  TempDir dir;
  SnapshotMeta meta;
  meta.units = some_units();
  const double gammas[] = {5.0 / 3.0, 1.4};
  const std::string files[] = {dir.file("a.h5"), dir.file("b.h5")};
  for (int k = 0; k < 2; ++k) {
    meta.gamma = gammas[k];
    write_snapshot(files[k], random_store<3>(5, 2, 3), Box<3>::open(), meta);
    expect_entropy_units<3>(files[k], gammas[k], meta.units);
  }
  // 3D, gamma 5/3: L^4 M^(-2/3) t^-2, i.e. L^(3 gamma - 1) M^(1 - gamma) t^-2.
  const Units a = read_units(files[0], "/PartType0/Entropy");
  EXPECT_NEAR(a.L, 4.0, kTol);
  EXPECT_NEAR(a.M, -2.0 / 3.0, kTol);
}

TEST(EntropyUnits, In1DAnd2D) {
  TempDir dir;
  SnapshotMeta meta;
  meta.units = some_units();
  meta.gamma = 1.4;
  write_snapshot(dir.file("a.h5"), random_store<1>(4, 0, 1), Box<1>::cubic(1.0), meta);
  expect_entropy_units<1>(dir.file("a.h5"), 1.4, meta.units);  // L^2.4 M^-0.4 t^-2
  meta.gamma = 5.0 / 3.0;
  write_snapshot(dir.file("b.h5"), random_store<2>(4, 1, 2), Box<2>::open(), meta);
  expect_entropy_units<2>(dir.file("b.h5"), 5.0 / 3.0, meta.units);  // L^(10/3) M^(-2/3) t^-2
}

TEST(EntropyUnits, OtherFieldsDoNotDependOnGamma) {
  TempDir dir;
  SnapshotMeta meta;
  meta.gamma = 1.2;
  write_snapshot(dir.file("a.h5"), random_store<3>(3, 0, 4), Box<3>::open(), meta);
  const Units u = read_units(dir.file("a.h5"), "/PartType0/InternalEnergy");
  EXPECT_EQ(u.L, 2.0);
  EXPECT_EQ(u.M, 0.0);
  EXPECT_EQ(u.t, -2.0);
  const Units p = read_units(dir.file("a.h5"), "/PartType0/Pressure");
  EXPECT_EQ(p.L, -1.0);
  EXPECT_EQ(p.M, 1.0);
}

TEST(EntropyUnits, ReadingRecoversGammaSoACopyKeepsTheUnits) {
  TempDir dir;
  SnapshotMeta meta;
  meta.gamma = 1.4;
  write_snapshot(dir.file("a.h5"), random_store<3>(6, 2, 5), Box<3>::open(), meta);
  const auto in = read_particles<3>(dir.file("a.h5"));
  EXPECT_NEAR(in.meta.gamma, 1.4, kTol);
  write_snapshot(dir.file("b.h5"), in.store, in.box, in.meta);  // as `virial forces` does
  expect_entropy_units<3>(dir.file("b.h5"), 1.4, in.meta.units);
  // No gas, no Entropy: the default stays.
  write_snapshot(dir.file("c.h5"), random_store<3>(0, 4, 6), Box<3>::open(), meta);
  EXPECT_EQ(read_particles<3>(dir.file("c.h5")).meta.gamma, SnapshotMeta{}.gamma);
}

}  // namespace
}  // namespace virial::io
