// The magnetic field in snapshots (docs/interface.md §5): written as
// PartType0/MagneticFluxDensities (N x 3) and DivergenceCleaningField when
// the store holds it, read back bit for bit into a store that then holds the
// group; absent otherwise; in 1D and 2D with the components out of the plane.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <random>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/hdf5_util.hpp"
#include "io/snapshot.hpp"
#include "io_test_util.hpp"

namespace virial::io {
namespace {

template <int Dim>
ParticleStore<Dim> magnetised_store(unsigned seed) {
  ParticleStore<Dim> s = test::random_store<Dim>(40, 10, seed);
  s.hold(FieldGroup::Magnetic);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (int d = 0; d < Dim; ++d) s.b_field[i][d] = u(rng);
    s.psi[i] = u(rng);
    s.div_b[i] = u(rng);
  }
  return s;
}

// B and psi come back bit for bit into a store that holds the group. In 1D
// and 2D (1.5D / 2.5D MHD) B keeps its three components, and the gas
// velocities out of the plane, the columns d >= Dim of Velocities, come back
// into a store that holds OutOfPlane.
template <int Dim>
void round_trip() {
  test::TempDir dir;
  const std::string path = dir.file("b.hdf5");
  ParticleStore<Dim> s = magnetised_store<Dim>(5);
  if constexpr (Dim < 3) {
    s.hold(FieldGroup::OutOfPlane);
    std::mt19937_64 rng(6);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t i = 0; i < s.size(); ++i)
      for (int d = Dim; d < 3; ++d) {
        s.b_field[i][d] = u(rng);
        if (s.type[i] == ParticleType::Gas) s.vel_out[i][d] = u(rng);
      }
  }
  write_snapshot(path, s, Box<Dim>::cubic(1.0), SnapshotMeta{});
  std::vector<double> v(s.size() * 3);
  {
    h5::QuietErrors q;
    h5::Handle file = h5::open_readonly(path);
    h5::read_dataset(file.get(), "/PartType0/Velocities", H5T_NATIVE_DOUBLE, v.data());
  }
  const Loaded<Dim> in = read_particles<Dim>(path);
  ASSERT_TRUE(in.store.holds(FieldGroup::Magnetic));
  EXPECT_EQ(in.store.holds(FieldGroup::OutOfPlane), Dim < 3);
  std::size_t k = 0;  // gas first in both
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != ParticleType::Gas) continue;
    EXPECT_EQ(in.store.b_field[k], s.b_field[i]) << i;
    EXPECT_EQ(in.store.psi[k], s.psi[i]) << i;
    if constexpr (Dim < 3) {
      EXPECT_EQ(in.store.vel_out[k], s.vel_out[i]) << i;
      for (int d = Dim; d < 3; ++d) EXPECT_EQ(v[3 * k + d], s.vel_out[i][d]) << i;
    }
    ++k;
  }
  EXPECT_EQ(k, 40u);
}

TEST(MagneticSnapshot, TheFieldRoundTripsBitForBit) {
  round_trip<3>();
}

// A 2D gas file without a field but with v_z: the reader keeps v_z (in
// vel_out, OutOfPlane held for any 1D / 2D gas), so that a run with [mhd]
// evolves it instead of starting from v_z = 0. Failed before the reader held
// the group only for files with MagneticFluxDensities.
TEST(MagneticSnapshot, TwoDimensionsKeepVzWithoutAField) {
  test::TempDir dir;
  ParticleStore<2> s = test::random_store<2>(40, 10, 8);
  s.hold(FieldGroup::OutOfPlane);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == ParticleType::Gas) s.vel_out[i][2] = 0.25 + 1e-3 * double(i);
  write_snapshot(dir.file("vz.hdf5"), s, Box<2>::cubic(1.0), SnapshotMeta{});
  const Loaded<2> in = read_particles<2>(dir.file("vz.hdf5"));
  EXPECT_FALSE(in.store.holds(FieldGroup::Magnetic));
  ASSERT_TRUE(in.store.holds(FieldGroup::OutOfPlane));
  std::size_t k = 0;  // gas first in both
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != ParticleType::Gas) continue;
    EXPECT_EQ(in.store.vel_out[k++][2], s.vel_out[i][2]) << i;
  }
  EXPECT_EQ(k, s.count(ParticleType::Gas));
}

TEST(MagneticSnapshot, NoFieldGroupNoDatasets) {
  test::TempDir dir;
  const ParticleStore<3> s = test::random_store<3>(40, 10, 4);
  write_snapshot(dir.file("plain.hdf5"), s, Box<3>::cubic(1.0), SnapshotMeta{});
  {
    h5::QuietErrors q;
    h5::Handle file = h5::open_readonly(dir.file("plain.hdf5"));
    EXPECT_FALSE(h5::exists(file.get(), "/PartType0/MagneticFluxDensities"));
    EXPECT_FALSE(h5::exists(file.get(), "/PartType0/DivergenceCleaningField"));
  }
  EXPECT_FALSE(read_particles<3>(dir.file("plain.hdf5")).store.holds(FieldGroup::Magnetic));
}

TEST(MagneticSnapshot, OneDimensionKeepsTheComponentsOffTheLine) {
  round_trip<1>();
}

TEST(MagneticSnapshot, TwoDimensionsKeepTheComponentsOutOfThePlane) {
  round_trip<2>();
}

}  // namespace
}  // namespace virial::io
