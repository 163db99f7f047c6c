#include "core/particle_store.hpp"

#include <cstdint>
#include <memory>

#include "core/dims.hpp"

namespace virial {

namespace {

//! v[k] = old v[order[k]] for every k. Both passes run on every thread: a
//! pure copy and gather, so the result does not depend on the thread count.
//! The reordering at each tree build touches every field of every particle,
//! and one thread spent 4 % of the cluster example's wall time here.
template <class T>
void gather_in_place(std::vector<T>& v, std::span<const std::uint32_t> order) {
  const auto n = static_cast<std::int64_t>(v.size());
  // Default-initialised (no zero fill): the first pass writes every entry.
  const std::unique_ptr<T[]> old(new T[v.size()]);
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) old[k] = v[k];
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) v[k] = old[order[k]];
}

}  // namespace

template <int Dim>
void ParticleStore<Dim>::permute(std::span<const std::uint32_t> order) {
  if (order.size() != size()) throw std::invalid_argument("ParticleStore::permute: wrong size");
  for_each_field([&](const FieldInfo&, auto& v) {
    if (!v.empty()) gather_in_place(v, order);
  });
}

#define VIRIAL_INSTANTIATE(D) template class ParticleStore<D>;
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial
