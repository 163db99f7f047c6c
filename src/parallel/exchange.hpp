#pragma once
//! Moving particles between processes. Every field of the store travels
//! (ParticleStore::for_each_field), byte for byte, so a field added to the
//! store is exchanged with no change here.
#include <cstdint>
#include <span>
#include <vector>

#include "core/particle_store.hpp"
#include "parallel/communicator.hpp"
#include "parallel/domain.hpp"

namespace virial::parallel {

//! The field groups that any process holds (`local` on this one). Collective.
FieldGroups groups_on_any_process(const Communicator& comm, FieldGroups local);

//! Sends particle i to process dest[i] (0 .. P-1), all fields at once; the
//! store then holds what this process received, ordered by source rank and,
//! within one source, in the source's store order. A field group (gas, sinks,
//! ...) is held afterwards when any process held it (zero for particles from
//! processes without). Returns the number of particles that left this process.
//! Collective.
template <int Dim>
std::size_t exchange_particles(const Communicator& comm, ParticleStore<Dim>& store,
                               std::span<const int> dest);

//! Sends a copy of particle idx[k] to process dest[k], for every k (a particle
//! may go to several processes); returns what this process received, every
//! field, ordered by source rank and within a source by list order. The
//! store is unchanged. All stores must hold the same field groups. `from`
//! (optional) gets the number received from each process. Collective.
template <int Dim>
ParticleStore<Dim> send_copies(const Communicator& comm, const ParticleStore<Dim>& store,
                               std::span<const std::uint32_t> idx, std::span<const int> dest,
                               std::vector<std::size_t>* from = nullptr);

//! Sends values[i] to process dest[i], in the same order as exchange_particles
//! moves the particles (by source rank, then source order), for data that
//! travel with the particles but live outside the store. Collective.
template <class T>
std::vector<T> exchange_values(const Communicator& comm, std::span<const T> values,
                               std::span<const int> dest) {
  const auto P = static_cast<std::size_t>(comm.size());
  std::vector<std::size_t> count(P, 0), next(P, 0);
  for (int r : dest) ++count[r];
  for (std::size_t r = 1; r < P; ++r) next[r] = next[r - 1] + count[r - 1];
  std::vector<T> send(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) send[next[dest[i]]++] = values[i];
  return comm.alltoallv<T>(send, count);
}

//! Sends every particle to the process owning its key in `domain` and then
//! puts the store in key order (ties by ID), so the result does not depend on
//! where the particles came from. `weights` (optional, one per particle)
//! travel along and are replaced by the received ones. Collective.
template <int Dim>
void redistribute(const Communicator& comm, const Domain<Dim>& domain, ParticleStore<Dim>& store,
                  std::vector<double>* weights = nullptr);

//! Bytes one particle takes in an exchange (all allocated fields).
template <int Dim>
std::size_t bytes_per_particle(const ParticleStore<Dim>& store);

}  // namespace virial::parallel
