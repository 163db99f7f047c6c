//! Glass relaxation: each step moves every particle along the sum of
//! (1 - r/H)^2 r_hat over its neighbours within H (the force of the pair
//! potential (1 - r/H)^3, positive definite in 3D, so it does not cluster),
//! an overdamped (gradient-descent) update with a capped step (docs/physics.md
//! §13.2). Neighbours come from the tree's search (tree::collect_candidates per
//! walk group over a tree::build octree, h = H for every particle); the
//! density check uses the SPH cubic spline (sph::CubicSpline, docs/physics.md
//! §2) with fixed h.
#include "ics/glass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "ics/initial_conditions.hpp"
#include "ics/lattice.hpp"
#include "sph/kernels.hpp"
#include "tree/neighbours.hpp"
#include "tree/octree.hpp"

namespace virial::ics {

namespace {

template <int Dim>
double volume(const Box<Dim>& box) {
  double v = 1;
  for (int d = 0; d < Dim; ++d) v *= box.size[d];
  return v;
}

//! Stratified random start: n distinct cells, drawn at random, of a grid of
//! at least n cells, one uniform random point in each. Fewer voids than a
//! Poisson start and no Bragg peaks (a uniform point in a cell has zero
//! Fourier amplitude at the grid's reciprocal vectors).
template <int Dim>
void stratified_start(std::vector<Vec<Dim>>& pos, const Box<Dim>& box, std::uint64_t seed) {
  const std::size_t n = pos.size();
  double s = std::pow(volume(box) / static_cast<double>(n), 1.0 / Dim);
  std::array<std::size_t, Dim> k;
  std::size_t cells = 0;
  for (;; s *= 0.999) {
    cells = 1;
    for (int d = 0; d < Dim; ++d) {
      k[d] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(box.size[d] / s - 1e-9)));
      cells *= k[d];
    }
    if (cells >= n) break;
  }
  std::vector<std::size_t> pick(cells);
  for (std::size_t c = 0; c < cells; ++c) pick[c] = c;
  Uniform01 rand(seed);
  for (std::size_t c = 0; c < n; ++c) {  // partial Fisher-Yates
    const std::size_t r =
        c + std::min(cells - c - 1, static_cast<std::size_t>(rand() * (cells - c)));
    std::swap(pick[c], pick[r]);
  }
  std::sort(pick.begin(), pick.begin() + n);
  for (std::size_t p = 0; p < n; ++p) {
    std::size_t c = pick[p];
    for (int d = 0; d < Dim; ++d) {
      const double w = box.size[d] / k[d];
      pos[p][d] = (static_cast<double>(c % k[d]) + rand()) * w;
      c /= k[d];
    }
    pos[p] = box.wrap(pos[p]);
  }
}

//! Throws InputError unless the search radius h stays below half of every
//! periodic side (the minimum image of the neighbour search).
template <int Dim>
void check_radius(const Box<Dim>& box, double h) {
  for (int d = 0; d < Dim; ++d)
    if (!(2.0 * h < box.size[d]))
      throw InputError("ics: neighbour radius " + std::to_string(h) +
                       " exceeds half the box side " + std::to_string(box.size[d]) +
                       "; use more particles (--n) or a larger box");
}

//! Gas particles at pos (wrapped into the box) with one support radius h and
//! IDs 1..N in the order of pos: what the tree's neighbour search works on.
template <int Dim>
ParticleStore<Dim> fixed_h_store(std::span<const Vec<Dim>> pos, const Box<Dim>& box, double h) {
  check_radius(box, h);
  ParticleStore<Dim> s = make_gas_store<Dim>(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    s.pos[i] = box.wrap(pos[i]);
    s.mass[i] = 1.0;
    s.h[i] = h;
  }
  return s;
}

//! Calls visit(i, cand) once for every particle i of s, where cand (store
//! indices, ascending, a span) holds every particle within h of i, i included, and
//! possibly more: the interaction list of i's leaf from the tree's search
//! (tree::collect_candidates per walk group, cut to the leaf by
//! tree::for_each_leaf_candidates, as in the SPH density pass). Builds the
//! octree first, which reorders s along its space-filling curve, so that
//! neighbours sit close in memory. OpenMP over walk groups; each i gets the
//! same list whatever the thread count. Memory O(N): no neighbour lists.
template <int Dim, class Visit>
void for_each_particle_candidates(ParticleStore<Dim>& s, const Box<Dim>& box, double h,
                                  Visit&& visit) {
  const tree::Octree<Dim> t = tree::build(s, box, tree::TreeParams{});
  const tree::WalkGroups<Dim> groups = tree::walk_groups(t);
  const auto ng = static_cast<std::ptrdiff_t>(groups.size());
  constexpr auto kGather = tree::NeighbourMode::Gather;
#pragma omp parallel
  {
    tree::CandidateSet<Dim> group_cand, run_cand, leaf_cand;
#pragma omp for schedule(dynamic, 2)
    for (std::ptrdiff_t g = 0; g < ng; ++g) {
      group_cand.clear();
      tree::collect_candidates(t, s, box, groups.lo[g], groups.hi[g], h, kGather, group_cand);
      tree::for_each_leaf_candidates(
          t, box, group_cand, groups.first_leaf[g], groups.first_leaf[g + 1],
          [h](std::size_t) { return h; }, kGather, run_cand, leaf_cand,
          [&](std::size_t l, const tree::CandidateSet<Dim>& c) {
            const std::int32_t leaf = t.leaves[l];
            const std::span<const std::uint32_t> cand(c.index.data(), c.size());
            for (std::uint32_t i = t.begin[leaf]; i < t.end[leaf]; ++i) visit(i, cand);
          });
    }
  }
}

//! What a glass step needs of particle i: the density sum_j W(r_ij, H) with
//! the SPH cubic spline (own term included, unit masses) [1/L^Dim] and the
//! repulsion sum_j (1 - r_ij/H)^2 r_hat_ij over the neighbours within H.
template <int Dim>
struct NeighbourSums {
  double w = 0;
  Vec<Dim> f = Vec<Dim>::Zero();
};

//! NeighbourSums of particle i over the candidates within H (in their order).
template <int Dim>
NeighbourSums<Dim> neighbour_sums(const ParticleStore<Dim>& s, const Box<Dim>& box, std::uint32_t i,
                                  std::span<const std::uint32_t> cand, double H) {
  using K = sph::CubicSpline<Dim>;
  const double Hinv = 1.0 / H;
  const double H2 = H * H;
  const Vec<Dim> xi = s.pos[i];
  NeighbourSums<Dim> out;
  double sum_wq = 0;
  for (const std::uint32_t j : cand) {
    const Vec<Dim> d = box.separation(xi, s.pos[j]);
    const double r2 = d.squaredNorm();
    if (!(r2 < H2)) continue;
    const double r = std::sqrt(r2);
    sum_wq += K::w_q(r * Hinv);
    if (r2 == 0) continue;  // self (duplicates cannot occur: one start point per cell)
    const double t = 1 - r * Hinv;
    out.f += (t * t / r) * d;
  }
  out.w = K::w_norm(Hinv) * sum_wq;
  return out;
}

}  // namespace

template <int Dim>
std::vector<double> fixed_h_density(std::span<const Vec<Dim>> pos, const Box<Dim>& box, double mass,
                                    double h) {
  ParticleStore<Dim> s = fixed_h_store<Dim>(pos, box, h);
  std::vector<double> rho(pos.size());
  for_each_particle_candidates(s, box, h, [&](std::uint32_t i, const auto& cand) {
    rho[s.id[i] - 1] = mass * neighbour_sums(s, box, i, cand, h).w;
  });
  return rho;
}

template <int Dim>
double density_scatter(std::span<const Vec<Dim>> pos, const Box<Dim>& box, double n_ngb) {
  const double n = static_cast<double>(pos.size());
  const double number_density = n / volume(box);
  const double h = support_radius<Dim>(1.0, number_density, n_ngb);
  const auto rho = fixed_h_density<Dim>(pos, box, 1.0, h);
  double mean = 0;
  for (double r : rho) mean += r;
  mean /= n;
  double var = 0;
  for (double r : rho) var += (r / mean - 1) * (r / mean - 1);
  return std::sqrt(var / n);
}

template <int Dim>
Glass<Dim> make_glass(std::size_t n, const Box<Dim>& box, std::uint64_t seed,
                      const GlassParams& params) {
  if (!box.periodic) throw InputError("glass: needs a periodic box");
  if (n < 2) throw InputError("glass: --n must be at least 2");
  const double n_ngb = params.n_ngb > 0 ? params.n_ngb : default_n_ngb(Dim);
  const double number_density = static_cast<double>(n) / volume(box);
  const double spacing = std::pow(1.0 / number_density, 1.0 / Dim);
  // Repulsion range: the support radius of the density check.
  const double H = support_radius<Dim>(1.0, number_density, n_ngb);

  std::vector<Vec<Dim>> start(n);
  stratified_start<Dim>(start, box, seed);
  ParticleStore<Dim> s = fixed_h_store<Dim>(start, box, H);

  // Normalisation: the sum of (1 - q)^2 over a uniform neighbourhood is about
  // n_ngb * D * int_0^1 q^(D-1) (1 - q)^2 dq = n_ngb * 2 / ((D + 1)(D + 2)).
  const double norm = n_ngb * 2.0 / ((Dim + 1) * (Dim + 2));
  const double max_step = 0.2 * spacing;
  // step = gain * spacing * force / norm; cut when the scatter grows (gains
  // above ~3 oscillate in 2D), then recovered to kMaxGain
  constexpr double kMaxGain = 2.0;
  double gain = kMaxGain;
  std::vector<Vec<Dim>> dx(n);
  std::vector<double> w(n);
  double previous = 1e300;
  Glass<Dim> g;
  for (int it = 0;; ++it) {
    for_each_particle_candidates(s, box, H, [&](std::uint32_t i, const auto& cand) {
      const NeighbourSums<Dim> ns = neighbour_sums(s, box, i, cand, H);
      w[i] = ns.w;
      Vec<Dim> step = (gain * spacing / norm) * ns.f;
      const double len = step.norm();
      if (len > max_step) step *= max_step / len;
      dx[i] = step;
    });
    double mean = 0, var = 0;
    for (double x : w) mean += x;
    mean /= static_cast<double>(n);
    for (double x : w) var += (x / mean - 1) * (x / mean - 1);
    g.scatter = std::sqrt(var / static_cast<double>(n));
    g.iterations = it;
    if ((g.scatter < params.target_scatter && it >= params.min_iterations) ||
        it >= params.max_iterations)
      break;
    gain = (g.scatter > previous) ? 0.6 * gain : std::min(kMaxGain, 1.1 * gain);
    previous = g.scatter;
    for (std::size_t i = 0; i < n; ++i) s.pos[i] = box.wrap(s.pos[i] + dx[i]);
  }
  g.pos = std::move(s.pos);
  return g;
}

#define VIRIAL_INSTANTIATE(D)                                                                     \
  template Glass<D> make_glass<D>(std::size_t, const Box<D>&, std::uint64_t, const GlassParams&); \
  template std::vector<double> fixed_h_density<D>(std::span<const Vec<D>>, const Box<D>&, double, \
                                                  double);                                        \
  template double density_scatter<D>(std::span<const Vec<D>>, const Box<D>&, double);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::ics
