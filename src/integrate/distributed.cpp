//! A Simulation shared by several processes (docs/notes/parallel.md): the
//! decomposition along the curve, local trees in the global root cell, and
//! the SPH passes over the local particles plus the other processes' ghosts.
//! Gravity's remote part is parallel/let_gravity (called from compute_forces).
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "integrate/simulation.hpp"
#include "parallel/exchange.hpp"
#include "parallel/halo.hpp"
#include "parallel/mesh_processes.hpp"
#include "parallel/store_ops.hpp"
#include "tree/neighbours.hpp"

namespace virial::integrate {

template <int Dim>
void Simulation<Dim>::distribute(const parallel::Communicator& comm) {
  comm_ = comm;
  if (!distributed()) return;
  // Every process has read the same parameters: these refusals are alike everywhere.
  auto refuse = [](const std::string& what) {
    throw InputError(what + " on several processes is not supported yet: run with one process");
  };
  if (params_.tree.leaf_size < 2) refuse("tree.leaf_size = 1");
  // TreePM's mesh: on the processes' slabs (FFTW-MPI), sized for all particles.
  if constexpr (Dim == 3) {
    if (gravity_) gravity_->share_mesh(parallel::mesh_processes(*comm_), global_count());
  }
  // The gas fields must travel alike from every process.
  const bool gas =
      comm_->allreduce(std::uint64_t{store_.has_gas_fields() ? 1u : 0u}, parallel::Op::Max) != 0;
  if (gas != store_.has_gas_fields() || (gas && !hydro_ && params_.hydro.enabled)) {
    ParticleStore<Dim> grown;
    grown.resize(0, gas);
    parallel::append_store(grown, store_);
    store_ = std::move(grown);
    if (params_.hydro.enabled && !hydro_) {
      hydro_ = sph::make_hydro_solver<Dim>(params_.hydro);
      params_.hydro = hydro_->params();
    }
  }
}

template <int Dim>
std::uint64_t Simulation<Dim>::global_count() const {
  const std::uint64_t n = store_.size();
  return distributed() ? comm_->allreduce(n, parallel::Op::Sum) : n;
}

template <int Dim>
void Simulation<Dim>::decompose_and_build() {
  ScopedTimer t(times_.tree);
  domain_ = parallel::decompose(*comm_, store_, box_);
  parallel::redistribute(*comm_, domain_, store_);
  tree_ = tree::build_in_cell(store_, tree::TreeParams{params_.tree.leaf_size, 0}, domain_.root.lo,
                              domain_.root.size);
  store_.pos_at_build = store_.pos;
  wrapped_since_build_ = false;
  ++rebuilds_;
}

template <int Dim>
typename Simulation<Dim>::Halo Simulation<Dim>::with_ghosts(double margin) {
  Halo h;
  h.store = store_;
  h.routes = parallel::halo_routes(*comm_, store_, box_, margin);
  parallel::append_store(h.store,
                         parallel::send_copies(*comm_, store_, h.routes.idx, h.routes.dest));
  h.tree = tree::build_in_cell(h.store, tree::TreeParams{params_.tree.leaf_size, 0},
                               domain_.root.lo, domain_.root.size);
  // The curve sort mixed locals and ghosts (particles drift out of the
  // domain's key range between rebuilds): find the locals by ID.
  std::unordered_map<std::uint64_t, std::uint32_t> at;
  at.reserve(store_.size());
  for (std::size_t i = 0; i < store_.size(); ++i) at[store_.id[i]] = static_cast<std::uint32_t>(i);
  h.local.assign(h.store.size(), 0);
  h.rows.assign(store_.size(), 0);
  std::size_t found = 0;
  for (std::size_t k = 0; k < h.store.size(); ++k) {
    const auto it = at.find(h.store.id[k]);
    if (it == at.end()) continue;
    if (h.local[k]) continue;
    h.rows[it->second] = static_cast<std::uint32_t>(k);
    h.local[k] = 1;
    ++found;
  }
  if (found != store_.size())
    throw RuntimeFailure("distributed SPH: a ghost has the ID of a local particle");
  return h;
}

template <int Dim>
void Simulation<Dim>::refresh_ghosts(Halo& h) {
  const ParticleStore<Dim> fresh =
      parallel::send_copies(*comm_, store_, h.routes.idx, h.routes.dest);
  std::unordered_map<std::uint64_t, std::uint32_t> row;
  row.reserve(fresh.size());
  for (std::size_t k = 0; k < h.store.size(); ++k)
    if (!h.local[k]) row[h.store.id[k]] = static_cast<std::uint32_t>(k);
  std::vector<std::uint32_t> to(fresh.size());
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    const auto it = row.find(fresh.id[i]);
    if (it == row.end()) throw RuntimeFailure("distributed SPH: a ghost update for no ghost");
    to[i] = it->second;
  }
  parallel::copy_rows(h.store, to, fresh);
  parallel::copy_rows(h.store, h.rows, store_);
  tree::update_h_max(h.tree, h.store);
}

template <int Dim>
void Simulation<Dim>::take_locals(const Halo& h) {
  store_ = parallel::select_rows(h.store, h.rows);
}

template <int Dim>
void Simulation<Dim>::distributed_hydro(bool first, std::span<const std::uint8_t> active) {
  // The targets: this process's particles (the active ones with time bins).
  auto targets = [&](const Halo& h) {
    std::vector<std::uint8_t> mask(h.store.size(), 0);
    for (std::size_t i = 0; i < store_.size(); ++i)
      mask[h.rows[i]] = active.empty() || active[i] != 0;
    return mask;
  };
  // Density: ghosts for h up to (1 + margin) times the current; a particle
  // whose h grew beyond that may have missed neighbours, and the pass is
  // repeated with a margin that covers it (GADGET-2 repeats such particles).
  double margin = 0.5;
  Halo h;
  for (int attempt = 0;; ++attempt) {
    h = with_ghosts(margin);
    {
      ScopedTimer t(times_.density);
      density_stats_ = hydro_->density(h.store, h.tree, box_, targets(h));
    }
    double grow = 0;
    for (std::size_t i = 0; i < store_.size(); ++i)
      if (store_.type[i] == ParticleType::Gas && store_.h[i] > 0)
        grow = std::max(grow, h.store.h[h.rows[i]] / store_.h[i]);
    grow = comm_->allreduce(grow, parallel::Op::Max);
    if (grow <= 1 + margin || attempt >= 8) {
      take_locals(h);
      break;
    }
    margin = 1.25 * grow - 1;
  }
  density_stats_.n_grad_h_clamped = static_cast<std::size_t>(
      comm_->allreduce(std::uint64_t{density_stats_.n_grad_h_clamped}, parallel::Op::Sum));
  if (first) hydro_->entropy_from_internal_energy(store_);
  ScopedTimer t(times_.hydro);
  hydro_->update_eos(store_);
  // Forces: the same ghosts, updated (new h, rho, P, grad-h terms): the
  // pairs are within max(h_i, h_j), and no h grew beyond the density pass's
  // margin, so the density halo holds them all.
  refresh_ghosts(h);
  const std::vector<std::uint8_t> mask = targets(h);
  if (active.empty() || !params_.time.limiter) {
    hydro_->forces(h.store, h.tree, box_, mask, nullptr);
    take_locals(h);
    return;
  }
  // The limiter (as compute_forces): the steps of locals and ghosts alike;
  // wake-ups of ghosts go back to their owners.
  std::vector<double> len(h.store.size());
  for (std::size_t i = 0; i < len.size(); ++i)
    len[i] = line_.span(h.store.ti_end[i] - h.store.ti_begin[i]);
  std::fill(h.store.dt_wake.begin(), h.store.dt_wake.end(),
            std::numeric_limits<double>::infinity());
  const sph::StepLimiterData lim{len, params_.time.limiter_factor, h.store.dt_neighbours,
                                 h.store.dt_wake};
  hydro_->forces(h.store, h.tree, box_, mask, &lim);
  take_locals(h);
  return_wake_ups(h.store, h.local);
}

template <int Dim>
void Simulation<Dim>::return_wake_ups(const ParticleStore<Dim>& work,
                                      std::span<const std::uint8_t> local) {
  struct Wake {
    std::uint64_t id;
    double dt;
  };
  // Every process gets every wake-up and keeps those of its particles:
  // between rebuilds a particle stays with its process while it drifts, so
  // domain_.owner_of(its position) need not be the process that holds it
  // (that routing failed a 2-process Boss-Bodenheimer run at step 351).
  // Wake-ups are few (ghosts whose neighbours' steps fell sharply).
  std::vector<Wake> send;
  std::vector<int> dest;
  std::uint64_t sent = 0;
  for (std::size_t k = 0; k < work.size(); ++k) {
    if (local[k] || work.type[k] != ParticleType::Gas || !std::isfinite(work.dt_wake[k])) continue;
    ++sent;
    for (int r = 0; r < comm_->size(); ++r) {
      send.push_back({work.id[k], work.dt_wake[k]});
      dest.push_back(r);
    }
  }
  const std::vector<Wake> got =
      parallel::exchange_values<Wake>(*comm_, std::span<const Wake>(send), dest);
  std::uint64_t taken = 0;
  if (!got.empty()) {
    std::unordered_map<std::uint64_t, std::size_t> at;
    for (std::size_t i = 0; i < store_.size(); ++i) at[store_.id[i]] = i;
    for (const Wake& w : got) {
      const auto it = at.find(w.id);
      if (it == at.end()) continue;  // another process's particle
      store_.dt_wake[it->second] = std::min(store_.dt_wake[it->second], w.dt);
      ++taken;
    }
  }
  std::uint64_t counts[2] = {sent, taken};
  comm_->allreduce(std::span<std::uint64_t>(counts, 2), parallel::Op::Sum);
  if (counts[0] != counts[1])
    throw RuntimeFailure("distributed SPH: a wake-up for no particle or for several");
}

#define VIRIAL_INSTANTIATE(Dim)                                                          \
  template void Simulation<Dim>::distribute(const parallel::Communicator&);              \
  template std::uint64_t Simulation<Dim>::global_count() const;                          \
  template void Simulation<Dim>::decompose_and_build();                                  \
  template typename Simulation<Dim>::Halo Simulation<Dim>::with_ghosts(double);          \
  template void Simulation<Dim>::take_locals(const Halo&);                               \
  template void Simulation<Dim>::refresh_ghosts(Halo&);                                  \
  template void Simulation<Dim>::distributed_hydro(bool, std::span<const std::uint8_t>); \
  template void Simulation<Dim>::return_wake_ups(const ParticleStore<Dim>&,              \
                                                 std::span<const std::uint8_t>);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
