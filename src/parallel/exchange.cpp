//! Particle exchange: packs every store field of the leaving particles into
//! one byte buffer per destination, one all-to-all, and unpacks (parallel/exchange.hpp).
#include "parallel/exchange.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <type_traits>

#include "core/dims.hpp"
#include "parallel/store_ops.hpp"

namespace virial::parallel {

namespace {

template <class V>
using elem_t = typename std::decay_t<V>::value_type;

// A field is part of the exchange record when it is allocated for the store
// (also when the store has no particles, so that the layout is the same on
// every process).
template <int Dim>
bool carried(const ParticleStore<Dim>& s, const FieldInfo& info) {
  return s.holds(info);
}

}  // namespace

FieldGroups groups_on_any_process(const Communicator& comm, FieldGroups local) {
  constexpr int kBits = 8;
  std::uint64_t held[kBits];
  for (int b = 0; b < kBits; ++b) held[b] = (local.bits() >> b) & 1u;
  comm.allreduce(std::span<std::uint64_t>(held, kBits), Op::Max);
  std::uint64_t bits = 0;
  for (int b = 0; b < kBits; ++b) bits |= held[b] << b;
  return FieldGroups::from_bits(bits);
}

template <int Dim>
std::size_t bytes_per_particle(const ParticleStore<Dim>& store) {
  std::size_t b = 0;
  store.for_each_field([&](const FieldInfo& info, const auto& v) {
    if (carried(store, info)) b += sizeof(elem_t<decltype(v)>);
  });
  return b;
}

template <int Dim>
ParticleStore<Dim> send_copies(const Communicator& comm, const ParticleStore<Dim>& store,
                               std::span<const std::uint32_t> idx, std::span<const int> dest,
                               std::vector<std::size_t>* from) {
  const auto P = static_cast<std::size_t>(comm.size());
  const std::size_t n = idx.size();
  const std::size_t rec = bytes_per_particle(store);
  // The same record on every process (equal sizes, then equal fields).
  if (comm.allreduce(std::uint64_t{rec}, Op::Min) != comm.allreduce(std::uint64_t{rec}, Op::Max))
    throw std::invalid_argument("send_copies: the stores differ in their gas fields");
  // Copies in destination order (stable: list order within a destination).
  std::vector<std::size_t> count(P, 0);
  for (int r : dest) ++count[r];
  std::vector<std::size_t> start(P + 1, 0);
  for (std::size_t r = 0; r < P; ++r) start[r + 1] = start[r] + count[r];
  std::vector<std::size_t> slot(n);
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < n; ++k) slot[k] = next[dest[k]]++;
  }
  // Fields are copied as bytes (Eigen's fixed-size vectors are plain doubles),
  // so every value arrives bit for bit. Field-major within each destination's
  // block: [field f of its k particles] ...
  std::vector<std::byte> send(n * rec);
  std::size_t field_off = 0;  // bytes of the fields before this one, per particle
  store.for_each_field([&](const FieldInfo& info, const auto& v) {
    if (!carried(store, info)) return;
    constexpr std::size_t sz = sizeof(elem_t<decltype(v)>);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t r = dest[k];
      std::memcpy(send.data() + start[r] * rec + field_off * count[r] + (slot[k] - start[r]) * sz,
                  static_cast<const void*>(&v[idx[k]]), sz);
    }
    field_off += sz;
  });
  std::vector<std::size_t> send_bytes(P), recv_bytes;
  for (std::size_t r = 0; r < P; ++r) send_bytes[r] = count[r] * rec;
  const auto recv = comm.alltoallv_bytes(send, send_bytes, recv_bytes);
  std::size_t m = 0;
  for (auto b : recv_bytes) m += rec ? b / rec : 0;
  if (from) {
    from->resize(P);
    for (std::size_t r = 0; r < P; ++r) (*from)[r] = rec ? recv_bytes[r] / rec : 0;
  }
  ParticleStore<Dim> out;
  out.resize(m, store.groups());
  field_off = 0;
  out.for_each_field([&](const FieldInfo& info, auto& v) {
    if (!carried(out, info)) return;
    constexpr std::size_t sz = sizeof(elem_t<decltype(v)>);
    std::size_t base = 0, j = 0;
    for (std::size_t r = 0; r < P; ++r) {
      const std::size_t k_r = rec ? recv_bytes[r] / rec : 0;
      for (std::size_t k = 0; k < k_r; ++k, ++j)
        std::memcpy(static_cast<void*>(&v[j]), recv.data() + base + field_off * k_r + k * sz, sz);
      base += recv_bytes[r];
    }
    field_off += sz;
  });
  return out;
}

template <int Dim>
std::size_t exchange_particles(const Communicator& comm, ParticleStore<Dim>& store,
                               std::span<const int> dest) {
  const std::size_t n = store.size();
  const auto P = static_cast<std::size_t>(comm.size());
  bool ok = dest.size() == n;
  for (int r : dest) ok = ok && r >= 0 && static_cast<std::size_t>(r) < P;
  store.for_each_field([&](const FieldInfo& info, const auto& v) {
    ok = ok && v.size() == (carried(store, info) ? n : 0);
  });
  if (!all_true(comm, ok))
    throw std::invalid_argument("exchange_particles: a destination or field size is wrong");
  // The record layout must be the same everywhere: every field group that
  // any process holds (the gained groups' fields are zeros).
  store.set_groups(groups_on_any_process(comm, store.groups()));
  // Only the leaving particles travel; those that stay keep their place
  // among the arrivals (by source rank: after the lower ranks').
  std::vector<std::uint32_t> leave, stay;
  std::vector<int> to;
  for (std::size_t i = 0; i < n; ++i) {
    if (dest[i] == comm.rank()) {
      stay.push_back(static_cast<std::uint32_t>(i));
    } else {
      leave.push_back(static_cast<std::uint32_t>(i));
      to.push_back(dest[i]);
    }
  }
  std::vector<std::size_t> from;
  ParticleStore<Dim> got = send_copies(comm, store, leave, to, &from);
  if (leave.empty() && got.size() == 0) return 0;
  std::size_t below = 0;
  for (int r = 0; r < comm.rank(); ++r) below += from[static_cast<std::size_t>(r)];
  // In place, field by field: the staying particles move up (stable), then
  // right past the arrivals from lower ranks. A rebuild moves only the few
  // particles that crossed a cut, and the whole store is not copied (it
  // was: 2 % of an Evrard 1e5 run on 2 processes, docs/benchmarks.md).
  const std::size_t n_stay = stay.size(), m = got.size() + n_stay;
  std::vector<const void*> arrived;
  got.for_each_field([&](const FieldInfo&, const auto& v) { arrived.push_back(&v); });
  std::size_t f = 0;
  store.for_each_field([&](const FieldInfo& info, auto& v) {
    using Vt = std::decay_t<decltype(v)>;
    const Vt& g = *static_cast<const Vt*>(arrived[f++]);
    if (!carried(store, info)) return;
    std::size_t w = 0;
    for (const std::uint32_t i : stay) v[w++] = v[i];
    v.resize(m);
    std::move_backward(v.begin(), v.begin() + n_stay, v.begin() + below + n_stay);
    std::copy(g.begin(), g.begin() + below, v.begin());
    std::copy(g.begin() + below, g.end(), v.begin() + below + n_stay);
  });
  return leave.size();
}

template <int Dim>
void redistribute(const Communicator& comm, const Domain<Dim>& domain, ParticleStore<Dim>& store,
                  std::vector<double>* weights) {
  if (domain.pieces() != comm.size())
    throw std::invalid_argument("redistribute: the domain was cut for another process count");
  const std::size_t n = store.size();
  std::vector<int> dest(n);
  for (std::size_t i = 0; i < n; ++i) dest[i] = domain.owner_of(store.pos[i]);
  if (weights && weights->size() != n)
    throw std::invalid_argument("redistribute: one weight per particle needed");
  if (weights) *weights = exchange_values<double>(comm, *weights, dest);
  exchange_particles(comm, store, dest);
  // Key order, ties by ID: independent of the arrival order.
  const std::size_t m = store.size();
  std::vector<std::uint64_t> keys(m);
  for (std::size_t i = 0; i < m; ++i) keys[i] = domain.key(store.pos[i]);
  std::vector<std::uint32_t> order(m);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    if (keys[a] != keys[b]) return keys[a] < keys[b];
    if (store.id[a] != store.id[b]) return store.id[a] < store.id[b];
    return a < b;
  });
  bool sorted = true;
  for (std::size_t k = 0; k < m && sorted; ++k) sorted = order[k] == k;
  if (!sorted) store.permute(order);
  if (weights) {
    std::vector<double> w(m);
    for (std::size_t k = 0; k < m; ++k) w[k] = (*weights)[order[k]];
    *weights = std::move(w);
  }
}

#define VIRIAL_INSTANTIATE(D)                                                                    \
  template std::size_t bytes_per_particle<D>(const ParticleStore<D>&);                           \
  template ParticleStore<D> send_copies<D>(const Communicator&, const ParticleStore<D>&,         \
                                           std::span<const std::uint32_t>, std::span<const int>, \
                                           std::vector<std::size_t>*);                           \
  template std::size_t exchange_particles<D>(const Communicator&, ParticleStore<D>&,             \
                                             std::span<const int>);                              \
  template void redistribute<D>(const Communicator&, const Domain<D>&, ParticleStore<D>&,        \
                                std::vector<double>*);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::parallel
