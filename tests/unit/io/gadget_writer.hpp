#pragma once
//! A tiny GADGET format-1/-2 binary writer for test fixtures (either byte
//! order, 32/64-bit IDs, float/double), following the GADGET-2 user guide's
//! header layout.
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace virial::io::test {

//! Contents and encoding of a GADGET binary fixture.
struct GadgetFixture {
  int format = 1;
  bool big_endian = false;
  bool ids64 = false;
  bool doubles = false;
  std::array<int, 6> npart{3, 2, 0, 0, 0, 0};
  std::array<double, 6> mass{0, 0.5, 0, 0, 0, 0};
  double time = 0.25, box = 0;
  int num_files = 1;
  int entropy_flag = 0;
  //! One file of a multi-file IC: npartTotal (all zero: npart), and the
  //! index of this file's first particle of each type in the value functions
  //! below (so that every file of a set holds different particles).
  std::array<int, 6> npart_total{};
  int offset = 0;

  //! Position component d of particle i (all types in order).
  static double x(int i, int d) { return 0.25 * i + 0.125 * d; }
  static double v(int i, int d) { return -0.5 * i + d; }
  static double m(int i) { return 1.0 + 0.25 * i; }  // i-th particle with MassTable 0
  static double u(int i) { return 2.0 + i; }
  static std::uint64_t id(int i) { return 1000 + 7 * static_cast<std::uint64_t>(i); }

  int total() const {
    int n = 0;
    for (int c : npart) n += c;
    return n;
  }

  //! The file's bytes.
  std::vector<char> bytes() const {
    std::vector<char> out;
    auto raw = [&](const void* p, std::size_t n) {
      const char* c = static_cast<const char*>(p);
      const std::size_t at = out.size();
      out.insert(out.end(), c, c + n);
      if (big_endian) std::reverse(out.begin() + at, out.end());
    };
    auto u32 = [&](std::uint32_t x) { raw(&x, 4); };
    auto i32 = [&](std::int32_t x) { raw(&x, 4); };
    auto f64 = [&](double x) { raw(&x, 8); };
    auto real = [&](double x) {
      if (doubles) {
        f64(x);
      } else {
        float f = static_cast<float>(x);
        raw(&f, 4);
      }
    };
    auto block = [&](const char* label, std::uint32_t size, auto&& body) {
      if (format == 2) {
        u32(8);
        char lab[4] = {' ', ' ', ' ', ' '};
        std::memcpy(lab, label, std::min<std::size_t>(4, std::strlen(label)));
        out.insert(out.end(), lab, lab + 4);
        u32(size + 8);
        u32(8);
      }
      u32(size);
      const std::size_t start = out.size();
      body();
      (void)start;
      u32(size);
    };
    const int n = total();
    const std::uint32_t rs = doubles ? 8 : 4;
    block("HEAD", 256, [&] {
      const std::size_t start = out.size();
      for (int c : npart) i32(c);
      for (double mt : mass) f64(mt);
      f64(time);
      f64(0.0);  // redshift
      i32(0);
      i32(0);  // flag_sfr, flag_feedback
      for (int t = 0; t < 6; ++t)
        u32(static_cast<std::uint32_t>(npart_total[t] ? npart_total[t] : npart[t]));
      i32(0);  // flag_cooling
      i32(num_files);
      f64(box);
      f64(0.3);
      f64(0.7);
      f64(0.7);  // Omega0, OmegaLambda, HubbleParam
      i32(0);
      i32(0);                              // stellarage, metals
      for (int k = 0; k < 6; ++k) u32(0);  // high words
      i32(entropy_flag);
      out.resize(start + 256, 0);
    });
    block("POS", 3 * n * rs, [&] {
      for (int i = 0; i < n; ++i)
        for (int d = 0; d < 3; ++d) real(x(i + offset, d));
    });
    block("VEL", 3 * n * rs, [&] {
      for (int i = 0; i < n; ++i)
        for (int d = 0; d < 3; ++d) real(v(i + offset, d));
    });
    block("ID", n * (ids64 ? 8 : 4), [&] {
      for (int i = 0; i < n; ++i) {
        if (ids64) {
          std::uint64_t x = id(i + offset) + (std::uint64_t{1} << 40);
          raw(&x, 8);
        } else {
          u32(static_cast<std::uint32_t>(id(i + offset)));
        }
      }
    });
    int nm = 0;
    for (int t = 0; t < 6; ++t)
      if (mass[t] == 0) nm += npart[t];
    if (nm > 0)
      block("MASS", nm * rs, [&] {
        for (int i = 0; i < nm; ++i) real(m(i + offset));
      });
    if (npart[0] > 0)
      block("U", npart[0] * rs, [&] {
        for (int i = 0; i < npart[0]; ++i) real(u(i + offset));
      });
    return out;
  }
};

}  // namespace virial::io::test
