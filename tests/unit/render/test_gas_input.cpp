//! read_gas reads only the datasets a map needs from HDF5 snapshots: the same
//! gas as io::read_particles (positions wrapped into a periodic box, masses,
//! smoothing lengths, densities, fields), masses from /Header/MassTable, and a
//! message naming the file, dataset and particle for bad values.
#include <gtest/gtest.h>

#include <string>

#include "../io/io_test_util.hpp"
#include "core/errors.hpp"
#include "io/hdf5_util.hpp"
#include "io/snapshot.hpp"
#include "render/gas_input.hpp"

namespace virial::render {
namespace {

using io::test::random_store;
using io::test::TempDir;

// 40 gas + 15 collisionless particles, positions in (-1, 1) in a periodic
// box of side 0.7 (so most need wrapping), random fields in (0.01, 1).
std::string write_test_snapshot(const TempDir& dir, ParticleStore<3>& s) {
  s = random_store<3>(40, 15, 77);
  io::SnapshotMeta meta;
  meta.time = 0.25;
  meta.redshift = 0.0;
  const std::string path = dir.file("snap.h5");
  io::write_snapshot(path, s, Box<3>::cubic(0.7), meta);
  return path;
}

// Exact equality with the full reader: the same values through the same
// HDF5 conversion, wrapped the same way (no tolerance needed).
TEST(GasInput, SameGasAsTheFullReader) {
  TempDir dir;
  ParticleStore<3> s;
  const std::string path = write_test_snapshot(dir, s);
  const auto ref = io::read_particles<3>(path);
  const GasInput g = read_gas(path, "column-density", "", kDefaultMu);
  ASSERT_EQ(g.pos.size(), 40u);
  EXPECT_TRUE(g.box.periodic);
  EXPECT_EQ(g.box.size[0], 0.7);
  EXPECT_EQ(g.time, 0.25);
  for (std::size_t i = 0; i < 40; ++i) {
    EXPECT_EQ(g.pos[i], ref.store.pos[i]) << i;
    EXPECT_EQ(g.mass[i], ref.store.mass[i]) << i;
    EXPECT_EQ(g.h[i], ref.store.h[i]) << i;
    EXPECT_EQ(g.rho[i], ref.store.rho[i]) << i;
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(g.pos[i][d], 0.0);
      EXPECT_LT(g.pos[i][d], 0.7);
    }
  }
  EXPECT_TRUE(g.field.empty());
  // Code units: temperature is (gamma - 1) u with the default gamma 5/3.
  const GasInput t = read_gas(path, "temperature", "", kDefaultMu);
  for (std::size_t i = 0; i < 40; ++i)
    EXPECT_DOUBLE_EQ(t.field[i], (5.0 / 3.0 - 1.0) * ref.store.u[i]) << i;
  const GasInput p = read_gas(path, "Pressure", "", kDefaultMu);
  for (std::size_t i = 0; i < 40; ++i) EXPECT_EQ(p.field[i], ref.store.pressure[i]) << i;
}

// Physical /Units (kpc, 1e10 Msun, km/s): T = (gamma - 1) mu m_p u V^2 / k_B
// by hand, with k_B = 1.380649e-16 erg/K, m_p = 1.67262192e-24 g, V = 1e5
// cm/s: 47.5088 K per (km/s)^2 at mu = 4 / (3 + 5 0.76) = 0.588235 (fully
// ionised, the default), 98.4939 K at mu = 1 / (0.76 + 0.24 / 4) = 1.219512
// (neutral), for gamma = 5/3. Measured relative differences < 1e-6 (the
// hand values are rounded to 6 digits); tolerance 1e-5.
TEST(GasInput, TemperatureInKelvinFromTheUnits) {
  TempDir dir;
  ParticleStore<3> s = random_store<3>(40, 15, 77);
  io::SnapshotMeta meta;
  meta.units = UnitSystem{3.085678e21, 1.989e43, 1e5};
  const std::string path = dir.file("physical.h5");
  io::write_snapshot(path, s, Box<3>::cubic(0.7), meta);
  const auto ref = io::read_particles<3>(path);
  EXPECT_NEAR(kDefaultMu, 0.588235, 1e-6);
  for (const auto& [mu, kelvin] : {std::pair{kDefaultMu, 47.5088}, std::pair{1.219512, 98.4939}}) {
    const GasInput t = read_gas(path, "temperature", "", mu);
    EXPECT_EQ(t.field_units, "K");
    ASSERT_EQ(t.field.size(), 40u);
    for (std::size_t i = 0; i < 40; ++i)
      EXPECT_NEAR(t.field[i] / (kelvin * ref.store.u[i]), 1.0, 1e-5) << i << " mu " << mu;
  }
}

// A snapshot of a run with cooling carries PartType0/Temperature (K, each
// particle's own ionisation state): the temperature map takes it as it is,
// and --mu (given) computes it from u instead. Mutation: ignoring the stored
// field gives 47.5088 K per u instead of the stored 1e4 + i K.
TEST(GasInput, StoredTemperatureUnlessMuIsGiven) {
  TempDir dir;
  ParticleStore<3> s = random_store<3>(40, 15, 78);
  io::SnapshotMeta meta;
  meta.units = UnitSystem{3.085678e21, 1.989e43, 1e5};
  meta.derived_gas = [](std::span<const double> rho, std::span<const double>) {
    io::DerivedGasField t{"Temperature", "Temperature of the gas", 1.0, {}};
    for (std::size_t i = 0; i < rho.size(); ++i) t.values.push_back(1e4 + static_cast<double>(i));
    return std::vector<io::DerivedGasField>{t};
  };
  const std::string path = dir.file("cooled.h5");
  io::write_snapshot(path, s, Box<3>::cubic(0.7), meta);
  const auto ref = io::read_particles<3>(path);
  const GasInput stored = read_gas(path, "temperature", "", std::nullopt);
  EXPECT_EQ(stored.field_units, "K");
  ASSERT_EQ(stored.field.size(), 40u);
  for (std::size_t i = 0; i < 40; ++i) EXPECT_EQ(stored.field[i], 1e4 + static_cast<double>(i));
  const GasInput from_u = read_gas(path, "temperature", "", kDefaultMu);
  for (std::size_t i = 0; i < 40; ++i)
    EXPECT_NEAR(from_u.field[i] / (47.5088 * ref.store.u[i]), 1.0, 1e-5) << i;
}

// Without PartType0/Masses the masses come from /Header/MassTable[0].
TEST(GasInput, MassesFromTheMassTable) {
  TempDir dir;
  ParticleStore<3> s;
  const std::string path = write_test_snapshot(dir, s);
  {
    io::h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    ASSERT_TRUE(f.valid());
    ASSERT_GE(H5Ldelete(f.get(), "PartType0/Masses", H5P_DEFAULT), 0);
    io::h5::Handle hdr(H5Gopen2(f.get(), "/Header", H5P_DEFAULT));
    ASSERT_GE(H5Adelete(hdr.get(), "MassTable"), 0);
    io::h5::write_attr(hdr.get(), "MassTable", std::vector<double>{0.125, 0, 0, 0, 0, 0});
  }
  const GasInput g = read_gas(path, "column-density", "", kDefaultMu);
  ASSERT_EQ(g.mass.size(), 40u);
  for (double m : g.mass) EXPECT_EQ(m, 0.125);
}

// A non-positive smoothing length or density: InputError naming the file,
// the dataset and the particle.
TEST(GasInput, BadValuesAreNamed) {
  for (const char* field : {"SmoothingLength", "Density"}) {
    TempDir dir;
    ParticleStore<3> s = random_store<3>(40, 0, 5);
    (std::string(field) == "Density" ? s.rho : s.h)[17] = 0.0;
    const std::string path = dir.file("bad.h5");
    io::write_snapshot(path, s, Box<3>::open(), io::SnapshotMeta{});
    try {
      read_gas(path, "column-density", "", kDefaultMu);
      ADD_FAILURE() << "no error for " << field;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("bad.h5"), std::string::npos) << msg;
      EXPECT_NE(msg.find(std::string("PartType0/") + field), std::string::npos) << msg;
      EXPECT_NE(msg.find("particle 17"), std::string::npos) << msg;
    }
  }
}

}  // namespace
}  // namespace virial::render
