//! Fuzz-style robustness: a few hundred randomly damaged copies (byte flips,
//! overwritten runs, truncation; fixed seed) of valid HDF5 and GADGET IC files
//! must each be read or rejected with InputError, never crash or throw
//! anything else. Run under ASan+UBSan by the project's sanitizer build.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <random>

#include "core/errors.hpp"
#include "gadget_writer.hpp"
#include "io/snapshot.hpp"
#include "io_test_util.hpp"

// libhdf5 1.10.8 itself loses internal allocations when it gives up on some
// damaged files (it prints "infinite loop closing library" at exit; h5dump does
// the same on these files). Our identifiers are all closed (checked below), so
// LeakSanitizer is told to ignore leaks whose allocation is inside libhdf5.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libhdf5\n";
}

namespace virial::io {
namespace {

using test::TempDir;

// Open HDF5 objects of every kind in every file (files, groups, datasets, types, attributes).
long open_ids() {
  return static_cast<long>(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL));
}

struct Tally {
  int read = 0, rejected = 0;
};

// Damages `good` in one of three ways chosen by rng.
std::vector<char> damage(const std::vector<char>& good, std::mt19937_64& rng) {
  auto b = good;
  std::uniform_int_distribution<std::size_t> at(0, b.size() - 1);
  switch (rng() % 3) {
    case 0: {  // flip a few bits
      const int n = 1 + static_cast<int>(rng() % 8);
      for (int k = 0; k < n; ++k) b[at(rng)] ^= static_cast<char>(1u << (rng() % 8));
      break;
    }
    case 1: {  // overwrite a short run with random bytes
      const std::size_t start = at(rng), len = 1 + rng() % 16;
      for (std::size_t k = start; k < std::min(b.size(), start + len); ++k)
        b[k] = static_cast<char>(rng());
      break;
    }
    default:  // truncate
      b.resize(at(rng));
      break;
  }
  return b;
}

Tally fuzz(const std::string& good_path, const std::string& scratch, int variants, unsigned seed) {
  const auto good = test::read_bytes(good_path);
  std::mt19937_64 rng(seed);
  Tally t;
  const long base = open_ids();
  for (int v = 0; v < variants; ++v) {
    test::write_bytes(scratch, damage(good, rng));
    try {
      const auto in = read_particles<3>(scratch);
      ++t.read;
      (void)in;
    } catch (const InputError& e) {
      ++t.rejected;
      EXPECT_GT(std::string(e.what()).size(), 10u);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "variant " << v << ": not an InputError: " << e.what();
    }
    EXPECT_EQ(open_ids(), base) << "variant " << v << " leaked HDF5 objects";
    try {
      (void)inspect(scratch);
    } catch (const InputError&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << "variant " << v << ": inspect threw a non-InputError: " << e.what();
    }
    EXPECT_EQ(open_ids(), base) << "variant " << v << " (inspect) leaked HDF5 objects";
  }
  return t;
}

TEST(Fuzz, DamagedHdf5NeverCrashes) {
  TempDir dir;
  write_snapshot(dir.file("good.h5"), test::random_store<3>(12, 12, 5), Box<3>::open(), {});
  const Tally t = fuzz(dir.file("good.h5"), dir.file("bad.h5"), 300, 20261212);
  EXPECT_EQ(t.read + t.rejected, 300);
  EXPECT_GT(t.rejected, 50);  // many variants must be caught, e.g. every truncation
  std::cout << "HDF5 variants: " << t.read << " read, " << t.rejected << " rejected\n";
}

TEST(Fuzz, DamagedGadgetNeverCrashes) {
  TempDir dir;
  for (int format : {1, 2}) {
    test::GadgetFixture g;
    g.format = format;
    g.big_endian = format == 2;
    test::write_bytes(dir.file("good"), g.bytes());
    const Tally t = fuzz(dir.file("good"), dir.file("bad"), 200, 77 + format);
    EXPECT_EQ(t.read + t.rejected, 200);
    EXPECT_GT(t.rejected, 50);
    std::cout << "GADGET format " << format << " variants: " << t.read << " read, " << t.rejected
              << " rejected\n";
  }
}

}  // namespace
}  // namespace virial::io
