#include "tree/keys.hpp"

namespace virial::tree {

static_assert(morton_decode<3>(morton_encode<3>({0x1fffff, 5, 0x12345})) ==
              std::array<std::uint64_t, 3>{0x1fffff, 5, 0x12345});
static_assert(morton_encode<3>({1, 0, 0}) == 1 && morton_encode<3>({0, 1, 0}) == 2 &&
              morton_encode<3>({0, 0, 1}) == 4);
static_assert(morton_decode<2>(morton_encode<2>({0x7fffffff, 9})) ==
              std::array<std::uint64_t, 2>{0x7fffffff, 9});

template <int Dim>
void compute_keys(std::span<const Vec<Dim>> pos, const Vec<Dim>& root_lo, double root_size,
                  std::vector<std::uint64_t>& keys) {
  const auto n = static_cast<std::ptrdiff_t>(pos.size());
  keys.resize(pos.size());
#pragma omp parallel for schedule(static) if (n > 8192)
  for (std::ptrdiff_t i = 0; i < n; ++i) keys[i] = morton_key<Dim>(pos[i], root_lo, root_size);
}

template void compute_keys<1>(std::span<const Vec<1>>, const Vec<1>&, double,
                              std::vector<std::uint64_t>&);
template void compute_keys<2>(std::span<const Vec<2>>, const Vec<2>&, double,
                              std::vector<std::uint64_t>&);
template void compute_keys<3>(std::span<const Vec<3>>, const Vec<3>&, double,
                              std::vector<std::uint64_t>&);

}  // namespace virial::tree
