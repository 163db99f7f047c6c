//! Compressed snapshots (output.compression "gzip:N"): the particle datasets
//! are chunked with the shuffle and deflate filters, read back bit-identical,
//! and are smaller for compressible fields; uncompressed ones stay contiguous.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "io/hdf5_util.hpp"
#include "io/snapshot.hpp"
#include "io_test_util.hpp"

namespace virial::io {
namespace {

using test::random_store;
using test::read_bytes;
using test::TempDir;

//! The filters and layout of one dataset's creation property list.
struct Storage {
  H5D_layout_t layout = H5D_LAYOUT_ERROR;
  std::vector<H5Z_filter_t> filters;
  unsigned deflate_level = 0;
  std::vector<hsize_t> chunk;
};

Storage storage_of(const std::string& path, const std::string& dataset) {
  h5::Handle file = h5::open_readonly(path);
  h5::Handle ds(H5Dopen2(file.get(), dataset.c_str(), H5P_DEFAULT));
  EXPECT_TRUE(ds.valid()) << dataset;
  h5::Handle dcpl(H5Dget_create_plist(ds.get()));
  Storage s;
  s.layout = H5Pget_layout(dcpl.get());
  const int nf = H5Pget_nfilters(dcpl.get());
  for (int k = 0; k < nf; ++k) {
    unsigned flags = 0, cd[8] = {};
    std::size_t ncd = 8;
    char name[64];
    const H5Z_filter_t f = H5Pget_filter2(dcpl.get(), static_cast<unsigned>(k), &flags, &ncd, cd,
                                          sizeof name, name, nullptr);
    s.filters.push_back(f);
    if (f == H5Z_FILTER_DEFLATE && ncd > 0) s.deflate_level = cd[0];
  }
  if (s.layout == H5D_CHUNKED) {
    s.chunk.resize(4);
    s.chunk.resize(static_cast<std::size_t>(H5Pget_chunk(dcpl.get(), 4, s.chunk.data())));
  }
  return s;
}

//! Every dataset of `path` (group/name -> raw bytes as stored types read natively).
std::map<std::string, std::vector<unsigned char>> all_datasets(const std::string& path) {
  std::map<std::string, std::vector<unsigned char>> out;
  h5::Handle file = h5::open_readonly(path);
  for (const char* group : {"PartType0", "PartType1", "PartType3"}) {
    if (!h5::exists(file.get(), group)) continue;
    h5::Handle g(H5Gopen2(file.get(), group, H5P_DEFAULT));
    hsize_t n = 0;
    H5Gget_num_objs(g.get(), &n);
    for (hsize_t k = 0; k < n; ++k) {
      char name[128];
      H5Gget_objname_by_idx(g.get(), k, name, sizeof name);
      const std::string ds = std::string(group) + "/" + name;
      const auto info = h5::dataset_info(file.get(), ds);
      std::size_t count = 1;
      for (auto d : info.dims) count *= d;
      std::vector<unsigned char> bytes(count * info.type_size);
      h5::Handle d(H5Dopen2(file.get(), ds.c_str(), H5P_DEFAULT));
      h5::Handle type(H5Dget_type(d.get()));
      EXPECT_GE(H5Dread(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), 0);
      out[ds] = std::move(bytes);
    }
  }
  return out;
}

TEST(SnapshotCompression, GzipReadsBackBitIdenticalWithShuffleAndDeflateOnEveryDataset) {
  TempDir dir;
  auto s = random_store<3>(300, 200, 77, false);
  s.type[11] = ParticleType::Sink;
  SnapshotMeta plain, packed;
  packed.gzip_level = 6;
  write_snapshot(dir.file("plain.h5"), s, Box<3>::open(), plain);
  write_snapshot(dir.file("gzip.h5"), s, Box<3>::open(), packed);

  // The stored bytes of every dataset (raw, in the file's types) agree exactly.
  const auto a = all_datasets(dir.file("plain.h5"));
  const auto b = all_datasets(dir.file("gzip.h5"));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GE(a.size(), 19u);  // 11 gas + 6 collisionless + 8 sink datasets, measured 25
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_EQ(b.at(name), bytes) << name;
    const Storage st = storage_of(dir.file("gzip.h5"), name);
    EXPECT_EQ(st.layout, H5D_CHUNKED) << name;
    ASSERT_EQ(st.filters.size(), 2u) << name;
    EXPECT_EQ(st.filters[0], H5Z_FILTER_SHUFFLE) << name;  // shuffle before deflate
    EXPECT_EQ(st.filters[1], H5Z_FILTER_DEFLATE) << name;
    EXPECT_EQ(st.deflate_level, 6u) << name;
    const Storage raw = storage_of(dir.file("plain.h5"), name);
    EXPECT_EQ(raw.layout, H5D_CONTIGUOUS) << name;
    EXPECT_TRUE(raw.filters.empty()) << name;
  }

  // The run's reader gives the same particles, field by field, bit for bit.
  const auto p = read_particles<3>(dir.file("plain.h5"));
  const auto g = read_particles<3>(dir.file("gzip.h5"));
  ASSERT_EQ(p.store.size(), g.store.size());
  int fields = 0;
  p.store.for_each_field([&](const FieldInfo& info, const auto& v) {
    g.store.for_each_field([&](const FieldInfo& i2, const auto& w) {
      if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::decay_t<decltype(w)>>) {
        if (i2.member == info.member) {
          ++fields;
          ASSERT_EQ(v.size(), w.size()) << info.member;
          if (!v.empty()) {
            EXPECT_EQ(std::memcmp(v.data(), w.data(), v.size() * sizeof v[0]), 0) << info.member;
          }
        }
      }
    });
  });
  EXPECT_GE(fields, 11);
}

TEST(SnapshotCompression, ChunksHoldWholeRowsOf65536ValuesAtMost) {
  TempDir dir;
  const auto s = random_store<3>(30000, 0, 5);
  SnapshotMeta m;
  m.gzip_level = 1;
  write_snapshot(dir.file("s.h5"), s, Box<3>::open(), m);
  // 65536 / 3 = 21845 rows of Coordinates; 30000 > 21845 so two chunks.
  EXPECT_EQ(storage_of(dir.file("s.h5"), "PartType0/Coordinates").chunk,
            (std::vector<hsize_t>{21845, 3}));
  EXPECT_EQ(storage_of(dir.file("s.h5"), "PartType0/Masses").chunk, (std::vector<hsize_t>{30000}));
}

TEST(SnapshotCompression, CompressibleFieldsMakeASmallerFile) {
  // A lattice with equal masses, smoothing lengths and densities and
  // sequential IDs: the shuffle filter groups the equal exponent bytes.
  TempDir dir;
  auto s = random_store<3>(32768, 0, 9);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.pos[i] = Vec<3>(double(i % 32), double((i / 32) % 32), double(i / 1024)) / 32.0;
    s.vel[i] = Vec<3>::Zero();
    s.mass[i] = 1.0 / 32768;
    s.h[i] = 0.08;
    s.rho[i] = 1.0;
    s.id[i] = i + 1;
  }
  SnapshotMeta m;
  write_snapshot(dir.file("plain.h5"), s, Box<3>::open(), m);
  m.gzip_level = 4;
  write_snapshot(dir.file("gzip.h5"), s, Box<3>::open(), m);
  const double plain = static_cast<double>(std::filesystem::file_size(dir.file("plain.h5")));
  const double packed = static_cast<double>(std::filesystem::file_size(dir.file("gzip.h5")));
  // The other gas fields stay random (incompressible mantissas). Measured
  // ratio 0.374 (0.427 without the shuffle filter, 1 uncompressed); the bound
  // 0.8 fails when the datasets are not compressed.
  std::printf("compressed / plain file size: %.3f\n", packed / plain);
  EXPECT_LT(packed / plain, 0.8) << packed << " / " << plain;
  // Reading back gives the lattice exactly.
  const auto in = read_particles<3>(dir.file("gzip.h5"));
  for (std::size_t i = 0; i < s.size(); i += 997) EXPECT_EQ(in.store.pos[i], s.pos[i]);
  EXPECT_EQ(read_bytes(dir.file("gzip.h5")).size(), static_cast<std::size_t>(packed));
}

TEST(SnapshotCompression, ALevelOutsideOneToNineIsALogicError) {
  TempDir dir;
  SnapshotMeta m;
  m.gzip_level = 10;
  EXPECT_THROW(write_snapshot(dir.file("x.h5"), random_store<3>(4, 0, 1), Box<3>::open(), m),
               std::exception);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.h5")));
}

}  // namespace
}  // namespace virial::io
