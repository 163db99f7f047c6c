//! Snapshot round trips (every written field bit-identical, 1D/2D/3D, gas +
//! collisionless), header, box and units, inspect().
#include <gtest/gtest.h>

#include <cstring>

#include "core/errors.hpp"
#include "io/hdf5_util.hpp"
#include "io/snapshot.hpp"
#include "io_test_util.hpp"

namespace virial::io {
namespace {

using test::random_store;
using test::TempDir;

// Bitwise equality of doubles (distinguishes -0.0 and NaN payloads).
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

template <int Dim>
void check_round_trip(std::size_t n_gas, std::size_t n_dm, bool gas_first) {
  TempDir dir;
  const auto s = random_store<Dim>(n_gas, n_dm, 1234 + Dim, gas_first);
  SnapshotMeta meta;
  meta.time = 0.123456789;
  meta.redshift = 0.5;
  meta.softening = 0.0375;
  meta.units.length_in_cm = 3.0857e21;
  meta.units.mass_in_g = 1.989e43;
  meta.units.velocity_in_cm_per_s = 1e5;
  const std::string path = dir.file("snap.h5");
  write_snapshot(path, s, Box<Dim>::open(), meta);
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"snap.h5"});  // no .tmp left
  const auto in = read_particles<Dim>(path);
  ASSERT_EQ(in.store.size(), s.size());
  EXPECT_EQ(in.store.has_gas_fields(), n_gas > 0);
  EXPECT_FALSE(in.box.periodic);
  EXPECT_TRUE(same_bits(in.meta.time, meta.time));
  EXPECT_TRUE(same_bits(in.meta.redshift, meta.redshift));
  EXPECT_TRUE(same_bits(in.meta.softening, meta.softening));
  EXPECT_DOUBLE_EQ(in.meta.units.length_in_cm, meta.units.length_in_cm);
  EXPECT_DOUBLE_EQ(in.meta.units.mass_in_g, meta.units.mass_in_g);
  EXPECT_DOUBLE_EQ(in.meta.units.velocity_in_cm_per_s, meta.units.velocity_in_cm_per_s);
  // Expected order: gas in store order, then collisionless in store order.
  std::vector<std::size_t> order;
  for (auto want : {ParticleType::Gas, ParticleType::Collisionless})
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.type[i] == want) order.push_back(i);
  for (std::size_t k = 0; k < order.size(); ++k) ASSERT_EQ(in.store.type[k], s.type[order[k]]);
  int n_fields_checked = 0;
  s.for_each_field([&](const FieldInfo& info, const auto& orig) {
    using Vt = std::decay_t<decltype(orig)>;
    const Vt* got = nullptr;
    in.store.for_each_field([&](const FieldInfo& i2, const auto& v2) {
      if constexpr (std::is_same_v<std::decay_t<decltype(v2)>, Vt>)
        if (i2.member == info.member) got = &v2;
    });
    ASSERT_NE(got, nullptr);
    if (info.dataset.empty() || orig.empty()) return;
    // A store read from a file holds the groups its particle types need:
    // sink fields with PartType3, star fields with stars or gas.
    if (!in.store.holds(info)) {
      EXPECT_TRUE(got->empty()) << info.member;
      EXPECT_TRUE(info.group() == FieldGroup::Sinks ||
                  (info.group() == FieldGroup::Stars && n_gas == 0))
          << info.member;
      return;
    }
    ++n_fields_checked;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const ParticleType t = in.store.type[k];
      // StarFormationRates: written by runs with star formation only.
      const bool applies =
          info.scope == FieldScope::All ||
          (info.scope == FieldScope::GasOnly && t == ParticleType::Gas &&
           (info.member != "sfr" || meta.star_formation)) ||
          (info.scope == FieldScope::SinkOnly && t == ParticleType::Sink) ||
          (info.scope == FieldScope::StarOnly && t == ParticleType::Star) ||
          (info.scope == FieldScope::StarAndFormingGas &&
           (t == ParticleType::Star || (t == ParticleType::Gas && meta.star_formation)));
      using T = typename Vt::value_type;
      if constexpr (std::is_same_v<T, double>) {
        if (applies)
          ASSERT_TRUE(same_bits((*got)[k], orig[order[k]])) << info.member << " at " << k;
        else
          ASSERT_EQ((*got)[k], 0.0) << info.member;
      } else if constexpr (std::is_same_v<T, std::uint64_t>) {
        ASSERT_EQ((*got)[k], orig[order[k]]) << info.member;
      } else if constexpr (!std::is_same_v<T, ParticleType>) {
        for (int d = 0; d < Dim; ++d)
          if (applies)
            ASSERT_TRUE(same_bits((*got)[k][d], orig[order[k]][d])) << info.member << " at " << k;
          else
            ASSERT_EQ((*got)[k][d], 0.0) << info.member;
      }
    }
  });
  EXPECT_GE(n_fields_checked, n_gas > 0 ? 11 : 6);
}

TEST(Snapshot, RoundTripBitIdentical1D) {
  check_round_trip<1>(40, 25, true);
}
TEST(Snapshot, RoundTripBitIdentical2D) {
  check_round_trip<2>(33, 17, false);
}
TEST(Snapshot, RoundTripBitIdentical3D) {
  check_round_trip<3>(50, 70, false);
}
TEST(Snapshot, RoundTripGasOnly3D) {
  check_round_trip<3>(64, 0, true);
}
TEST(Snapshot, RoundTripCollisionlessOnly3D) {
  check_round_trip<3>(0, 64, true);
}

TEST(Snapshot, SinksArePartType3WithTheirFields) {
  // Gas, collisionless and two sinks: sinks go to /PartType3 with
  // AccretionRadius and AngularMomentum, and come back as sinks, after the
  // collisionless particles; the sink-only fields are not written elsewhere.
  TempDir dir;
  auto s = random_store<3>(5, 4, 99);
  s.type[5] = ParticleType::Sink;
  s.type[7] = ParticleType::Sink;
  const std::string path = dir.file("sinks.h5");
  write_snapshot(path, s, Box<3>::open(), SnapshotMeta{});
  const FileSummary f = inspect(path);
  EXPECT_EQ(f.count[3], 2u);
  EXPECT_EQ(f.count[1], 2u);
  const auto in = read_particles<3>(path);
  ASSERT_EQ(in.store.size(), 9u);
  const std::size_t order[9] = {0, 1, 2, 3, 4, 6, 8, 5, 7};
  for (std::size_t k = 0; k < 9; ++k) {
    const std::size_t i = order[k];
    EXPECT_EQ(in.store.type[k], s.type[i]);
    EXPECT_EQ(in.store.id[k], s.id[i]);
    const bool sink = s.type[i] == ParticleType::Sink;
    EXPECT_EQ(in.store.accretion_radius[k], sink ? s.accretion_radius[i] : 0.0);
    EXPECT_EQ(in.store.spin[k], sink ? s.spin[i] : Vec<3>::Zero());
    EXPECT_EQ(in.store.mass[k], s.mass[i]);
  }
}

TEST(Snapshot, StarsArePartType4WithTheirFields) {
  // Gas, collisionless and two stars: stars go to /PartType4 with
  // StellarFormationTime and InitialMasses (bit-identical) and come back as
  // stars, after the collisionless particles; the star-only fields are not
  // written elsewhere, nor the gas's StarFormationRates without star
  // formation. In a cosmological file the formation time is a number (the
  // scale factor): no unit exponents.
  TempDir dir;
  auto s = random_store<3>(5, 4, 98);
  s.type[5] = ParticleType::Star;
  s.type[7] = ParticleType::Star;
  const std::string path = dir.file("stars.h5");
  write_snapshot(path, s, Box<3>::open(), SnapshotMeta{});
  const FileSummary f = inspect(path);
  EXPECT_EQ(f.count[4], 2u);
  EXPECT_EQ(f.count[1], 2u);
  {
    h5::QuietErrors q;
    h5::Handle file = h5::open_readonly(path);
    EXPECT_FALSE(h5::exists(file.get(), "/PartType1/StellarFormationTime"));
    EXPECT_FALSE(h5::exists(file.get(), "/PartType0/InitialMasses"));
    EXPECT_FALSE(h5::exists(file.get(), "/PartType0/StarFormationRates"));
    EXPECT_TRUE(h5::exists(file.get(), "/PartType4/InitialMasses"));
  }
  const auto in = read_particles<3>(path);
  ASSERT_EQ(in.store.size(), 9u);
  const std::size_t order[9] = {0, 1, 2, 3, 4, 6, 8, 5, 7};
  for (std::size_t k = 0; k < 9; ++k) {
    const std::size_t i = order[k];
    EXPECT_EQ(in.store.type[k], s.type[i]);
    EXPECT_EQ(in.store.id[k], s.id[i]);
    const bool star = s.type[i] == ParticleType::Star;
    EXPECT_TRUE(same_bits(in.store.formation_time[k], star ? s.formation_time[i] : 0.0));
    EXPECT_TRUE(same_bits(in.store.initial_mass[k], star ? s.initial_mass[i] : 0.0));
  }
  SnapshotMeta cosmo;
  cosmo.omega0 = 0.3;
  cosmo.time = 0.5;
  cosmo.star_formation = true;
  write_snapshot(dir.file("cosmo.h5"), s, Box<3>::open(), cosmo);
  h5::QuietErrors q;
  h5::Handle file = h5::open_readonly(dir.file("cosmo.h5"));
  h5::Handle d(H5Dopen2(file.get(), "/PartType4/StellarFormationTime", H5P_DEFAULT));
  ASSERT_TRUE(d.valid());
  EXPECT_EQ(h5::read_attr_doubles(d.get(), "U_t exponent")->at(0), 0.0);
  EXPECT_TRUE(h5::exists(file.get(), "/PartType0/StarFormationRates"));
  EXPECT_TRUE(h5::exists(file.get(), "/PartType0/InitialMasses"));
  EXPECT_FALSE(h5::exists(file.get(), "/PartType1/InitialMasses"));
}

TEST(Snapshot, PeriodicBoxCubicAndNonCubic) {
  TempDir dir;
  auto s = random_store<2>(10, 0, 7);
  for (auto& x : s.pos) x = x.cwiseAbs();  // inside [0, 1)
  Box<2> box;
  box.periodic = true;
  box.size << 1.5, 2.5;
  write_snapshot(dir.file("a.h5"), s, box, {});
  auto in = read_particles<2>(dir.file("a.h5"));
  EXPECT_TRUE(in.box.periodic);
  EXPECT_EQ(in.box.size[0], 1.5);
  EXPECT_EQ(in.box.size[1], 2.5);
  write_snapshot(dir.file("b.h5"), s, Box<2>::cubic(3.0), {});
  in = read_particles<2>(dir.file("b.h5"));
  EXPECT_TRUE(in.box.periodic);
  EXPECT_EQ(in.box.size[0], 3.0);
  EXPECT_EQ(in.box.size[1], 3.0);
  const auto f = inspect(dir.file("b.h5"));
  EXPECT_EQ(f.box_size, 3.0);
}

TEST(Snapshot, PositionsOutsidePeriodicBoxAreWrapped) {
  TempDir dir;
  auto s = random_store<3>(0, 5, 3);
  s.pos[0] = Vec<3>(1.25, -0.25, 0.5);
  write_snapshot(dir.file("a.h5"), s, Box<3>::cubic(1.0), {});
  const auto in = read_particles<3>(dir.file("a.h5"));
  EXPECT_DOUBLE_EQ(in.store.pos[0][0], 0.25);
  EXPECT_DOUBLE_EQ(in.store.pos[0][1], 0.75);
}

TEST(Snapshot, HeaderAndUnitAttributes) {
  TempDir dir;
  const auto s = random_store<2>(6, 4, 11);
  SnapshotMeta meta;
  meta.units.length_in_cm = 2.0;
  meta.units.mass_in_g = 3.0;
  meta.units.velocity_in_cm_per_s = 4.0;
  meta.parameters = {{"hydro:gamma", "1.4"}, {"hydro:kernel", "cubic"}};
  write_snapshot(dir.file("a.h5"), s, Box<2>::open(), meta);
  h5::QuietErrors q;
  h5::Handle f(H5Fopen(dir.file("a.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  ASSERT_TRUE(f.valid());
  h5::Handle hdr(H5Gopen2(f.get(), "/Header", H5P_DEFAULT));
  EXPECT_EQ(*h5::read_attr_ints(hdr.get(), "NumPart_ThisFile"),
            (std::vector<std::int64_t>{6, 4, 0, 0, 0, 0}));
  EXPECT_EQ(*h5::read_attr_ints(hdr.get(), "Dimension"), std::vector<std::int64_t>{2});
  EXPECT_EQ(*h5::read_attr_doubles(hdr.get(), "BoxSize"), std::vector<double>{0.0});
  EXPECT_FALSE(h5::has_attr(hdr.get(), "Softening"));  // 0 = absent
  h5::Handle ds(H5Dopen2(f.get(), "/PartType0/Velocities", H5P_DEFAULT));
  EXPECT_EQ((*h5::read_attr_doubles(ds.get(), "U_L exponent"))[0], 1.0);
  EXPECT_EQ((*h5::read_attr_doubles(ds.get(), "U_t exponent"))[0], -1.0);
  EXPECT_DOUBLE_EQ(
      (*h5::read_attr_doubles(
          ds.get(), "Conversion factor to CGS (not including cosmological corrections)"))[0],
      4.0);
  h5::Handle rho(H5Dopen2(f.get(), "/PartType0/Density", H5P_DEFAULT));
  EXPECT_EQ((*h5::read_attr_doubles(rho.get(), "U_L exponent"))[0], -2.0);  // M/L^Dim in 2D
  // Gas-only fields are not written for collisionless particles.
  EXPECT_FALSE(h5::exists(f.get(), "/PartType1/InternalEnergy"));
  EXPECT_TRUE(h5::exists(f.get(), "/PartType1/Potential"));
  h5::Handle par(H5Gopen2(f.get(), "/Parameters", H5P_DEFAULT));
  EXPECT_EQ(*h5::read_attr_string(par.get(), "hydro:gamma"), "1.4");
  EXPECT_EQ(*h5::read_attr_string(par.get(), "hydro:kernel"), "cubic");
  h5::Handle un(H5Gopen2(f.get(), "/Units", H5P_DEFAULT));
  EXPECT_EQ((*h5::read_attr_doubles(un.get(), "Unit time in cgs (U_t)"))[0], 0.5);
}

TEST(Snapshot, InspectReportsCountsAndDatasets) {
  TempDir dir;
  const auto s = random_store<3>(8, 5, 2);
  SnapshotMeta meta;
  meta.time = 2.5;
  write_snapshot(dir.file("a.h5"), s, Box<3>::open(), meta);
  const auto f = inspect(dir.file("a.h5"));
  EXPECT_EQ(f.dimension, 3);
  EXPECT_EQ(f.count[0], 8u);
  EXPECT_EQ(f.count[1], 5u);
  EXPECT_EQ(f.time, 2.5);
  bool found = false;
  for (const auto& d : f.datasets)
    if (d.group == "PartType1" && d.name == "Coordinates") {
      found = true;
      EXPECT_EQ(d.dims, (std::vector<std::uint64_t>{5, 3}));
      EXPECT_EQ(d.type, "float64");
    }
  EXPECT_TRUE(found);
}

TEST(Snapshot, DimensionMismatchIsInputError) {
  TempDir dir;
  write_snapshot(dir.file("a.h5"), random_store<2>(4, 0, 1), Box<2>::open(), {});
  try {
    read_particles<3>(dir.file("a.h5"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2-dimensional"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace virial::io
