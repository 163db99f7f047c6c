#pragma once
//! Hydro force driver (docs/physics.md §5-6;
//! Springel 2005 eqs. 7-14). OpenMP over walk groups (~64
//! particles): each group collects its Symmetric candidates once, each of its
//! leaves cuts them down to its own box; each particle gathers its own sum
//! (no scatter), so the result does not depend on the thread count.
//! The definition of compute_hydro_forces (sph/forces.hpp), included where it
//! is instantiated: the hydro schemes (sph/hydro_scheme.hpp) and tests.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/uninitialized_array.hpp"
#include "sph/candidate_arrays.hpp"
#include "sph/forces.hpp"
#include "sph/pair_sums.hpp"
#include "tree/neighbours.hpp"

namespace virial::sph {

namespace detail_forces {

//! The limiter's share of target i's pairs (sph/forces.hpp, StepLimiterData):
//! the shortest and the longest current step among them.
inline void limit_pairs(const StepLimiterData& lim, std::uint32_t i,
                        std::span<const std::uint32_t> pairs) {
  double smallest = std::numeric_limits<double>::infinity(), longest = 0;
  for (const std::uint32_t j : pairs) {
    const double sj = lim.step[j];
    if (sj > 0) smallest = std::min(smallest, sj);
    longest = std::max(longest, sj);
  }
  lim.min_neighbour_step[i] = smallest;
  lim.max_neighbour_step[i] = longest;
}

}  // namespace detail_forces

template <Kernel K, Viscosity V, Conduction C, class M>
void compute_hydro_forces(ParticleStore<K::dim>& s, const tree::Octree<K::dim>& t,
                          const Box<K::dim>& box, const V& viscosity,
                          std::span<const double> sound_speed, bool evolves_entropy, double gamma,
                          std::span<const std::uint8_t> active, const StepLimiterData* limiter,
                          const ComovingViscosity& comoving, const C&, const M& field) {
  constexpr int Dim = K::dim;
  auto is_target = [&](std::uint32_t i) {
    return s.type[i] == ParticleType::Gas && (active.empty() || active[i]);
  };
  if (s.count(ParticleType::Gas) == 0) return;
  const std::size_t n = s.size();
  s.force_cost.resize(n, 0.0);
  // Written below for every gas particle, the only ones the pair loop reads.
  UninitializedArray<HydroState> state(n);
  // MHD: each particle's field state and fast speed (empty without a field).
  std::vector<mhd::MagneticState> magnetic(M::enabled ? n : 0);
  std::vector<double> v_fast(M::enabled ? n : 0);
  const std::ptrdiff_t ns = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < ns; ++i) {
    if (s.type[i] != ParticleType::Gas) continue;
    double c = sound_speed[i];
    double p_term = s.grad_h[i] * s.pressure[i] / (s.rho[i] * s.rho[i]);
    if constexpr (M::enabled) {
      // The fast speed takes the sound speed's place in the signal
      // velocities, and the magnetic pressure joins P in the isotropic term.
      v_fast[i] = field.fast_speed(c, s.b_field[i], s.rho[i]);
      magnetic[i] = field.state(s.b_field[i], s.rho[i], s.grad_h[i], s.psi[i], v_fast[i]);
      p_term += field.pressure_term(s.b_field[i], s.rho[i], s.grad_h[i]);
      c = v_fast[i];
    }
    // The switch compares div p with c / (fac_mu h): both a^2 times the physical ones.
    state[i] = make_hydro_state<K>(
        s.h[i], s.rho[i], p_term, c,
        viscosity.particle_switch(s.div_v[i], s.curl_v[i], c / comoving.velocity_factor, s.h[i],
                                  s.alpha_visc[i]));
  }
  const double gm1 = gamma - 1.0;
  const double hubble_flow = comoving.hubble_flow, fac_mu = comoving.velocity_factor;
  const auto& leaves = t.leaves;
  const tree::WalkGroups<Dim> groups = tree::walk_groups(t);
  const auto ng = static_cast<std::ptrdiff_t>(groups.size());
  auto h_max_of = [&](std::uint32_t b, std::uint32_t e) {  // largest target h in [b, e)
    double hmax = 0.0;
    for (std::uint32_t i = b; i < e; ++i)
      if (is_target(i)) hmax = std::max(hmax, s.h[i]);
    return hmax;
  };
#pragma omp parallel
  {
    tree::CandidateSet<Dim> group_cand, run_cand;
    std::vector<std::uint32_t> pair;
    CandidateArrays<Dim> cands;
    PairList<Dim> pl;
#pragma omp for schedule(dynamic, 2)
    for (std::ptrdiff_t g = 0; g < ng; ++g) {
      const double hmax_group = h_max_of(groups.begin[g], groups.end[g]);
      if (hmax_group <= 0) continue;
      Vec<Dim> lo = groups.lo[g], hi = groups.hi[g];
      if (!active.empty()) tree::target_box(s, groups.begin[g], groups.end[g], is_target, lo, hi);
      group_cand.clear();
      tree::collect_candidates(t, s, box, lo, hi, hmax_group, tree::NeighbourMode::Symmetric,
                               group_cand);
      tree::for_each_leaf_candidates(
          t, box, group_cand, groups.first_leaf[g], groups.first_leaf[g + 1],
          [&](std::size_t l) { return h_max_of(t.begin[leaves[l]], t.end[leaves[l]]); },
          tree::NeighbourMode::Symmetric, run_cand, cands.set,
          [&](std::size_t l, const tree::CandidateSet<Dim>&) {
            const std::int32_t node = leaves[l];
            // The leaf's candidates' positions and h (the store's h: state[j].h
            // is the same value), gathered once by the tree for its targets.
            cands.prepare();
            for (std::uint32_t i = t.begin[node]; i < t.end[node]; ++i) {
              if (!is_target(i)) continue;
              const HydroState& a = state[i];
              const Vec<Dim> xi = s.pos[i];
              const Vec<Dim> vi = s.vel[i];
              const double hubble = hubble_flow;  // a local: no store to the lists can alias it
              [[maybe_unused]] const double u_a = C::enabled ? s.u[i] : 0.0;
              [[maybe_unused]] const double alpha_cond_a = C::enabled ? s.alpha_cond[i] : 0.0;
              // The pairs among the (gas-only) candidates, branch-free: about a
              // third pass, unpredictably.
              cands.distances(box, xi);
              const double* r2 = cands.r2.data();
              const double* h_j = cands.set.h.data();
              const std::uint32_t* j_of = cands.set.index.data();
              const double h_a = a.h;
              const std::size_t np = cands.keep([=](std::size_t k) {
                const double hij = std::max(h_a, h_j[k]);
                return (r2[k] < hij * hij) & (r2[k] > 0.0) & (j_of[k] != i);
              });
              // The pairs' data in arrays for the sums in lanes.
              pair.resize(np);
              pl.reserve(np);
              for (std::size_t k = 0; k < np; ++k) {
                const std::uint32_t c = cands.kept[k];
                const std::uint32_t j = cands.set.index[c];
                pair[k] = j;
                for (int d = 0; d < Dim; ++d) {
                  const double dx = cands.dx[d][c];
                  pl.dx[d][k] = dx;
                  // Comoving runs: plus the Hubble flow (docs/physics.md §22);
                  // without one, + 0 dx leaves the difference as it is.
                  pl.dv[d][k] = vi[d] - s.vel[j][d] + hubble * dx;
                }
                pl.set_state(k, s.mass[j], state[j]);
                if constexpr (C::enabled) {
                  pl.u[k] = s.u[j];
                  pl.alpha_cond[k] = s.alpha_cond[j];
                }
              }
              pl.finish(np, a.h, u_a);
              // mu = fac_mu w in v_sig and Pi; dA/dt takes w itself (its a
              // factors are the entropy kick's, docs/physics.md §22).
              const PairSums<Dim> sums =
                  hydro_pair_sums<K, V, C, M::enabled>(a, u_a, alpha_cond_a, pl, fac_mu, viscosity);
              Vec<Dim> acc = sums.acc;
              const double dA = sums.dA;
              double vsig = sums.v_sig;
              [[maybe_unused]] mhd::MagneticSums field_sums;
              if constexpr (M::enabled) {
                for (std::size_t k = 0; k < np; ++k) {
                  const std::uint32_t j = pair[k];
                  Vec<Dim> dx, dv;
                  for (int d = 0; d < Dim; ++d) {
                    dx[d] = pl.dx[d][k];
                    dv[d] = pl.dv[d][k];
                  }
                  // Three components: in 1D / 2D v_ab also carries the
                  // velocities out of the plane, which rhat has none of.
                  Vec3 dv3 = to_vec3<Dim>(dv);
                  if constexpr (Dim < 3) dv3 += s.vel_out[i] - s.vel_out[j];
                  M::add_pair(field_sums, magnetic[i], magnetic[j], to_vec3<Dim>(dx * pl.rinv[k]),
                              dv3, pl.w[k], pl.dw_a[k], pl.dw_b[k], s.mass[j]);
                }
              }
              if (limiter)
                detail_forces::limit_pairs(*limiter, i,
                                           std::span<const std::uint32_t>(pair.data(), np));
              [[maybe_unused]] double du_field = 0.0;
              if constexpr (M::enabled) {
                const mhd::MagneticRates fr =
                    field.finish(field_sums, magnetic[i], a.rho, s.pressure[i], s.grad_h[i], a.h,
                                 s.div_v[i], s.psi[i], v_fast[i]);
                acc += from_vec3<Dim>(fr.acc);
                if constexpr (Dim < 3) {  // the tension out of the plane (1.5D / 2.5D)
                  s.acc_out[i] = fr.acc;
                  for (int d = 0; d < Dim; ++d) s.acc_out[i][d] = 0;
                }
                s.db_dt[i] = fr.db_dt;
                s.dpsi_dt[i] = fr.dpsi_dt;
                s.div_b[i] = fr.div_b;
                du_field = fr.du_dt;
                // The cleaning wave is resolved by the Courant step too.
                vsig = std::max(vsig, field.cleaning_speed * v_fast[i]);
              }
              s.acc[i] = acc;
              s.v_sig[i] = vsig;
              s.force_cost[i] += kPairCost * static_cast<double>(np);
              if constexpr (C::enabled) {
                // dA = (gamma - 1) / rho^(gamma - 1) du (adiabatic gas only: the factory
                // refuses conduction for the other equations of state).
                s.dentropy_dt[i] =
                    gm1 / std::pow(a.rho, gm1) * (0.5 * dA + sums.du_cond + du_field);
                s.alpha_cond_source[i] = C::source(a.h, sums.lap_u, s.u[i]);
              } else if constexpr (M::enabled) {
                s.dentropy_dt[i] =
                    evolves_entropy ? gm1 / std::pow(a.rho, gm1) * (0.5 * dA + du_field) : 0.0;
              } else {
                s.dentropy_dt[i] = evolves_entropy ? 0.5 * gm1 / std::pow(a.rho, gm1) * dA : 0.0;
              }
            }
          });
    }
  }
}

}  // namespace virial::sph
