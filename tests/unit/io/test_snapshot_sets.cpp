//! Snapshot sets read by the commands' reader (io::read_particles,
//! io::inspect): an HDF5 set by its first piece or its stem gives the same
//! store as the same snapshot in one file; N-GenIC-style GADGET binaries in
//! two files (NAME.0, NAME.1) the particles of both in type order; incomplete
//! or mismatched sets are InputErrors naming the piece.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/errors.hpp"
#include "gadget_writer.hpp"
#include "io/snapshot.hpp"
#include "io/snapshot_files.hpp"
#include "io_test_util.hpp"

namespace virial::io {
namespace {

using test::GadgetFixture;
using test::TempDir;

// The rows `keep` of s, in that order.
ParticleStore<3> rows_of(const ParticleStore<3>& s, const std::vector<std::uint32_t>& keep) {
  std::vector<std::uint32_t> order = keep;
  for (std::uint32_t i = 0; i < s.size(); ++i)
    if (std::find(keep.begin(), keep.end(), i) == keep.end()) order.push_back(i);
  ParticleStore<3> out = s;
  out.permute(order);
  out.resize(keep.size(), s.groups());
  return out;
}

// Every field of a store as bytes: equal bytes, equal stores bit for bit.
std::string bytes_of(const ParticleStore<3>& s) {
  std::string b;
  s.for_each_field([&](const FieldInfo&, const auto& v) {
    b.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0]));
  });
  return b;
}

std::string error_of(const std::string& path) {
  try {
    read_particles<3>(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// 7 gas and 5 collisionless particles as one file one.h5 and as the set
// snap.0.hdf5 (gas 0-3, collisionless 7-8) + snap.1.hdf5 (the rest).
struct TwoWays {
  TempDir dir;
  ParticleStore<3> all = test::random_store<3>(7, 5, 41);
  Box<3> box = Box<3>::cubic(2.0);
  SnapshotMeta meta;
  TwoWays() {
    meta.time = 0.5;
    for (auto& x : all.pos) x = box.wrap(x);
    write_snapshot(dir.file("one.h5"), all, box, meta);
    write_pieces({7, 5});
  }
  void write_pieces(std::array<std::uint64_t, 6> total, double time1 = 0.5) {
    FilePiece piece{2, total};
    write_snapshot_piece(dir.file("snap.0.hdf5"), rows_of(all, {0, 1, 2, 3, 7, 8}), box, meta,
                         piece);
    SnapshotMeta m1 = meta;
    m1.time = time1;
    write_snapshot_piece(dir.file("snap.1.hdf5"), rows_of(all, {4, 5, 6, 9, 10, 11}), box, m1,
                         piece);
  }
};

TEST(SnapshotSets, Hdf5SetReadsAsTheSameSnapshotInOneFile) {
  TwoWays w;
  const auto one = read_particles<3>(w.dir.file("one.h5"));
  ASSERT_EQ(one.store.size(), 12u);
  // By its first piece, by its stem with either extension or none, by its last piece.
  for (const char* name : {"snap.0.hdf5", "snap.hdf5", "snap.h5", "snap", "snap.1.hdf5"}) {
    SCOPED_TRACE(name);
    const auto set = read_particles<3>(w.dir.file(name));
    EXPECT_EQ(bytes_of(set.store), bytes_of(one.store));
    EXPECT_EQ(set.meta.time, 0.5);
    EXPECT_TRUE(set.box.periodic);
    EXPECT_EQ(set.box.size[0], 2.0);
  }
  const FileSummary f = inspect(w.dir.file("snap"));
  EXPECT_EQ(f.num_files, 2);
  EXPECT_EQ(f.count[0], 7u);
  EXPECT_EQ(f.count[1], 5u);
  bool listed = false;
  for (const auto& d : f.datasets)
    if (d.group == "PartType0" && d.name == "Coordinates") {
      listed = true;
      EXPECT_EQ(d.dims.at(0), 7u) << "the dataset's rows over both files";
    }
  EXPECT_TRUE(listed);
}

TEST(SnapshotSets, Hdf5PiecesEndingInH5AreRead) {
  TwoWays w;
  std::filesystem::rename(w.dir.file("snap.0.hdf5"), w.dir.file("old.0.h5"));
  std::filesystem::rename(w.dir.file("snap.1.hdf5"), w.dir.file("old.1.h5"));
  const auto one = read_particles<3>(w.dir.file("one.h5"));
  EXPECT_EQ(bytes_of(read_particles<3>(w.dir.file("old.h5")).store), bytes_of(one.store));
  EXPECT_EQ(bytes_of(read_particles<3>(w.dir.file("old.0.h5")).store), bytes_of(one.store));
}

TEST(SnapshotSets, IncompleteSetsNameThePiece) {
  {
    TwoWays w;
    std::filesystem::remove(w.dir.file("snap.1.hdf5"));
    const std::string e = error_of(w.dir.file("snap.0.hdf5"));
    EXPECT_NE(e.find("snap.1.hdf5' is missing"), std::string::npos) << e;
    EXPECT_NE(e.find("has 2 files"), std::string::npos) << e;
    EXPECT_THROW(inspect(w.dir.file("snap.hdf5")), InputError);
  }
  {
    TwoWays w;
    w.write_pieces({7, 6});  // NumPart_Total says one collisionless particle more
    const std::string e = error_of(w.dir.file("snap"));
    EXPECT_NE(e.find("hold 5 particles of type 1 but NumPart_Total"), std::string::npos) << e;
    EXPECT_NE(e.find("snap.0.hdf5' says 6"), std::string::npos) << e;
  }
  {
    TwoWays w;
    w.write_pieces({7, 5}, 0.75);  // the second file from another output time
    const std::string e = error_of(w.dir.file("snap.0.hdf5"));
    EXPECT_NE(e.find("snap.1.hdf5' of snapshot"), std::string::npos) << e;
    EXPECT_NE(e.find("in Time"), std::string::npos) << e;
  }
  {
    TempDir dir;
    const std::string e = error_of(dir.file("none.h5"));
    EXPECT_NE(e.find("none.0.hdf5"), std::string::npos) << e;
    EXPECT_NE(e.find("none.0.h5"), std::string::npos) << e;
  }
}

// N-GenIC's layout: ics.0 with 3 gas + 2 collisionless (MassTable 0.5),
// ics.1 with 2 gas + 1 collisionless, npartTotal {5, 3} in both.
void write_gadget_set(const TempDir& dir, int format) {
  GadgetFixture a, b;
  a.format = b.format = format;
  a.num_files = b.num_files = 2;
  a.npart_total = b.npart_total = {5, 3, 0, 0, 0, 0};
  a.npart = {3, 2, 0, 0, 0, 0};
  b.npart = {2, 1, 0, 0, 0, 0};
  b.offset = 100;
  test::write_bytes(dir.file("ics.0"), a.bytes());
  test::write_bytes(dir.file("ics.1"), b.bytes());
}

TEST(SnapshotSets, GadgetBinaryInTwoFilesReadsAsOne) {
  for (int format : {1, 2}) {
    SCOPED_TRACE("format " + std::to_string(format));
    TempDir dir;
    write_gadget_set(dir, format);
    for (const char* name : {"ics", "ics.0", "ics.1"}) {
      SCOPED_TRACE(name);
      const auto in = read_particles<3>(dir.file(name));
      const auto& s = in.store;
      ASSERT_EQ(s.size(), 8u);
      // Gas of both files, then the collisionless particles of both; the
      // fixture's particle index i (file 1's from 100 on) sets the values.
      const int index[8] = {0, 1, 2, 100, 101, 3, 4, 102};
      const int mass_index[5] = {0, 1, 2, 100, 101};  // MASS block rows (gas only)
      for (int k = 0; k < 8; ++k) {
        const int i = index[k];
        EXPECT_EQ(s.id[k], GadgetFixture::id(i));
        EXPECT_EQ(s.pos[k][1], static_cast<float>(GadgetFixture::x(i, 1)));
        EXPECT_EQ(s.vel[k][2], static_cast<float>(GadgetFixture::v(i, 2)));
        EXPECT_EQ(s.type[k], k < 5 ? ParticleType::Gas : ParticleType::Collisionless);
        EXPECT_EQ(s.mass[k], k < 5 ? static_cast<float>(GadgetFixture::m(mass_index[k])) : 0.5);
        if (k < 5) {
          EXPECT_EQ(s.u[k], static_cast<float>(GadgetFixture::u(mass_index[k])));
        }
      }
    }
    const FileSummary f = inspect(dir.file("ics"));
    EXPECT_EQ(f.num_files, 2);
    EXPECT_EQ(f.count[0], 5u);
    EXPECT_EQ(f.count[1], 3u);
  }
}

TEST(SnapshotSets, IncompleteGadgetSetNamesThePiece) {
  TempDir dir;
  write_gadget_set(dir, 1);
  std::filesystem::remove(dir.file("ics.1"));
  const std::string e = error_of(dir.file("ics.0"));
  EXPECT_NE(e.find("ics.1' is missing"), std::string::npos) << e;
  // A stray third file claiming the set has 3 files.
  write_gadget_set(dir, 1);
  GadgetFixture c;
  c.num_files = 3;
  c.npart_total = {5, 3, 0, 0, 0, 0};
  c.npart = {1, 0, 0, 0, 0, 0};
  test::write_bytes(dir.file("ics.1"), c.bytes());
  const std::string e2 = error_of(dir.file("ics"));
  EXPECT_NE(e2.find("ics.1' of snapshot"), std::string::npos) << e2;
  EXPECT_NE(e2.find("NumFilesPerSnapshot (3 vs 2)"), std::string::npos) << e2;
}

}  // namespace
}  // namespace virial::io
