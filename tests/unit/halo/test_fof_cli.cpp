// `virial fof` end to end: the catalogue's names, units and order on a
// cosmological file with two halos, and exit status 2 for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "../cli_fixture.hpp"
#include "io/hdf5_util.hpp"
#include "io/snapshot.hpp"

using namespace virial;
namespace fs = std::filesystem;

namespace {

class FofCli : public virial::cli_test::CliTest {
 protected:
  FofCli() : CliTest("fof") {}
};

//! Writes a cosmological box (GADGET units, a = 0.5) of side 10000 kpc/h: a
//! uniform background plus two clumps of 2000 and 1000 particles, the larger
//! one across the corner; velocities (Velocities = sqrt(a) dx/dt) 10 km/s.
void write_box(const std::string& path, bool cosmological) {
  std::mt19937_64 g(3);
  const auto u = [&] { return double(g() >> 11) * 0x1.0p-53; };
  const auto normal = [&] { return std::sqrt(-2 * std::log(1 - u())) * std::cos(2 * M_PI * u()); };
  const double L = 10000;
  std::vector<Vec<3>> x;
  for (int i = 0; i < 2000; ++i) x.push_back(Vec<3>(normal(), normal(), normal()) * 100.0);
  for (int i = 0; i < 1000; ++i)
    x.push_back(Vec<3>(5000, 5000, 5000) + Vec<3>(normal(), normal(), normal()) * 80.0);
  for (int i = 0; i < 5000; ++i) x.push_back(Vec<3>(u(), u(), u()) * L);
  ParticleStore<3> s;
  s.resize(x.size(), false);
  for (std::size_t i = 0; i < x.size(); ++i) {
    Vec<3> p = x[i];
    for (int d = 0; d < 3; ++d) p[d] -= L * std::floor(p[d] / L);
    s.pos[i] = p;
    s.vel[i] = Vec<3>(10, 0, 0);
    s.acc[i].setZero();
    s.acc_grav[i].setZero();
    s.mass[i] = 0.01;
    s.id[i] = 100 + i;
    s.type[i] = ParticleType::Collisionless;
  }
  io::SnapshotMeta m;
  m.time = 0.5;
  m.redshift = 1.0;
  m.units = UnitSystem{3.085678e21, 1.989e43, 1e5};
  if (cosmological) {
    m.omega0 = 0.3;
    m.omega_lambda = 0.7;
    m.hubble_param = 0.7;
  }
  io::write_snapshot<3>(path, s, cosmological ? Box<3>::cubic(L) : Box<3>::open(), m);
}

//! Writes a GADGET-units file of side 10000 kpc/h at a = 0.5 (Omega_m = 0.3,
//! Omega_Lambda = 0.7) holding `s` (masses, types and positions set).
void write_cosmological(const std::string& path, ParticleStore<3>& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vel[i].setZero();
    s.acc[i].setZero();
    s.acc_grav[i].setZero();
    s.id[i] = i + 1;
    if (s.type[i] == ParticleType::Gas) s.h[i] = 10, s.rho[i] = 1, s.u[i] = 1;
  }
  io::SnapshotMeta m;
  m.time = 0.5;
  m.redshift = 1.0;
  m.units = UnitSystem{3.085678e21, 1.989e43, 1e5};
  m.omega0 = 0.3;
  m.omega_lambda = 0.7;
  m.hubble_param = 0.7;
  io::write_snapshot<3>(path, s, Box<3>::cubic(10000), m);
}

std::vector<double> read_doubles(hid_t f, const std::string& name) {
  const auto info = io::h5::dataset_info(f, name);
  std::size_t n = 1;
  for (auto d : info.dims) n *= d;
  std::vector<double> v(n);
  io::h5::read_dataset(f, name, H5T_NATIVE_DOUBLE, v.data());
  return v;
}

}  // namespace

TEST_F(FofCli, CatalogueNamesOrderAndUnits) {
  write_box(path("snap.h5"), true);
  std::string out;
  ASSERT_EQ(run(path("snap.h5") + " -o " + path("groups.h5"), out), 0) << out;
  io::h5::Handle f = io::h5::open_readonly(path("groups.h5"));
  ASSERT_TRUE(f.valid());
  io::h5::Handle hdr(H5Gopen2(f.get(), "/Header", H5P_DEFAULT));
  EXPECT_EQ((*io::h5::read_attr_ints(hdr.get(), "Ngroups"))[0], 2);
  EXPECT_EQ((*io::h5::read_attr_doubles(hdr.get(), "Time"))[0], 0.5);
  EXPECT_EQ((*io::h5::read_attr_doubles(hdr.get(), "Redshift"))[0], 1.0);
  EXPECT_EQ((*io::h5::read_attr_doubles(hdr.get(), "BoxSize"))[0], 10000.0);
  const auto len = read_doubles(f.get(), "/Group/GroupLen");
  const auto mass = read_doubles(f.get(), "/Group/GroupMass");
  const auto pos = read_doubles(f.get(), "/Group/GroupPos");
  const auto vel = read_doubles(f.get(), "/Group/GroupVel");
  const auto m200 = read_doubles(f.get(), "/Group/Group_M_Crit200");
  const auto r200 = read_doubles(f.get(), "/Group/Group_R_Crit200");
  ASSERT_EQ(len.size(), 2u);
  EXPECT_GT(len[0], len[1]);  // largest first
  EXPECT_NEAR(mass[0], 0.01 * len[0], 1e-9);
  // The corner clump's centre of mass wraps into [0, L): near 0 or near L.
  for (int d = 0; d < 3; ++d) {
    EXPECT_GE(pos[d], 0.0);
    EXPECT_LT(pos[d], 10000.0);
    EXPECT_LT(std::min(pos[d], 10000.0 - pos[d]), 20.0);
  }
  EXPECT_NEAR(vel[0], 10.0 * std::sqrt(0.5), 1e-9);  // peculiar = sqrt(a) Velocities
  // M200 and R200 of each group lie on 200 rho_crit(z) a^3 = 2.150e-6 with
  // rho_crit from independent constants (see SphericalOverdensityOfAUniform-
  // Sphere): M200 = (4 pi / 3) 200 rho_crit0 E^2(0.5) a^3 R200^3. The clumps'
  // central densities (1.3e-6 and 1.2e-6) are below it, so their spheres
  // hold 1 and 3 particles (M200 0.01, 0.03). Expected relative difference
  // 6e-7 (the PDG rho_crit against G = 6.6743e-8); tolerance 1e-4.
  const double threshold = 200 * 1.87834e-29 * std::pow(3.085678e21, 3) / 1.989e43 * 3.1 * 0.125;
  for (std::size_t g = 0; g < 2; ++g) {
    EXPECT_GT(m200[g], 0.0) << g;
    EXPECT_NEAR(m200[g] / (4 * M_PI / 3 * threshold * std::pow(r200[g], 3)), 1.0, 1e-4) << g;
  }
  const auto ids = read_doubles(f.get(), "/IDs/ID");
  EXPECT_EQ(ids.size(), std::size_t(len[0] + len[1]));
}

TEST_F(FofCli, BadInputExitsTwo) {
  write_box(path("open.h5"), false);
  std::string out;
  EXPECT_EQ(run(path("open.h5") + " -o " + path("g.h5"), out), 2);
  EXPECT_NE(out.find("--linking-length-abs"), std::string::npos) << out;
  EXPECT_EQ(run(path("open.h5") + " -o " + path("g.h5") + " --linking-length-abs 50", out), 0)
      << out;
  EXPECT_EQ(run(path("open.h5") + " -o " + path("g2.h5") + " --types 3", out), 2);
  EXPECT_NE(out.find("--types"), std::string::npos) << out;
  EXPECT_EQ(
      run(path("open.h5") + " -o " + path("g2.h5") + " --types 0 --linking-length-abs 5", out), 2);
  EXPECT_NE(out.find("no particles"), std::string::npos) << out;
  EXPECT_EQ(run(path("missing.h5") + " -o " + path("g2.h5"), out), 2);
  EXPECT_EQ(run(path("open.h5") + " -o " + path("g2.h5") + " --linking-length -1", out), 2);
  EXPECT_NE(out.find("--linking-length"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(path("g2.h5")));
}

TEST_F(FofCli, SphericalOverdensityOfAUniformSphere) {
  // A uniform sphere of radius 50 kpc/h (a cubic lattice of spacing 5 with
  // its centre at (5000, 5000, 5000), 0.01 each) in a sparse background (a
  // 1000 kpc/h lattice, nearest point 866 kpc/h from the centre). The
  // sphere's density is far above 200 rho_crit(z) a^3 and the next particle
  // beyond it lies outside R200, so M200 is the sphere's mass M and R200 =
  // (3 M / (4 pi 200 rho_crit(z) a^3))^(1/3) comoving, with rho_crit(z) =
  // rho_crit0 E(a)^2, E^2(0.5) = 0.3 * 8 + 0.7 = 3.1 and rho_crit0 =
  // 1.87834e-29 h^2 g/cm^3 (PDG) = 2.77454e-8 (1e10 Msun/h) / (kpc/h)^3:
  // R200 = 166.7 kpc/h. Without the a^3 it would be half, with E for E^2
  // 1.21 times it. Measured relative difference 2e-7; tolerance 1e-4 (the PDG
  // value's 5 digits).
  std::vector<Vec<3>> x;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j)
      for (int k = -10; k <= 10; ++k)
        if (i * i + j * j + k * k <= 100)
          x.push_back(Vec<3>(5000 + 5 * i, 5000 + 5 * j, 5000 + 5 * k));
  const std::size_t sphere = x.size();
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) x.push_back(Vec<3>(i + 0.5, j + 0.5, k + 0.5) * 1000.0);
  ParticleStore<3> s;
  s.resize(x.size(), false);
  for (std::size_t i = 0; i < x.size(); ++i) {
    s.pos[i] = x[i];
    s.mass[i] = 0.01;
    s.type[i] = ParticleType::Collisionless;
  }
  write_cosmological(path("sphere.h5"), s);
  std::string out;
  ASSERT_EQ(run(path("sphere.h5") + " -o " + path("groups.h5"), out), 0) << out;
  io::h5::Handle f = io::h5::open_readonly(path("groups.h5"));
  ASSERT_TRUE(f.valid());
  const auto len = read_doubles(f.get(), "/Group/GroupLen");
  const auto m200 = read_doubles(f.get(), "/Group/Group_M_Crit200");
  const auto r200 = read_doubles(f.get(), "/Group/Group_R_Crit200");
  ASSERT_EQ(len.size(), 1u);
  EXPECT_EQ(len[0], double(sphere));
  const double mass = 0.01 * sphere;
  const double rho_crit0 = 1.87834e-29 * std::pow(3.085678e21, 3) / 1.989e43;
  const double threshold = 200 * rho_crit0 * 3.1 * 0.125;
  const double r_expected = std::cbrt(3 * mass / (4 * M_PI * threshold));
  std::printf("sphere of %zu particles: M200 %.6g (M %.6g), R200 %.6f (expected %.6f)\n", sphere,
              m200[0], mass, r200[0], r_expected);
  EXPECT_NEAR(m200[0], mass, 1e-12 * mass);
  EXPECT_NEAR(r200[0] / r_expected, 1.0, 1e-4);
}

TEST_F(FofCli, LinkingLengthFromThePrimaryTypeOnly) {
  // 1000 collisionless and 7000 gas particles, uniform in a 10000 kpc/h box.
  // GADGET-4 takes the mean spacing of the primary (type 1) particles only:
  // b (L^3 / 1000)^(1/3) = 200 for --types 1 and --types 0,1; counting every
  // linked particle would give 100 for 0,1. Gas alone: 0.2 (L^3 / 7000)^(1/3)
  // = 104.56.
  std::mt19937_64 g(5);
  const auto u = [&] { return double(g() >> 11) * 0x1.0p-53; };
  ParticleStore<3> s;
  s.resize(8000, true);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.pos[i] = Vec<3>(u(), u(), u()) * 10000.0;
    s.mass[i] = 0.01;
    s.type[i] = i < 7000 ? ParticleType::Gas : ParticleType::Collisionless;
  }
  write_cosmological(path("two.h5"), s);
  const auto linking_length = [&](const std::string& types) {
    std::string out;
    EXPECT_EQ(run(path("two.h5") + " -o " + path("g.h5") + " --types " + types, out), 0) << out;
    io::h5::Handle f = io::h5::open_readonly(path("g.h5"));
    io::h5::Handle hdr(H5Gopen2(f.get(), "/Header", H5P_DEFAULT));
    return (*io::h5::read_attr_doubles(hdr.get(), "LinkingLength"))[0];
  };
  EXPECT_NEAR(linking_length("0,1"), 200.0, 1e-9);
  EXPECT_NEAR(linking_length("1"), 200.0, 1e-9);
  EXPECT_NEAR(linking_length("0"), 0.2 * std::cbrt(1e12 / 7000), 1e-9);
}
