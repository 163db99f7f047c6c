#pragma once
//! Shared code of the io tests: temporary folders, random stores filled
//! through for_each_field, file corruption.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/particle_store.hpp"

namespace virial::io::test {

//! A fresh temporary folder, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name =
        std::string("virial_io_") + (info ? info->name() : "x") + "_" + std::to_string(::getpid());
    for (auto& c : name)
      if (c == '/') c = '_';
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ec);
    std::filesystem::remove_all(path_, ec);
  }
  //! Path of `name` inside the folder.
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  //! The folder.
  std::string str() const { return path_.string(); }
  //! Names of all files in the folder.
  std::vector<std::string> listing() const {
    std::vector<std::string> out;
    for (auto& e : std::filesystem::directory_iterator(path_)) out.push_back(e.path().filename());
    return out;
  }

 private:
  std::filesystem::path path_;
};

//! A store of n_gas gas and n_dm collisionless particles (gas first when
//! gas_first, else interleaved) with random data in every field, unique IDs.
template <int Dim>
ParticleStore<Dim> random_store(std::size_t n_gas, std::size_t n_dm, unsigned seed,
                                bool gas_first = true) {
  ParticleStore<Dim> s;
  const std::size_t n = n_gas + n_dm;
  // Every field group but the gas one without gas: random data everywhere.
  s.resize(n, FieldGroups{FieldGroup::LongRange, FieldGroup::Sinks, FieldGroup::Stars}.with(
                  FieldGroup::Gas, n_gas > 0));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.01, 1.0);
  s.for_each_field([&](const FieldInfo&, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    for (auto& x : v) {
      if constexpr (std::is_same_v<T, double>) {
        x = U(rng);
      } else if constexpr (std::is_same_v<T, std::uint64_t>) {
        x = rng();
      } else if constexpr (std::is_same_v<T, ParticleType>) {
        x = ParticleType::Collisionless;
      } else {
        for (int d = 0; d < Dim; ++d) x[d] = U(rng) * 2 - 1;
      }
    }
  });
  // Unique IDs and types.
  for (std::size_t i = 0; i < n; ++i) s.id[i] = (rng() & ~std::uint64_t{0xffff}) + i;
  std::vector<std::size_t> gas_idx;
  if (gas_first) {
    for (std::size_t i = 0; i < n_gas; ++i) s.type[i] = ParticleType::Gas;
  } else {
    std::size_t g = 0;
    for (std::size_t i = 0; i < n && g < n_gas; ++i)
      if (i % 2 == 0 || n - i <= n_gas - g) s.type[i] = ParticleType::Gas, ++g;
  }
  return s;
}

//! The whole file as bytes.
inline std::vector<char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

//! Writes bytes to a file.
inline void write_bytes(const std::string& path, const std::vector<char>& b) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
}

}  // namespace virial::io::test
