//! GADGET format-1/-2 binaries: both byte orders, 32/64-bit IDs, float and
//! double, MassTable masses, and damaged files (each an InputError naming the block).
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "gadget_writer.hpp"
#include "io/gadget_binary.hpp"
#include "io/snapshot.hpp"
#include "io_test_util.hpp"

namespace virial::io {
namespace {

using test::GadgetFixture;
using test::TempDir;

std::string error_of(const std::string& path) {
  try {
    read_particles<3>(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

struct Variant {
  int format;
  bool big, ids64, doubles;
};

class GadgetVariants : public ::testing::TestWithParam<Variant> {};

TEST_P(GadgetVariants, ReadsEveryEncoding) {
  const Variant var = GetParam();
  TempDir dir;
  GadgetFixture g;
  g.format = var.format;
  g.big_endian = var.big;
  g.ids64 = var.ids64;
  g.doubles = var.doubles;
  g.npart = {3, 2, 0, 0, 2, 0};
  g.mass = {0, 0.5, 0, 0, 0, 0};
  g.box = 0;
  test::write_bytes(dir.file("ic.gadget"), g.bytes());
  EXPECT_TRUE(looks_like_gadget_binary(dir.file("ic.gadget")));
  const auto in = read_particles<3>(dir.file("ic.gadget"));
  const auto& s = in.store;
  ASSERT_EQ(s.size(), 7u);
  EXPECT_TRUE(s.has_gas_fields());
  EXPECT_EQ(in.meta.time, 0.25);
  // The header's cosmology (N-GenIC and MUSIC files carry it).
  EXPECT_EQ(in.meta.omega0, 0.3);
  EXPECT_EQ(in.meta.omega_lambda, 0.7);
  EXPECT_EQ(in.meta.hubble_param, 0.7);
  int im = 0;
  for (int i = 0; i < 7; ++i) {
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(s.pos[i][d], GadgetFixture::x(i, d));
      EXPECT_EQ(s.vel[i][d], GadgetFixture::v(i, d));
    }
    const std::uint64_t id = GadgetFixture::id(i) + (var.ids64 ? std::uint64_t{1} << 40 : 0);
    EXPECT_EQ(s.id[i], id);
    const bool table = i >= 3 && i < 5;  // type 1 uses MassTable
    EXPECT_EQ(s.mass[i], table ? 0.5 : GadgetFixture::m(im));
    if (!table) ++im;
    EXPECT_EQ(s.type[i], i < 3   ? ParticleType::Gas
                         : i < 5 ? ParticleType::Collisionless
                                 : ParticleType::Star);  // type 4: GADGET's new stars
  }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(s.u[i], GadgetFixture::u(i));
  const auto f = inspect(dir.file("ic.gadget"));
  EXPECT_EQ(f.format, "GADGET format " + std::to_string(var.format) + " binary (" +
                          (var.big ? "big" : "little") + "-endian)");
  EXPECT_EQ(f.count[4], 2u);
  EXPECT_EQ(f.datasets.size(), 6u);  // HEAD POS VEL ID MASS U
}

INSTANTIATE_TEST_SUITE_P(
    AllEncodings, GadgetVariants,
    ::testing::Values(Variant{1, false, false, false}, Variant{1, true, false, false},
                      Variant{1, false, true, true}, Variant{1, true, true, true},
                      Variant{2, false, false, true}, Variant{2, true, true, false},
                      Variant{2, false, true, false}, Variant{2, true, false, true}));

TEST(GadgetBinary, NoMassBlockWhenAllMassesInTableAndPeriodicBox) {
  TempDir dir;
  GadgetFixture g;
  g.npart = {0, 4, 0, 0, 0, 0};
  g.mass = {0, 0.125, 0, 0, 0, 0};
  g.box = 10.0;
  test::write_bytes(dir.file("ic"), g.bytes());
  const auto in = read_particles<3>(dir.file("ic"));
  EXPECT_FALSE(in.store.has_gas_fields());
  EXPECT_TRUE(in.box.periodic);
  EXPECT_EQ(in.box.size[0], 10.0);
  for (double m : in.store.mass) EXPECT_EQ(m, 0.125);
}

TEST(GadgetBinary, OnlyThreeDimensional) {
  TempDir dir;
  test::write_bytes(dir.file("ic"), GadgetFixture{}.bytes());
  try {
    read_particles<2>(dir.file("ic"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3-dimensional"), std::string::npos);
  }
}

TEST(GadgetBinary, TruncatedFileNamesBlock) {
  TempDir dir;
  for (int format : {1, 2}) {
    GadgetFixture g;
    g.format = format;
    const auto b = g.bytes();
    // Cut inside the VEL block: header (264 or 280 bytes) + POS + a bit.
    const std::size_t head = format == 1 ? 264 : 280;
    const std::size_t pos_block = 8 + 3 * 5 * 4 + (format == 2 ? 16 : 0);
    auto c = b;
    c.resize(head + pos_block + (format == 2 ? 16 : 0) + 10);
    test::write_bytes(dir.file("t"), c);
    const std::string msg = error_of(dir.file("t"));
    EXPECT_NE(msg.find("block VEL"), std::string::npos) << msg;
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
    c.resize(100);
    test::write_bytes(dir.file("t"), c);
    EXPECT_NE(error_of(dir.file("t")).find("HEAD"), std::string::npos) << error_of(dir.file("t"));
    // Missing U block at the end.
    c = b;
    c.resize(b.size() - (8 + 3 * 4 + (format == 2 ? 16 : 0)));
    test::write_bytes(dir.file("t"), c);
    EXPECT_NE(error_of(dir.file("t")).find("block U is missing"), std::string::npos)
        << error_of(dir.file("t"));
  }
}

TEST(GadgetBinary, InconsistentMarkersAndWrongBlockSize) {
  TempDir dir;
  GadgetFixture g;
  auto b = g.bytes();
  // Trailing marker of POS (format 1: HEAD record is 264 bytes, POS data 60 bytes).
  auto c = b;
  c[264 + 4 + 60] ^= 0x01;
  test::write_bytes(dir.file("t"), c);
  std::string msg = error_of(dir.file("t"));
  EXPECT_NE(msg.find("block POS"), std::string::npos) << msg;
  EXPECT_NE(msg.find("markers differ"), std::string::npos) << msg;
  // A header that promises more particles than the blocks hold.
  g.npart[1] = 3;
  auto wrong = g.bytes();
  GadgetFixture g2;
  auto good = g2.bytes();
  std::copy(wrong.begin(), wrong.begin() + 264, good.begin());  // header says 6 particles
  test::write_bytes(dir.file("t"), good);
  msg = error_of(dir.file("t"));
  EXPECT_NE(msg.find("block POS has 60 bytes"), std::string::npos) << msg;
  EXPECT_NE(msg.find("for 6 particles"), std::string::npos) << msg;
}

TEST(GadgetBinary, BadValuesAndFlags) {
  TempDir dir;
  GadgetFixture g;
  g.num_files = 2;
  test::write_bytes(dir.file("t"), g.bytes());
  // One file of a 2-file IC whose name says nothing of its place in the set.
  EXPECT_NE(error_of(dir.file("t")).find("is one of 2 files of a snapshot"), std::string::npos);
  g.num_files = 1;
  g.entropy_flag = 1;
  test::write_bytes(dir.file("t"), g.bytes());
  EXPECT_NE(error_of(dir.file("t")).find("flag_entropy_instead_u"), std::string::npos);
  g.entropy_flag = 0;
  // Zero mass in the MASS block: patch the first mass (after HEAD, POS, VEL, ID records).
  auto b = g.bytes();
  const std::size_t mass_at = 264 + (8 + 60) * 2 + (8 + 20) + 4;
  const float zero = 0.0f;
  std::memcpy(b.data() + mass_at, &zero, 4);
  test::write_bytes(dir.file("t"), b);
  const std::string msg = error_of(dir.file("t"));
  EXPECT_NE(msg.find("Masses"), std::string::npos) << msg;
  EXPECT_NE(msg.find("<= 0"), std::string::npos) << msg;
}

}  // namespace
}  // namespace virial::io
