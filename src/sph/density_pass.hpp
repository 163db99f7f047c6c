#pragma once
//! Density and h driver (docs/physics.md §3 Density and grad-h;
//! Springel 2005 eqs. 5, 6, 8). OpenMP over walk groups (~64 particles):
//! each group collects candidate neighbours once, each of its leaves cuts them
//! down to its own box, each particle filters those and iterates.
//! The definition of compute_density (sph/density.hpp), included where it is
//! instantiated: the hydro schemes (sph/hydro_scheme.hpp) and tests.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "sph/candidate_arrays.hpp"
#include "sph/density.hpp"
#include "sph/neighbour_sums.hpp"
#include "tree/neighbours.hpp"

namespace virial::sph {
namespace detail_density {

// Leaf search radius / largest starting h: a particle whose h grows past it
// re-collects around itself (rare: h changes by ~1 % a step), so the results
// depend on it only in the last bits (a list's length sets which lane of the
// sums each neighbour falls in); 1.08 filters ~15 % fewer candidates than 1.15.
inline constexpr double kSearchFactor = 1.08;

//! Per-thread scratch (allocated once per call, reused over leaves).
template <int Dim>
struct Scratch {
  tree::CandidateSet<Dim> group_cand, run_cand;
  CandidateArrays<Dim> leaf, own;     // a leaf's candidates, and a particle's own re-collected ones
  NeighbourList<Dim> list;            // the current particle's candidates within its radius
  std::vector<std::uint32_t> within;  // of those, the ones within h (mark_neighbours)
  std::vector<double> h_cap;          // per particle of the current group
  std::vector<double> leaf_R;         // search radius per leaf of the current group (0: no gas)
};

//! Per-particle result or failure.
struct Outcome {
  int iterations = 0;
  int neighbours = 0;
  bool capped = false, floored = false, failed = false, clamped = false;
  int recollected = 0;
};

//! Largest h: just below half the smallest periodic side (the neighbour search
//! needs radius < L/2); open: twice the root cell (all in reach) or the previous h.
template <int Dim>
double cap_h(const tree::Octree<Dim>& tree, const Box<Dim>& box, double h_prev) {
  if (box.periodic) return 0.5 * box.size.minCoeff() * (1.0 - 1e-6);
  return std::max(2.0 * tree.root_size, h_prev);
}

//! Largest search radius the neighbour search accepts (periodic: < L/2).
template <int Dim>
double max_radius(const Box<Dim>& box) {
  return box.periodic ? 0.5 * box.size.minCoeff() * (1.0 - 1e-12)
                      : std::numeric_limits<double>::infinity();
}

template <int Dim, Kernel K>
class DensitySolver {
 public:
  DensitySolver(ParticleStore<Dim>& s, const tree::Octree<Dim>& t, const Box<Dim>& b,
                const HydroParams& p, std::span<const std::uint8_t> active,
                std::span<std::uint8_t> neighbours, const ComovingViscosity& comoving)
      : s_(s), t_(t), b_(b), p_(p), active_(active), neighbours_(neighbours), comoving_(comoving) {}

  //! Is i a gas particle whose density this pass computes?
  bool is_target(std::uint32_t i) const {
    return s_.type[i] == ParticleType::Gas && (active_.empty() || active_[i]);
  }

  //! Fills w.list with the candidates `c` within radius R of x.
  void filter(const Vec<Dim>& x, CandidateArrays<Dim>& c, double R, Scratch<Dim>& w) const {
    c.distances(b_, x);
    const double R2 = R * R;
    const double* r2 = c.r2.data();
    const std::size_t n = c.keep([=](std::size_t k) { return r2[k] < R2; });
    NeighbourList<Dim>& nl = w.list;
    nl.reserve(n);
    for (std::size_t e = 0; e < n; ++e) {
      const std::uint32_t k = c.kept[e];
      nl.r[e] = c.r2[k];  // finish() takes the square roots
      nl.m[e] = c.set.m[k];
      nl.j[e] = c.set.index[k];
      for (int d = 0; d < Dim; ++d) nl.dx[d][e] = c.dx[d][k];
    }
    nl.finish(n);
  }

  //! The list's velocity differences to v_i and its neighbours' div v signs
  //! (once per list: the h iteration does not change them).
  void stage_velocities(const Vec<Dim>& vi, NeighbourList<Dim>& nl) const {
    if (nl.staged) return;
    for (std::size_t e = 0; e < nl.padded; ++e) {
      const bool real = e < nl.n;
      const std::uint32_t j = nl.j[e];
      const double s_j = real ? s_.div_v_prev[j] : 0.0;
      nl.sign[e] = s_j > 0 ? 1.0 : s_j < 0 ? -1.0 : 0.0;
      for (int d = 0; d < Dim; ++d) nl.dv[d][e] = real ? vi[d] - s_.vel[j][d] : 0.0;
    }
    nl.staged = true;
  }

  //! Solves for h_i and sets rho, h, grad_h, div_v, curl_v of particle i.
  Outcome solve(std::uint32_t i, double h, double R, double h_cap, Scratch<Dim>& w) const {
    Outcome out;
    const Vec<Dim> x = s_.pos[i];
    const double mi = s_.mass[i];
    const double target = p_.n_ngb * mi;
    constexpr double cD = kVolumeFactor<Dim>;
    h = std::min(h, h_cap);
    // The particle's own search radius, within the leaf's (kSearchFactor x the
    // leaf's largest h): the sums below loop over fewer candidates, and an h
    // that outgrows it re-collects, so the result does not depend on it.
    R = std::min(R, std::min(kSearchFactor * h, max_radius(b_)));
    filter(x, w.leaf, R, w);
    HBracket br;
    DensitySums ds;
    // The velocity sums go with the density sums from the second evaluation
    // on, which is usually the accepted one (Newton from the predicted h);
    // with_velocity says they belong to the h that ds is at.
    const Vec<Dim> vi = s_.vel[i];
    VelocitySums vs;
    ShearSums<Dim> ss;
    bool with_velocity = false;
    bool converged = false;
    for (int it = 1; it <= p_.h_max_iterations && !converged; ++it) {
      out.iterations = it;
      if (h >= R) {  // outgrew the search radius: re-collect around the particle
        R = std::min(kSearchFactor * h, max_radius(b_));
        w.own.set.clear();
        tree::collect_candidates(t_, s_, b_, x, x, R, tree::NeighbourMode::Gather, w.own.set);
        w.own.prepare();
        filter(x, w.own, R, w);
        ++out.recollected;
      }
      with_velocity = it >= 2;
      ds = with_velocity ? all_sums(vi, h, w, vs, ss) : density_sums<K>(w.list, h);
      double hD = h;
      for (int d = 1; d < Dim; ++d) hD *= h;
      const double F = cD * hD * ds.rho - target;
      if (F == 0.0) {
        converged = true;
        break;
      }
      if (F > 0 && ds.n_distinct == 0) {  // only coincident particles inside h
        // F is constant up to the nearest distinct particle r1: the floor is h = r1.
        double r1 = std::numeric_limits<double>::infinity();
        for (std::size_t e = 0; e < w.list.n; ++e)
          if (w.list.r[e] > 0) r1 = std::min(r1, w.list.r[e]);
        if (std::isfinite(r1) || h >= h_cap) {
          h = std::min(r1, h_cap);
          ds = all_sums(vi, h, w, vs, ss);
          with_velocity = true;
          out.floored = converged = true;
          break;
        }
        h = std::min(8.0 * R, h_cap);  // r1 lies beyond the search radius: look farther
        continue;
      }
      if (F < 0 && h >= h_cap) {  // cap: not enough mass in reach
        out.capped = converged = true;
        break;
      }
      const double dF = cD * (Dim * hD / h * ds.rho + hD * ds.drho_dh);
      const double n_ratio = target / (cD * hD * ds.rho);
      const double hn = next_h(h, F, dF, n_ratio, Dim, br, h_cap);
      if (std::abs(hn - h) < p_.h_tolerance * h) {  // accept h: rho is evaluated at it
        converged = true;
        break;
      }
      h = hn;
    }
    out.failed = !converged;
    // Accepted at the first evaluation: rho from the same loop as the limiter's
    // sign sum, so that R_i = 1 exactly where every neighbour expands.
    if (converged && !with_velocity) ds = all_sums(vi, h, w, vs, ss);
    s_.h[i] = h;
    s_.rho[i] = ds.rho;
    out.neighbours = ds.n_within;
    if (out.failed) return out;
    // A capped h is a constant, not the root of c_D h^D rho = N_ngb m: the
    // equations of motion of a fixed h (f = 1) conserve energy with it, where
    // the grad-h factor of rho(h) would not (docs/notes/sph.md "Cap").
    const double f = out.capped ? 1.0 : grad_h_factor(h, ds.rho, ds.drho_dh, Dim);
    out.clamped = !out.capped && grad_h_clamped(h, ds.rho, ds.drho_dh, Dim);
    s_.grad_h[i] = f;
    s_.div_v[i] = -f / ds.rho * vs.div;
    s_.curl_v[i] = f / ds.rho * vs.curl.norm();
    s_.visc_limiter[i] = shear_limiter(i, h, f, ds.rho, ss);
    if (!neighbours_.empty()) mark_neighbours(h, w);
    return out;
  }

  //! The density sums at h with those of div v, curl v and the shear
  //! limiter, in one loop (sph/neighbour_sums.hpp).
  DensitySums all_sums(const Vec<Dim>& vi, double h, Scratch<Dim>& w, VelocitySums& vs,
                       ShearSums<Dim>& ss) const {
    stage_velocities(vi, w.list);
    return density_and_velocity_sums<K>(w.list, h, vs, ss);
  }

  //! CD10's limiter xi_i (sph/cullen_dehnen.hpp) of particle i at h from
  //! its shear sums: its velocity gradient, grad-h corrected as div v, and
  //! R_i from the signs of the neighbours' div v at their last viscosity
  //! update (div_v_prev, which no density pass changes: the result does not
  //! depend on the order). In comoving runs div v has the Hubble flow (the
  //! physical one times a^2, on the scale of the shear of p, which the
  //! isotropic Hubble flow lacks).
  double shear_limiter(std::uint32_t i, double h, double f, double rho,
                       const ShearSums<Dim>& ss) const {
    const double hinv = 1.0 / h;
    const Eigen::Matrix<double, Dim, Dim> V = (-f / rho) * ss.grad_matrix();
    const double R = K::w_norm(hinv) * ss.sign_w / rho;
    return cd_limiter(comoving_.div_v_with_hubble_flow<Dim>(s_.div_v[i]), R,
                      traceless_shear2<Dim>(V));
  }

  //! neighbours_[j] = 1 for the candidates within h (several threads may mark
  //! one j: relaxed atomics, any order gives the same marks).
  void mark_neighbours(double h, Scratch<Dim>& w) const {
    // Those within h first, branch-free: a fifth of the list lies beyond h,
    // unpredictably, and the branch cost a sixth of the density solve.
    if (w.within.size() < w.list.n) w.within.resize(w.list.n);
    std::size_t c = 0;
    for (std::size_t k = 0; k < w.list.n; ++k) {
      w.within[c] = w.list.j[k];
      c += w.list.r[k] < h;
    }
    for (std::size_t k = 0; k < c; ++k) {
      std::atomic_ref<std::uint8_t> m(neighbours_[w.within[k]]);
      if (!m.load(std::memory_order_relaxed)) m.store(1, std::memory_order_relaxed);
    }
  }

  //! Starting h for a particle without one: from the leaf's number density.
  double guess_h(std::int32_t n, double h_cap) const {
    return leaf_guess_h<Dim>(t_.count(n), 2.0 * t_.half_size[n], p_.n_ngb, h_cap);
  }

  DensityStats run() {
    DensityStats st;
    const auto& leaves = t_.leaves;
    const tree::WalkGroups<Dim> groups = tree::walk_groups(t_);
    const auto ng = static_cast<std::ptrdiff_t>(groups.size());
    std::size_t n_gas = 0, sum_it = 0, sum_ngb = 0, n_cap = 0, n_floor = 0, n_rec = 0, n_clamp = 0;
    std::size_t min_ngb = std::numeric_limits<std::size_t>::max(), max_ngb = 0;
    int max_it = 0;
    std::int64_t fail_index = -1;
    std::string fail_msg;
#pragma omp parallel reduction(+ : n_gas, sum_it, sum_ngb, n_cap, n_floor, n_rec, n_clamp) \
    reduction(max : max_it, max_ngb) reduction(min : min_ngb)
    {
      Scratch<Dim> w;
#pragma omp for schedule(dynamic, 2)
      for (std::ptrdiff_t g = 0; g < ng; ++g) {
        const std::uint32_t gb = groups.begin[g];
        const std::size_t l0 = groups.first_leaf[g], l1 = groups.first_leaf[g + 1];
        // Starting h and the search radius of every leaf (kSearchFactor x its largest h).
        w.h_cap.assign(groups.count(g), 0.0);
        w.leaf_R.assign(l1 - l0, 0.0);
        double R_group = 0.0;
        for (std::size_t l = l0; l < l1; ++l) {
          const std::int32_t n = leaves[l];
          double hmax = 0.0;
          bool any = false;
          for (std::uint32_t i = t_.begin[n]; i < t_.end[n]; ++i) {
            if (!is_target(i)) continue;
            any = true;
            const double hc = cap_h(t_, b_, s_.h[i]);
            w.h_cap[i - gb] = hc;
            if (!(s_.h[i] > 0)) s_.h[i] = guess_h(n, hc);
            hmax = std::max(hmax, std::min(s_.h[i], hc));
          }
          if (!any) continue;
          w.leaf_R[l - l0] = std::min(kSearchFactor * hmax, max_radius(b_));
          R_group = std::max(R_group, w.leaf_R[l - l0]);
        }
        if (R_group == 0.0) continue;
        Vec<Dim> lo = groups.lo[g], hi = groups.hi[g];
        if (!active_.empty())
          tree::target_box(
              s_, groups.begin[g], groups.end[g], [&](std::uint32_t i) { return is_target(i); }, lo,
              hi);
        w.group_cand.clear();
        tree::collect_candidates(t_, s_, b_, lo, hi, R_group, tree::NeighbourMode::Gather,
                                 w.group_cand);
        // Each leaf's candidates (in w.leaf, where solve() reads them).
        tree::for_each_leaf_candidates(
            t_, b_, w.group_cand, l0, l1, [&](std::size_t l) { return w.leaf_R[l - l0]; },
            tree::NeighbourMode::Gather, w.run_cand, w.leaf.set,
            [&](std::size_t l, const tree::CandidateSet<Dim>&) {
              const std::int32_t n = leaves[l];
              const double R = w.leaf_R[l - l0];
              w.leaf.prepare();
              for (std::uint32_t i = t_.begin[n]; i < t_.end[n]; ++i) {
                if (!is_target(i)) continue;
                const Outcome o = solve(i, s_.h[i], R, w.h_cap[i - gb], w);
                ++n_gas;
                sum_it += o.iterations;
                sum_ngb += o.neighbours;
                n_cap += o.capped;
                n_floor += o.floored;
                n_rec += o.recollected;
                n_clamp += o.clamped;
                max_it = std::max(max_it, o.iterations);
                max_ngb = std::max<std::size_t>(max_ngb, o.neighbours);
                min_ngb = std::min<std::size_t>(min_ngb, o.neighbours);
                if (o.failed) {
#pragma omp critical(virial_sph_density_failure)
                  if (fail_index < 0 || i < fail_index) {
                    fail_index = i;
                    std::ostringstream msg;
                    msg << "SPH density: the h iteration of gas particle ID " << s_.id[i]
                        << " did not converge in " << p_.h_max_iterations
                        << " steps (h = " << s_.h[i] << ", rho = " << s_.rho[i]
                        << ", neighbours within h = " << o.neighbours
                        << ", target N_ngb = " << p_.n_ngb
                        << "); raise hydro.h_max_iterations or check the particle data";
                    fail_msg = msg.str();
                  }
                }
              }
            });
      }
    }
    if (fail_index >= 0) throw RuntimeFailure(fail_msg);
    st.n_gas = n_gas;
    st.max_iterations = max_it;
    st.mean_iterations = n_gas ? double(sum_it) / n_gas : 0.0;
    st.mean_neighbours = n_gas ? double(sum_ngb) / n_gas : 0.0;
    st.min_neighbours = n_gas ? min_ngb : 0;
    st.max_neighbours = max_ngb;
    st.n_capped = n_cap;
    st.n_floored = n_floor;
    st.n_recollected = n_rec;
    st.n_grad_h_clamped = n_clamp;
    return st;
  }

 private:
  ParticleStore<Dim>& s_;
  const tree::Octree<Dim>& t_;
  const Box<Dim>& b_;
  const HydroParams& p_;
  std::span<const std::uint8_t> active_;
  std::span<std::uint8_t> neighbours_;
  ComovingViscosity comoving_;
};

}  // namespace detail_density

template <Kernel K>
DensityStats compute_density(ParticleStore<K::dim>& store, const tree::Octree<K::dim>& tree,
                             const Box<K::dim>& box, const HydroParams& params,
                             std::span<const std::uint8_t> active,
                             std::span<std::uint8_t> neighbours,
                             const ComovingViscosity& comoving) {
  if (store.count(ParticleType::Gas) == 0) return {};
  return detail_density::DensitySolver<K::dim, K>(store, tree, box, params, active, neighbours,
                                                  comoving)
      .run();
}

}  // namespace virial::sph
