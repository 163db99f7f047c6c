//! Global uniqueness of particle IDs (parallel/unique_ids.hpp).
#include "parallel/unique_ids.hpp"

#include <algorithm>
#include <vector>

#include "core/errors.hpp"
#include "parallel/collective.hpp"
#include "parallel/exchange.hpp"

namespace virial::parallel {

namespace {

// SplitMix64's finaliser: IDs with a common stride still spread evenly.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

void check_unique_ids(const Communicator& comm, std::span<const std::uint64_t> ids,
                      const std::string& what) {
  const auto P = static_cast<std::uint64_t>(comm.size());
  std::vector<int> dest(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) dest[i] = static_cast<int>(mix(ids[i]) % P);
  std::vector<std::uint64_t> mine = exchange_values<std::uint64_t>(comm, ids, dest);
  run_collectively(comm, [&] {
    std::sort(mine.begin(), mine.end());
    const auto dup = std::adjacent_find(mine.begin(), mine.end());
    if (dup != mine.end())
      throw InputError(what + ": ParticleIDs are not unique: ID " + std::to_string(*dup) +
                       " is used more than once; renumber the particles");
  });
}

}  // namespace virial::parallel
