//! The Simulation's hooks into stellar feedback (src/feedback;
//! docs/physics.md §29): the checks and the solver at construction; after
//! star formation at each step, the supernovae of the stars whose age
//! reached the delay. Each goes to the star's n_ngb nearest gas particles
//! over all processes (the events are shared, the distances merged), each
//! neighbour takes what the model gives it for the pair's own draw, and a
//! heated particle in mid-step has its step cut so that its first new step
//! resolves its new sound speed; the limiter then wakes its neighbours.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "integrate/gas_module_checks.hpp"
#include "integrate/simulation.hpp"
#include "tree/neighbours.hpp"

namespace virial::integrate {
namespace {

//! One star's supernovae: where, how much energy, and the radius that holds
//! its neighbours (grown until it does).
struct Supernova {
  std::array<double, 3> pos{};
  double energy = 0;
  double radius = 0;
  std::uint64_t star_id = 0;
};

//! What process r sends, every process receives: the events of all of them.
template <class T>
std::vector<T> share(const parallel::Communicator& comm, const std::vector<T>& mine) {
  const auto p = static_cast<std::size_t>(comm.size());
  std::vector<T> send;
  send.reserve(mine.size() * p);
  for (std::size_t r = 0; r < p; ++r) send.insert(send.end(), mine.begin(), mine.end());
  const std::vector<std::size_t> counts(p, mine.size());
  return comm.alltoallv(std::span<const T>(send), std::span<const std::size_t>(counts));
}

//! A distance from one event to one of its candidate gas particles.
struct EventDistance {
  std::uint64_t event = 0;
  double r = 0;
};

}  // namespace

template <int Dim>
void Simulation<Dim>::setup_feedback() {
  const feedback::FeedbackParams& p = params_.feedback;
  if (!p.enabled) return;
  p.validate();
  require_physical_3d_gas("feedback.enabled", params_.units.has_value(), Dim, params_.hydro.enabled,
                          "the supernova energy is in erg, the delay in Myr", "",
                          "it heats the gas around the stars");
  if (hydro_ && !hydro_->evolves_entropy())
    throw InputError("feedback.enabled = true needs gas that evolves its entropy (hydro.eos = \"" +
                     params_.hydro.eos +
                     "\" takes u from the density, so heating would be undone): use "
                     "hydro.eos = \"adiabatic\"");
  if (star_formation_ && star_formation_->holds_supernova_energy())
    throw InputError(
        "feedback.enabled = true with star_formation.model = \"" + params_.star_formation.model +
        "\": that model's effective pressure already holds the supernova energy of its stars "
        "(Springel & Hernquist 2003), so feedback would count it twice; use star_formation.model "
        "= \"schmidt\" with feedback, or set feedback.enabled = false");
  if (params_.time.block_steps && !params_.time.limiter)
    throw InputError(
        "feedback.enabled = true with time.block_steps = true needs time.limiter = true: a heated "
        "particle's neighbours on long steps would not see it until their steps end (Durier & "
        "Dalla Vecchia 2012)");
  const double h = params_.cosmology.enabled ? params_.cosmology.h : 1.0;
  const UnitSystem& u = *params_.units;
  feedback_ = feedback::make_feedback_solver(
      p, params_.hydro.gamma,
      {u.mass_in_g / h, u.velocity_in_cm_per_s * u.velocity_in_cm_per_s, u.time_in_s() / h});
}

template <int Dim>
void Simulation<Dim>::stellar_feedback() {
  if (!feedback_) return;  // alike on every process
  ScopedTimer t(times_.integrate);
  const double now = coord_.time(time_);
  const double since = feedback_until_;
  feedback_until_ = now;
  const double delay = feedback_->delay();
  // The stars that reach the delay in (since, now], in ID order everywhere.
  std::vector<Supernova> mine;
  for (std::size_t s = 0; s < store_.size(); ++s) {
    if (store_.type[s] != ParticleType::Star) continue;
    const double born = coord_.comoving() ? coord_.time(std::log(store_.formation_time[s]))
                                          : store_.formation_time[s];
    if (!(born + delay > since && born + delay <= now)) continue;
    Supernova e;
    for (int d = 0; d < Dim; ++d) e.pos[d] = store_.pos[s][d];
    const double m0 = store_.initial_mass[s] > 0 ? store_.initial_mass[s] : store_.mass[s];
    e.energy = feedback_->energy(m0);
    e.radius = store_.h[s];
    e.star_id = store_.id[s];
    mine.push_back(e);
  }
  std::vector<Supernova> events = distributed() ? share(*comm_, mine) : mine;
  if (events.empty()) return;
  std::sort(events.begin(), events.end(),
            [](const Supernova& a, const Supernova& b) { return a.star_id < b.star_id; });
  const std::size_t ne = events.size();

  // The gas, and a first radius for stars without an h: the mean gas h.
  std::uint64_t n_gas = 0;
  double h_sum = 0;
  for (std::size_t i = 0; i < store_.size(); ++i) {
    if (store_.type[i] != ParticleType::Gas) continue;
    ++n_gas;
    h_sum += store_.h[i];
  }
  if (distributed()) {
    n_gas = comm_->allreduce(n_gas, parallel::Op::Sum);
    h_sum = comm_->allreduce(h_sum, parallel::Op::Sum);
  }
  if (n_gas == 0) return;
  const double h_mean = h_sum / static_cast<double>(n_gas);
  for (Supernova& e : events)
    if (!(e.radius > 0)) e.radius = h_mean;
  const auto want = std::min<std::uint64_t>(feedback_->neighbours(), n_gas);
  // A periodic box limits the search to under half its smallest side.
  const double r_max =
      box_.periodic ? 0.499 * box_.size.minCoeff() : std::numeric_limits<double>::infinity();

  auto position = [&](const Supernova& e) {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = e.pos[d];
    return x;
  };
  // The local gas within each event's radius, with distances.
  std::vector<std::vector<std::uint32_t>> cand(ne);
  std::vector<std::vector<double>> dist(ne);
  auto gather = [&](std::size_t k) {
    const Vec<Dim> x = position(events[k]);
    std::vector<std::uint32_t> c;
    tree::collect_candidates(tree_, store_, box_, x, x, events[k].radius,
                             tree::NeighbourMode::Gather, c);
    cand[k].clear();
    dist[k].clear();
    for (const std::uint32_t j : c) {
      const double r = box_.separation(x, store_.pos[j]).norm();
      if (r < events[k].radius) {
        cand[k].push_back(j);
        dist[k].push_back(r);
      }
    }
  };
  // Grow each radius until it holds n_ngb gas particles over all processes.
  std::vector<std::uint8_t> done(ne, 0);
  for (int round = 0; round < 64; ++round) {
    std::vector<std::uint64_t> count(ne, 0);
    for (std::size_t k = 0; k < ne; ++k) {
      if (done[k]) continue;
      gather(k);
      count[k] = cand[k].size();
    }
    if (distributed()) comm_->allreduce(std::span<std::uint64_t>(count), parallel::Op::Sum);
    bool all = true;
    for (std::size_t k = 0; k < ne; ++k) {
      if (done[k]) continue;
      if (count[k] >= want || events[k].radius >= r_max) {
        done[k] = 1;
        continue;
      }
      all = false;
      // Uniform gas: N ~ r^3; at least 1.25 and at most 2 times wider.
      const double grow =
          count[k] > 0 ? std::cbrt(1.2 * static_cast<double>(want) / count[k]) : 2.0;
      events[k].radius = std::min(r_max, events[k].radius * std::clamp(grow, 1.25, 2.0));
    }
    if (all) break;
  }

  // The n_ngb-th smallest distance over all processes: each sends its
  // n_ngb nearest per event.
  std::vector<EventDistance> nearest;
  for (std::size_t k = 0; k < ne; ++k) {
    std::vector<double> d = dist[k];
    const std::size_t keep = std::min<std::size_t>(d.size(), want);
    std::partial_sort(d.begin(), d.begin() + keep, d.end());
    for (std::size_t q = 0; q < keep; ++q) nearest.push_back({k, d[q]});
  }
  if (distributed()) nearest = share(*comm_, nearest);
  std::vector<std::vector<double>> merged(ne);
  for (const EventDistance& d : nearest) merged[d.event].push_back(d.r);
  std::vector<double> cut(ne, 0.0), neighbour_mass(ne, 0.0);
  for (std::size_t k = 0; k < ne; ++k) {
    std::vector<double>& d = merged[k];
    if (d.empty()) continue;
    const std::size_t n = std::min<std::size_t>(d.size(), want);
    std::nth_element(d.begin(), d.begin() + (n - 1), d.end());
    cut[k] = d[n - 1];
    for (std::size_t q = 0; q < cand[k].size(); ++q)
      if (dist[k][q] <= cut[k]) neighbour_mass[k] += store_.mass[cand[k][q]];
  }
  if (distributed()) comm_->allreduce(std::span<double>(neighbour_mass), parallel::Op::Sum);

  // Each neighbour's share, summed over the events (in ID order), then given.
  std::vector<double> du(store_.size(), 0.0);
  for (std::size_t k = 0; k < ne; ++k) {
    if (!(neighbour_mass[k] > 0)) continue;
    for (std::size_t q = 0; q < cand[k].size(); ++q) {
      if (dist[k][q] > cut[k]) continue;
      const std::uint32_t j = cand[k][q];
      du[j] +=
          feedback_->received(events[k].energy, neighbour_mass[k], events[k].star_id, store_.id[j]);
    }
  }
  double given = 0;
  for (std::size_t j = 0; j < du.size(); ++j) {
    if (!(du[j] > 0)) continue;
    heat(j, du[j]);
    given += store_.mass[j] * du[j];
  }
  if (distributed()) given = comm_->allreduce(given, parallel::Op::Sum);
  feedback_energy_ += given;
}

template <int Dim>
void Simulation<Dim>::heat(std::size_t i, double du) {
  // A is physical (docs/physics.md §22.2): u = A rho^(gamma - 1) / (gamma - 1),
  // so at fixed density du adds du (gamma - 1) / rho^(gamma - 1) to A.
  const double gm1 = params_.hydro.gamma - 1;
  const double u = physical_energy(i);
  const double dA = du * gm1 / std::pow(physical_density(i), gm1);
  store_.entropy[i] += dA;
  if (!store_.entropy_half.empty()) store_.entropy_half[i] += dA;
  // A step in progress ends within its length times c_old / c_new: the
  // criterion that set it, at the new sound speed.
  if (block_steps() && store_.ti_end[i] != ti_now_ && u > 0) {
    const double len = line_.span(store_.ti_end[i] - store_.ti_begin[i]);
    shorten_step(i, len * std::sqrt(u / (u + du)));
  }
}

#define VIRIAL_INSTANTIATE(Dim)                      \
  template void Simulation<Dim>::setup_feedback();   \
  template void Simulation<Dim>::stellar_feedback(); \
  template void Simulation<Dim>::heat(std::size_t, double);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
