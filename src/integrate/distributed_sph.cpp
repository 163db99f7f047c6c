//! The SPH passes of a Simulation on several processes (docs/notes/parallel.md
//! "SPH passes"): a work store of the reachable local gas and the other
//! processes' ghosts, the density pass (with the neighbour refresh of the
//! time bins), the ghosts' update, the force pass, and what goes back to the
//! ghosts' owners (refresh marks, the limiter's wake-ups).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "integrate/simulation.hpp"
#include "parallel/halo.hpp"
#include "tree/keys.hpp"
#include "tree/neighbours.hpp"

namespace virial::integrate {

namespace {

//! Ghosts to each destination are consecutive in the routes (dest ascending):
//! the counts per process.
std::vector<std::size_t> per_destination(std::span<const int> dest, int P) {
  std::vector<std::size_t> n(static_cast<std::size_t>(P), 0);
  for (const int r : dest) ++n[static_cast<std::size_t>(r)];
  return n;
}

//! Values for some ghosts, back to the processes they came from: for each
//! arrival g (ghosts in arrival order, `from[r]` of them from process r)
//! with value(g) set, the value goes to its source; returns, on the source,
//! (the route entry that sent the ghost, value) for everything received.
template <class T, class Value>
std::vector<std::pair<std::size_t, T>> back_to_sources(const parallel::Communicator& comm,
                                                       const std::vector<std::size_t>& from,
                                                       const parallel::HaloRoutes& routes,
                                                       std::size_t n_arrivals, Value&& value) {
  struct Entry {
    std::uint64_t at;  // position among what the source sent here
    T value;
  };
  const int P = comm.size();
  std::vector<std::size_t> first(static_cast<std::size_t>(P) + 1, 0);
  for (int r = 0; r < P; ++r) first[r + 1] = first[r] + from[static_cast<std::size_t>(r)];
  std::vector<Entry> send;
  std::vector<std::size_t> count(static_cast<std::size_t>(P), 0);
  int r = 0;
  for (std::size_t g = 0; g < n_arrivals; ++g) {
    while (g >= first[static_cast<std::size_t>(r) + 1]) ++r;
    const std::optional<T> v = value(g);
    if (!v) continue;
    send.push_back({g - first[static_cast<std::size_t>(r)], *v});
    ++count[static_cast<std::size_t>(r)];
  }
  std::vector<std::size_t> got_from;
  const std::vector<Entry> got = comm.alltoallv<Entry>(send, count, &got_from);
  // Route entries to process q are consecutive (dest ascending).
  std::vector<std::size_t> route_first(static_cast<std::size_t>(P) + 1, 0);
  const std::vector<std::size_t> n = per_destination(routes.dest, P);
  for (int q = 0; q < P; ++q) route_first[q + 1] = route_first[q] + n[static_cast<std::size_t>(q)];
  std::vector<std::pair<std::size_t, T>> out;
  out.reserve(got.size());
  std::size_t k = 0;
  for (int q = 0; q < P; ++q)
    for (std::size_t c = 0; c < got_from[static_cast<std::size_t>(q)]; ++c, ++k) {
      const std::size_t e = route_first[static_cast<std::size_t>(q)] + got[k].at;
      if (e >= route_first[static_cast<std::size_t>(q) + 1])
        throw RuntimeFailure("distributed SPH: a value for an unknown ghost");
      out.emplace_back(e, got[k].value);
    }
  return out;
}

}  // namespace

template <int Dim>
typename Simulation<Dim>::Halo Simulation<Dim>::with_ghosts(double margin,
                                                            std::span<const std::uint8_t> active) {
  ScopedTimer t(dist_times_.halo);
  ScopedSent sent(comm_->traffic(), dist_times_.halo_sent);
  auto is_target = [&](std::size_t i) { return active.empty() || active[i] != 0; };
  auto step_of = [&](std::size_t i) { return line_.span(store_.ti_end[i] - store_.ti_begin[i]); };
  Halo h;
  parallel::TargetHalo th = parallel::target_halo(*comm_, store_, tree_, box_, active, margin);
  h.routes = std::move(th.routes);
  // The ghosts: only the fields the passes read (the locals' rows below are
  // filled from the same records).
  using Rec = parallel::GhostRecord<Dim>;
  auto record_of = [&](std::uint32_t i) {
    Rec r{};
    for (int d = 0; d < Dim; ++d) {
      r.pos[d] = store_.pos[i][d];
      r.vel[d] = store_.vel[i][d];
    }
    for (std::size_t f = 0; f < parallel::kGhostFieldCount; ++f)
      r.field[f] = (store_.*parallel::kGhostFields<Dim>[f])[i];
    r.step = step_of(i);
    r.id = store_.id[i];
    r.target = is_target(i) ? 1 : 0;
    return r;
  };
  std::vector<Rec> send(h.routes.idx.size());
  for (std::size_t k = 0; k < send.size(); ++k) send[k] = record_of(h.routes.idx[k]);
  h.route_target.resize(send.size());
  for (std::size_t k = 0; k < send.size(); ++k) h.route_target[k] = send[k].target;
  const std::vector<Rec> got =
      comm_->alltoallv<Rec>(send, per_destination(h.routes.dest, comm_->size()), &h.from);
  const std::size_t nl = th.local.size(), ng = got.size(), n = nl + ng;
  dist_times_.ghosts += ng;

  // Rows in curve order (key, then locals before ghosts in arrival order):
  // tree::build_in_cell then keeps that order, and the passes sum the
  // neighbours in the one-process order.
  std::vector<Vec<Dim>> pos(n);
  for (std::size_t k = 0; k < nl; ++k) pos[k] = store_.pos[th.local[k]];
  for (std::size_t g = 0; g < ng; ++g)
    for (int d = 0; d < Dim; ++d) pos[nl + g][d] = got[g].pos[d];
  std::vector<std::uint64_t> keys;
  tree::compute_keys<Dim>(pos, domain_.root.lo, domain_.root.size, keys);
  std::vector<std::uint32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = static_cast<std::uint32_t>(k);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return keys[a] < keys[b] || (keys[a] == keys[b] && a < b);
  });

  ParticleStore<Dim>& w = h.store;
  w.resize(0, true);  // every field empty; the passes' ones sized below
  w.pos.resize(n);
  w.vel.resize(n);
  w.acc.assign(n, Vec<Dim>::Zero());
  w.mass.resize(n);
  w.id.resize(n);
  w.type.assign(n, ParticleType::Gas);
  for (auto* v : {&w.h, &w.rho, &w.entropy, &w.u, &w.pressure, &w.grad_h, &w.div_v, &w.curl_v,
                  &w.v_sig, &w.dentropy_dt, &w.dt_neighbours, &w.dt_wake, &w.alpha_visc,
                  &w.div_v_prev, &w.visc_limiter, &w.alpha_cond, &w.alpha_cond_source})
    v->assign(n, 0.0);
  // MHD: the field and psi / c_h of every row (the force pass reads them of
  // ghosts; no pass before it changes them), in a message of their own so
  // that runs without a field send none.
  std::vector<MagneticGhost> field_got;
  if (magnetic()) {
    w.hold(FieldGroup::Magnetic);
    if constexpr (Dim < 3) w.hold(FieldGroup::OutOfPlane);
    std::vector<MagneticGhost> field_send(h.routes.idx.size());
    for (std::size_t k = 0; k < field_send.size(); ++k)
      field_send[k] = magnetic_ghost(h.routes.idx[k]);
    field_got =
        comm_->alltoallv<MagneticGhost>(field_send, per_destination(h.routes.dest, comm_->size()));
    if (field_got.size() != ng) throw RuntimeFailure("distributed SPH: magnetic ghosts lost");
  }
  auto put_field = [&](std::size_t k, const MagneticGhost& m) {
    for (int d = 0; d < 3; ++d) w.b_field[k][d] = m.b[d];
    w.psi[k] = m.psi;
    if constexpr (Dim < 3)
      for (int d = 0; d < 3; ++d) w.vel_out[k][d] = m.v_out[d];
  };
  h.local.assign(n, 0);
  h.at.assign(n, 0);
  h.target.assign(n, 0);
  h.step.assign(n, 0.0);
  h.ghost_row.assign(ng, 0);
  h.ghost_target.assign(ng, 0);
  auto put_row = [&](std::size_t k, const Rec& r) {
    for (int d = 0; d < Dim; ++d) w.vel[k][d] = r.vel[d];
    for (std::size_t f = 0; f < parallel::kGhostFieldCount; ++f)
      (w.*parallel::kGhostFields<Dim>[f])[k] = r.field[f];
    w.id[k] = r.id;
    h.step[k] = r.step;
  };
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t o = order[k];
    w.pos[k] = pos[o];
    if (o < nl) {
      // A local row: its record, and what the passes read only of locals.
      const std::uint32_t i = th.local[o];
      put_row(k, record_of(i));
      w.pressure[k] = store_.pressure[i];
      w.u[k] = store_.u[i];
      w.v_sig[k] = store_.v_sig[i];
      w.dt_neighbours[k] = store_.dt_neighbours[i];
      h.local[k] = 1;
      h.at[k] = i;
      h.target[k] = is_target(i) ? 1 : 0;
      if (magnetic()) put_field(k, magnetic_ghost(i));
    } else {
      const std::uint32_t g = o - static_cast<std::uint32_t>(nl);
      put_row(k, got[g]);
      if (magnetic()) put_field(k, field_got[g]);
      h.at[k] = g;
      h.ghost_row[g] = static_cast<std::uint32_t>(k);
      h.ghost_target[g] = got[g].target;
    }
  }
  h.tree = tree::build_in_cell(w, tree::TreeParams{params_.tree.leaf_size, 0}, domain_.root.lo,
                               domain_.root.size);
  return h;
}

template <int Dim>
void Simulation<Dim>::refresh_ghosts(Halo& h) {
  ScopedTimer t(dist_times_.halo);
  ScopedSent sent(comm_->traffic(), dist_times_.halo_sent);
  using parallel::GhostUpdate, parallel::kGhostFields, parallel::kGhostFieldCount,
      parallel::kGhostUpdatedFrom;
  // The owners' targets among the ghosts, in route order (the receivers'
  // arrival order, filtered alike by the flags they got).
  std::vector<GhostUpdate> send;
  std::vector<std::size_t> count(static_cast<std::size_t>(comm_->size()), 0);
  for (std::size_t k = 0; k < h.routes.idx.size(); ++k) {
    const std::uint32_t i = h.routes.idx[k];
    if (!h.route_target[k]) continue;
    GhostUpdate& x = send.emplace_back();
    for (std::size_t f = kGhostUpdatedFrom; f < kGhostFieldCount; ++f)
      x.field[f - kGhostUpdatedFrom] = (store_.*kGhostFields<Dim>[f])[i];
    ++count[static_cast<std::size_t>(h.routes.dest[k])];
  }
  const std::vector<GhostUpdate> got = comm_->alltoallv<GhostUpdate>(send, count);
  dist_times_.ghost_updates += got.size();
  ParticleStore<Dim>& w = h.store;
  std::size_t u = 0;
  for (std::size_t g = 0; g < h.ghost_row.size(); ++g) {
    if (!h.ghost_target[g]) continue;
    if (u == got.size()) throw RuntimeFailure("distributed SPH: ghost updates lost");
    const GhostUpdate& x = got[u++];
    const std::uint32_t k = h.ghost_row[g];
    for (std::size_t f = kGhostUpdatedFrom; f < kGhostFieldCount; ++f)
      (w.*kGhostFields<Dim>[f])[k] = x.field[f - kGhostUpdatedFrom];
  }
  if (u != got.size()) throw RuntimeFailure("distributed SPH: ghost updates for no ghost");
  // The locals' A (the first pass derives it from u) and alpha_visc (updated
  // after the density pass); then P by the EOS for
  // every row, the arithmetic store_ had.
  for (std::size_t k = 0; k < w.size(); ++k)
    if (h.local[k]) {
      w.entropy[k] = store_.entropy[h.at[k]];
      w.alpha_visc[k] = store_.alpha_visc[h.at[k]];
    }
  hydro_->update_eos(w);
  tree::update_h_max(h.tree, w);
}

template <int Dim>
std::vector<std::uint8_t> Simulation<Dim>::markable_gas(double margin,
                                                        std::span<const std::uint8_t> active) {
  ScopedTimer t(dist_times_.halo);
  ScopedSent sent(comm_->traffic(), dist_times_.halo_sent);
  // The gas within (1 + margin) max(h_j, h_max(box)) of the active
  // particles' boxes, here (local) and on the other processes (the routes):
  // everything their density pass can mark, r_ij < h_i, while no h_i grows
  // beyond (1 + margin) times the current.
  const parallel::TargetHalo th =
      parallel::target_halo(*comm_, store_, tree_, box_, active, margin);
  std::vector<std::uint8_t> out(active.begin(), active.end());
  for (const std::uint32_t i : th.local) out[i] = 1;
  for (const std::uint32_t i : th.routes.idx) out[i] = 1;
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = out[i] && store_.type[i] == ParticleType::Gas;
  return out;
}

template <int Dim>
void Simulation<Dim>::guess_missing_h() {
  // ICs without h (GADGET ICs usually have none): one process guesses h in
  // the density pass from its tree's leaf, but here the halo is sized by h
  // before that pass, and h = 0 would bring no ghosts. The same guess from
  // this process's local tree (in the global root cell: the one-process
  // leaves away from the domain's edge); the margin loop then covers any
  // growth, and h converges to the one-process value within
  // hydro.h_tolerance rather than bit for bit.
  std::uint64_t missing = 0;
  for (std::size_t i = 0; i < store_.size(); ++i)
    missing += store_.type[i] == ParticleType::Gas && !(store_.h[i] > 0);
  if (comm_->allreduce(missing, parallel::Op::Sum) == 0) return;
  const double n_ngb = hydro_->params().neighbours(Dim);
  // The density pass's cap (sph/density_pass.hpp, cap_h).
  const double h_cap =
      box_.periodic ? 0.5 * box_.size.minCoeff() * (1.0 - 1e-6) : 2.0 * tree_.root_size;
  for (const std::int32_t n : tree_.leaves)
    for (std::uint32_t i = tree_.begin[n]; i < tree_.end[n]; ++i)
      if (store_.type[i] == ParticleType::Gas && !(store_.h[i] > 0))
        store_.h[i] =
            sph::leaf_guess_h<Dim>(tree_.count(n), 2.0 * tree_.half_size[n], n_ngb, h_cap);
  tree::update_h_max(tree_, store_);
}

template <int Dim>
void Simulation<Dim>::distributed_hydro(bool first, std::span<const std::uint8_t> active,
                                        bool refresh_neighbours) {
  if (first) guess_missing_h();
  // Time bins with time.refresh_neighbours (as compute_forces): the active
  // particles' density pass marks the gas within their h, here or as ghosts
  // on other processes, and the marked inactive particles get their density
  // in a second pass. One work store serves both: its targets are the active
  // particles and all the gas these can mark, so it holds the neighbours of
  // either (and the force pass's).
  const bool refresh = refresh_neighbours && !active.empty();
  auto is_active = [&](std::size_t i) { return active.empty() || active[i] != 0; };
  // The largest h_new / h_old of the rows in `mask`, over all processes.
  auto growth = [&](const Halo& h, std::span<const std::uint8_t> mask) {
    double grow = 0;
    for (std::size_t k = 0; k < h.store.size(); ++k)
      if (mask[k] && store_.h[h.at[k]] > 0) grow = std::max(grow, h.store.h[k] / store_.h[h.at[k]]);
    return comm_->allreduce(grow, parallel::Op::Max);
  };
  // Ghosts for h up to (1 + margin) times the current; a particle whose h
  // grew beyond that may have missed neighbours, and the passes are repeated
  // with a margin that covers it (GADGET-2 repeats such particles).
  double margin = 0.5;
  Halo h;
  std::vector<std::uint8_t> solved;  // per row: its density computed here
  std::uint64_t refreshed = 0;
  // grow is alike on every process (a reduction): all retry, or all throw.
  auto halo_too_small = [&](double grow) {
    return RuntimeFailure(
        "distributed SPH: a smoothing length grew by a factor " + format_double(grow) +
        " in the density pass at t = " + format_double(time_) + ", beyond the halo margin (" +
        format_double(1 + margin) + ") after " + std::to_string(halo_attempts_ + 1) +
        (halo_attempts_ == 0 ? " try" : " tries") +
        ", so its neighbours on other processes may be missing; check the ICs' "
        "SmoothingLength (without it h is guessed) and hydro.n_ngb, or run on fewer processes");
  };
  for (int attempt = 0;; ++attempt) {
    ScopedTimer t(times_.density);
    const bool last = attempt >= halo_attempts_;
    const std::vector<std::uint8_t> targets =
        refresh ? markable_gas(margin, active)
                : std::vector<std::uint8_t>(active.begin(), active.end());
    h = with_ghosts(margin, targets);
    solved.assign(h.store.size(), 0);
    for (std::size_t k = 0; k < solved.size(); ++k)
      solved[k] = h.target[k] && is_active(h.at[k]) && h.local[k];
    std::vector<std::uint8_t> near(refresh ? h.store.size() : 0, 0);
    density_stats_ = hydro_->density(h.store, h.tree, box_, solved, near);
    double grow = growth(h, solved);
    if (grow > 1 + margin) {
      if (last) throw halo_too_small(grow);
      margin = 1.25 * grow - 1;
      continue;
    }
    if (!refresh) break;
    // The marks, at their owners: the marked inactive gas is among this work
    // store's local targets (within h_i <= (1 + margin) h_i(old) of an active i).
    const std::vector<std::uint8_t> mine = owners_marks(h, near);
    std::vector<std::uint8_t> marked(h.store.size(), 0);
    std::uint64_t in_store = 0, wanted = 0;
    for (std::size_t k = 0; k < marked.size(); ++k) {
      if (!h.local[k] || !h.target[k]) continue;
      const std::uint32_t i = h.at[k];
      marked[k] = mine[i] && !active[i];
      in_store += marked[k];
    }
    for (std::size_t i = 0; i < mine.size(); ++i)
      wanted += mine[i] && !active[i] && store_.type[i] == ParticleType::Gas;
    if (!parallel::all_true(*comm_, in_store == wanted))  // every process alike
      throw RuntimeFailure(
          "distributed SPH: a neighbour marked for time.refresh_neighbours lies outside the work "
          "store (h grew beyond the halo's margin in 8 attempts); time.refresh_neighbours = false "
          "avoids this pass");
    refreshed = in_store;
    if (in_store > 0)
      sph::add_warning_counts(density_stats_, hydro_->density(h.store, h.tree, box_, marked));
    for (std::size_t k = 0; k < solved.size(); ++k) solved[k] = solved[k] || marked[k];
    grow = growth(h, marked);
    if (grow <= 1 + margin) break;
    if (last) throw halo_too_small(grow);
    margin = 1.25 * grow - 1;
  }
  neighbour_refreshes_ += refreshed;
  ParticleStore<Dim>& w = h.store;
  // The results of the rows in `mask` to the store: f(row, index in store_).
  auto to_store = [&](std::span<const std::uint8_t> mask, auto&& f) {
    for (std::size_t k = 0; k < w.size(); ++k)
      if (mask[k]) f(k, h.at[k]);
  };
  to_store(solved, [&](std::size_t k, std::uint32_t i) {
    for (std::size_t f = parallel::kGhostUpdatedFrom; f < parallel::kGhostResultsEnd; ++f)
      (store_.*parallel::kGhostFields<Dim>[f])[i] = (w.*parallel::kGhostFields<Dim>[f])[k];
    store_.visc_limiter[i] = w.visc_limiter[k];  // read only by the owner's viscosity update
  });
  density_stats_.n_grad_h_clamped = static_cast<std::size_t>(
      comm_->allreduce(std::uint64_t{density_stats_.n_grad_h_clamped}, parallel::Op::Sum));
  density_stats_.n_capped = static_cast<std::size_t>(
      comm_->allreduce(std::uint64_t{density_stats_.n_capped}, parallel::Op::Sum));
  if (first) hydro_->entropy_from_internal_energy(store_);
  ScopedTimer t(times_.hydro);
  hydro_->update_eos(store_);
  // The active particles' alpha_visc, here; refresh_ghosts takes it to the
  // rows and ghosts that the force pass reads.
  // The switch runs on physical time (cosmic time in comoving runs).
  hydro_->update_viscosity(store_, active, coord_.time(time_), first);
  // Forces: the same ghosts, updated: the pairs are within max(h_i, h_j),
  // and no h grew beyond the density pass's margin, so the density halo
  // holds them all. Their targets: the active particles only.
  refresh_ghosts(h);
  std::vector<std::uint8_t> force_target(w.size(), 0);
  for (std::size_t k = 0; k < w.size(); ++k)
    force_target[k] = h.target[k] && h.local[k] && is_active(h.at[k]);
  const bool limit = !active.empty() && params_.time.limiter;
  if (!limit) {
    hydro_->forces(w, h.tree, box_, force_target, nullptr);
  } else {
    // The limiter (as compute_forces): the steps of locals and ghosts alike;
    // the wake-ups follow once the new steps are chosen (block_step.cpp).
    const sph::StepLimiterData lim{h.step, params_.time.limiter_factor, w.dt_neighbours, w.dt_wake};
    hydro_->forces(w, h.tree, box_, force_target, &lim);
  }
  to_store(force_target, [&](std::size_t k, std::uint32_t i) {
    store_.acc[i] = w.acc[k];
    store_.v_sig[i] = w.v_sig[k];
    store_.dentropy_dt[i] = w.dentropy_dt[k];
    store_.alpha_cond_source[i] = w.alpha_cond_source[k];
    store_.force_cost[i] += w.force_cost[k];  // the force pass's pairs (work weights)
    if (magnetic()) {
      store_.db_dt[i] = w.db_dt[k];
      store_.dpsi_dt[i] = w.dpsi_dt[k];
      store_.div_b[i] = w.div_b[k];
      if constexpr (Dim < 3) store_.acc_out[i] = w.acc_out[k];
    }
    if (limit) {
      store_.dt_neighbours[i] = w.dt_neighbours[k];
      store_.dt_wake[i] = w.dt_wake[k];  // the longest neighbour step, until the wake-up pass
    }
  });
}

template <int Dim>
std::vector<std::uint8_t> Simulation<Dim>::owners_marks(const Halo& h,
                                                        std::span<const std::uint8_t> marks) {
  ScopedSent sent(comm_->traffic(), dist_times_.halo_sent);
  std::vector<std::uint8_t> mine(store_.size(), 0);
  for (std::size_t k = 0; k < h.store.size(); ++k)
    if (h.local[k] && marks[k]) mine[h.at[k]] = 1;
  const auto got = back_to_sources<std::uint8_t>(*comm_, h.from, h.routes, h.ghost_row.size(),
                                                 [&](std::size_t g) -> std::optional<std::uint8_t> {
                                                   if (!marks[h.ghost_row[g]]) return std::nullopt;
                                                   return std::uint8_t{1};
                                                 });
  for (const auto& [e, v] : got) mine[h.routes.idx[e]] = 1;
  return mine;
}

template <int Dim>
void Simulation<Dim>::return_wake_ups(const Halo& h) {
  ScopedTimer t(dist_times_.halo);
  ScopedSent sent(comm_->traffic(), dist_times_.halo_sent);
  // Locals: the pass's values (infinity: not woken), as one process's fill.
  for (std::size_t i = 0; i < store_.size(); ++i)
    if (store_.type[i] == ParticleType::Gas)
      store_.dt_wake[i] = std::numeric_limits<double>::infinity();
  const ParticleStore<Dim>& w = h.store;
  for (std::size_t k = 0; k < w.size(); ++k)
    if (h.local[k]) store_.dt_wake[h.at[k]] = w.dt_wake[k];
  // Ghosts: back to their owners, each keeps the smallest.
  const auto got = back_to_sources<double>(*comm_, h.from, h.routes, h.ghost_row.size(),
                                           [&](std::size_t g) -> std::optional<double> {
                                             const double dt = w.dt_wake[h.ghost_row[g]];
                                             if (!std::isfinite(dt)) return std::nullopt;
                                             return dt;
                                           });
  for (const auto& [e, dt] : got) {
    const std::uint32_t i = h.routes.idx[e];
    store_.dt_wake[i] = std::min(store_.dt_wake[i], dt);
  }
}

#define VIRIAL_INSTANTIATE(Dim)                                                                    \
  template typename Simulation<Dim>::Halo Simulation<Dim>::with_ghosts(                            \
      double, std::span<const std::uint8_t>);                                                      \
  template void Simulation<Dim>::refresh_ghosts(Halo&);                                            \
  template void Simulation<Dim>::guess_missing_h();                                                \
  template void Simulation<Dim>::distributed_hydro(bool, std::span<const std::uint8_t>, bool);     \
  template std::vector<std::uint8_t> Simulation<Dim>::markable_gas(double,                         \
                                                                   std::span<const std::uint8_t>); \
  template std::vector<std::uint8_t> Simulation<Dim>::owners_marks(const Halo&,                    \
                                                                   std::span<const std::uint8_t>); \
  template void Simulation<Dim>::return_wake_ups(const Halo&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
