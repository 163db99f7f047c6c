//! Barnes-Hut tree gravity with group interaction lists: monopole +
//! quadrupole (Springel 2005, MNRAS 364, 1105, sec. 3.1 and eq. 18 for the
//! relative opening criterion; Barnes & Hut 1986, Nature 324, 446), GADGET-2
//! spline softening (eq. 4). docs/physics.md §9-11. Periodic boundaries come
//! from the pair law the walk is instantiated with (gravity/periodic/
//! pair_laws.hpp): nearest images, and the TreePM short-range factors and cut
//! (Springel 2005, sec. 3) or the Ewald correction (Hernquist, Bouchet & Suto
//! 1991); docs/physics.md §17.
#include "gravity/tree_gravity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/simd_clones.hpp"
#include "gravity/interaction_lists.hpp"
#include "gravity/multipole.hpp"
#include "gravity/periodic/pair_laws.hpp"
#include "gravity/softening.hpp"
#include "tree/box_distance.hpp"
#include "tree/walk_groups.hpp"

namespace virial::gravity {
namespace {

using V = Vec<3>;
using detail::Lists;
using detail::Nodes;
using detail::Points;

struct Setup {
  double hs2, hinv;     // softening
  double far2;          // squared distance beyond which an entry is far field: max(h_s, 1e-5 L0)^2
  double sl, sm;        // far-field scales: 1 / root cell size, 1 / total mass
  bool soft_simd;       // near entries go to the T lists (h_s >= 1e-5 L0, so far2 == hs2)
  double rcut2 = 0;     // short-range law: squared cut [L^2]
  double open_l2 = 0;   // short-range law, geometric: nodes with larger l^2 within the cut opened
  double half_box = 0;  // periodic laws: L / 2 [L]
};

//! What the walk needs of a node, packed in one cache line and a half.
struct WalkNode {
  double lo[3], hi[3];  //!< box that must not overlap the targets: cell enlarged by 20 %, and bbox
  double com[3];        //!< centre of mass [L]
  double l2;            //!< squared size: the largest side of the particles' bbox [L^2]
  double ml2;           //!< mass * l^2 (relative criterion) [M L^2]
};

//! Packs the walk data of every node. The size l of the opening criteria is
//! the largest side of the node's particle bounding box (never more than the
//! cell side after a build; still right after a refit let particles drift out
//! of their cell). The no-accept box is the cell enlarged by 20 % (GADGET-2
//! uses 0.6 times the cell side around its centre) joined with the bbox.
std::vector<WalkNode> walk_nodes(const tree::Octree<3>& t) {
  std::vector<WalkNode> w(t.size());
  const auto nn = static_cast<std::int64_t>(t.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < nn; ++k) {
    const auto n = static_cast<std::size_t>(k);
    const double ext = (t.bbox_hi[n] - t.bbox_lo[n]).maxCoeff();
    const double l = ext, cell = 2.0 * t.half_size[n];
    WalkNode& x = w[n];
    for (int d = 0; d < 3; ++d) {
      x.lo[d] = std::min(t.bbox_lo[n][d], t.centre[n][d] - 0.6 * cell);
      x.hi[d] = std::max(t.bbox_hi[n][d], t.centre[n][d] + 0.6 * cell);
      x.com[d] = t.com[n][d];
    }
    x.l2 = l * l;
    x.ml2 = t.mass[n] * l * l;
  }
  return w;
}

//! A target group (tree::WalkGroups): a contiguous particle range of nearby
//! particles that share one interaction list.
struct Group {
  std::uint32_t begin, end;  //!< particle range in store order
  V lo, hi;                  //!< bounding box of its particles [L]
};

//! Builds the interaction list of target group `grp` (minimum old
//! acceleration a_min per unit G) by one walk from the root. With a periodic
//! Law every offset is taken to its nearest image (list entries relative to
//! the group centre, distances to the group's box per axis); a node that
//! could reach half a box from a target is opened (its expansion would mix
//! images); with the short-range law, nodes and particles farther than r_cut
//! from the group's box are dropped and, with the geometric criterion,
//! nodes larger than kMaxNodeOverSplit r_s within it opened.
template <class T, class Opening, class Law>
void build_lists(const tree::Octree<3>& t, const std::vector<WalkNode>& w,
                 const ParticleStore<3>& s, const Group& grp, const Setup& su,
                 const Opening& opening, const Law& law, double a_min, Lists<T>& L) {
  const double lo[3] = {grp.lo[0], grp.lo[1], grp.lo[2]};
  const double hi[3] = {grp.hi[0], grp.hi[1], grp.hi[2]};
  double hw[3];  // half-widths of the group's box
  for (int d = 0; d < 3; ++d) {
    L.c[d] = 0.5 * (lo[d] + hi[d]);
    hw[d] = 0.5 * (hi[d] - lo[d]);
  }
  const std::uint32_t gb = grp.begin, ge = grp.end;
  const double sl = su.sl, sm = su.sm, sq = su.sm * su.sl * su.sl;
  // Offset of x from the group centre (nearest image when periodic).
  auto offset = [&](const double* x, double o[3]) {
    for (int d = 0; d < 3; ++d) o[d] = x[d] - L.c[d];
    law.wrap(o[0], o[1], o[2]);
  };
  // Squared gap between the group's box and the box at offset o +- h.
  auto gap2 = [&](const double o[3], const double h[3]) {
    double g2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double e = std::fabs(o[d]) - hw[d] - h[d];
      if (e > 0.0) g2 += e * e;
    }
    return g2;
  };
  auto add_particles = [&](std::int32_t n) {
    double c[3], h[3], o[3];
    for (int d = 0; d < 3; ++d) {
      c[d] = 0.5 * (t.bbox_lo[n][d] + t.bbox_hi[n][d]);
      h[d] = 0.5 * (t.bbox_hi[n][d] - t.bbox_lo[n][d]);
    }
    offset(c, o);
    const bool far = gap2(o, h) > su.far2;
    Points<T>& dst = far ? L.far_p : L.soft_p;
    for (std::uint32_t j = t.begin[n]; j < t.end[n]; ++j) {
      offset(s.pos[j].data(), o);
      if constexpr (Law::kShortRange) {
        const double zero[3] = {0.0, 0.0, 0.0};
        if (gap2(o, zero) >= su.rcut2) continue;  // beyond the cut from every target
      }
      if (far || su.soft_simd)
        dst.push(static_cast<T>(o[0] * sl), static_cast<T>(o[1] * sl), static_cast<T>(o[2] * sl),
                 static_cast<T>(s.mass[j] * sm));
      else if constexpr (Law::kPeriodic)
        L.exact_p.push(L.c[0] + o[0], L.c[1] + o[1], L.c[2] + o[2], s.mass[j]);
      else
        L.exact_p.push(s.pos[j][0], s.pos[j][1], s.pos[j][2], s.mass[j]);
    }
  };
  auto descend = [&](std::int32_t n) -> bool {
    if (t.begin[n] >= gb && t.end[n] <= ge) return false;  // inside the group: own pairs
    const WalkNode& x = w[static_cast<std::size_t>(n)];
    double bc[3], bh[3], o[3];  // the node's no-accept box: centre, half-widths, offset
    for (int d = 0; d < 3; ++d) {
      bc[d] = 0.5 * (x.lo[d] + x.hi[d]);
      bh[d] = 0.5 * (x.hi[d] - x.lo[d]);
    }
    offset(bc, o);
    if constexpr (Law::kShortRange) {
      double bb[3], bo[3], bbh[3];  // the particles' bbox
      for (int d = 0; d < 3; ++d) {
        bb[d] = 0.5 * (t.bbox_lo[n][d] + t.bbox_hi[n][d]);
        bbh[d] = 0.5 * (t.bbox_hi[n][d] - t.bbox_lo[n][d]);
      }
      offset(bb, bo);
      if (gap2(bo, bbh) >= su.rcut2) return false;  // beyond the cut: not opened, dropped
      // Larger than r_s (kMaxNodeOverSplit): theta does not bound their
      // error, so they are opened (short_range.hpp; on a lattice they left
      // 2.4e-2 of the typical force at theta = 0.5).
      if constexpr (Opening::opens_nodes_above_split)
        if (x.l2 > su.open_l2) return true;
    }
    if constexpr (Law::kPeriodic) {
      // A node reaching half a box from some target would mix images.
      for (int d = 0; d < 3; ++d)
        if (std::fabs(o[d]) + bh[d] + hw[d] >= su.half_box) return true;
    }
    // GADGET's extra condition: never accept a node whose (enlarged) box
    // overlaps the targets.
    if (std::fabs(o[0]) <= bh[0] + hw[0] && std::fabs(o[1]) <= bh[1] + hw[1] &&
        std::fabs(o[2]) <= bh[2] + hw[2])
      return true;
    double oc[3];
    offset(x.com, oc);
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double e = std::max(std::fabs(oc[d]) - hw[d], 0.0);
      d2 += e * e;
    }
    if (!opening.accept(x.l2, x.ml2, d2, a_min)) return true;
    if (t.count(n) <= 2) {  // a node of one or two particles: exact and as cheap
      add_particles(n);
      return false;
    }
    if (d2 > su.far2 || su.soft_simd) {
      Nodes<T>& dst = d2 > su.far2 ? L.far_n : L.soft_n;
      dst.push(static_cast<T>(oc[0] * sl), static_cast<T>(oc[1] * sl), static_cast<T>(oc[2] * sl),
               static_cast<T>(t.mass[n] * sm), t.quad[n].data(), sq);
    } else {
      L.exact_n.push_back(n);
    }
    return false;
  };
  tree::traverse(t, descend, add_particles);
  if (su.soft_simd) {  // the group's own pairs join the SIMD loop (self masked there)
    L.own_begin = L.soft_p.size();
    for (std::uint32_t j = gb; j < ge; ++j) {
      double o[3];
      offset(s.pos[j].data(), o);
      L.soft_p.push(static_cast<T>(o[0] * sl), static_cast<T>(o[1] * sl), static_cast<T>(o[2] * sl),
                    static_cast<T>(s.mass[j] * sm));
    }
  }
}

//! Field at (fx, fy, fz) of the points [k0, k1) of `P`: Newtonian when
//! !Soft, else spline-softened with h_s2, hinv, h_s in the list's units;
//! each pair at the nearest image and times the law's factors (law in the
//! list's units); added to the sums.
template <bool Soft, class T, class Law>
[[gnu::always_inline]] inline void sum_points(const Points<T>& P, std::size_t k0, std::size_t k1,
                                              T fx, T fy, T fz, T hs2, T hinv, T hs,
                                              const Law& lref, T& ax, T& ay, T& az, T& phi) {
  const auto law = lref.template as<T>();  // constants in T: the loop vectorises
  const T *x = P.x.data(), *y = P.y.data(), *z = P.z.data(), *m = P.m.data();
  T bx = 0, by = 0, bz = 0, bp = 0;
#pragma omp simd reduction(+ : bx, by, bz, bp)
  for (std::size_t k = k0; k < k1; ++k) {
    T dx = fx - x[k], dy = fy - y[k], dz = fz - z[k];
    law.wrap(dx, dy, dz);
    if constexpr (!Law::kShortRange) {  // Newtonian: summed straight in
      if constexpr (Soft)
        softened_point_field_simd<T>(dx, dy, dz, m[k], hs2, hinv, hs, bx, by, bz, bp);
      else
        point_field<T>(dx, dy, dz, m[k], bx, by, bz, bp);
    } else {
      T tx = 0, ty = 0, tz = 0, tp = 0;
      if constexpr (Soft)
        softened_point_field_simd<T>(dx, dy, dz, m[k], hs2, hinv, hs, tx, ty, tz, tp);
      else
        point_field<T>(dx, dy, dz, m[k], tx, ty, tz, tp);
      T f, g;
      law.factors(dx * dx + dy * dy + dz * dz, f, g);
      bx += f * tx;
      by += f * ty;
      bz += f * tz;
      bp += g * tp;
    }
  }
  ax += bx;
  ay += by;
  az += bz;
  phi += bp;
}

//! As sum_points for the multipoles of `N`; with Soft, targets within h_s of
//! a node's centre of mass get its softened monopole instead. With the
//! short-range law, the expansion is that of the short-range kernel
//! (node_field_split: its derivatives, not the Newtonian multipoles times the
//! factors, which would be wrong at first order in the node size).
template <bool Quad, bool Soft, class T, class Law>
[[gnu::always_inline]] inline void sum_nodes(const Nodes<T>& N, T fx, T fy, T fz, T hs2, T hinv,
                                             T hs, const Law& lref, T& ax, T& ay, T& az, T& phi) {
  const auto law = lref.template as<T>();  // constants in T: the loop vectorises
  const T *x = N.p.x.data(), *y = N.p.y.data(), *z = N.p.z.data(), *m = N.p.m.data();
  const T *q0 = N.q0.data(), *q1 = N.q1.data(), *q2 = N.q2.data(), *q3 = N.q3.data(),
          *q4 = N.q4.data(), *q5 = N.q5.data();
  const std::size_t n = N.size();
  T bx = 0, by = 0, bz = 0, bp = 0;
#pragma omp simd reduction(+ : bx, by, bz, bp)
  for (std::size_t k = 0; k < n; ++k) {
    T dx = fx - x[k], dy = fy - y[k], dz = fz - z[k];
    law.wrap(dx, dy, dz);
    if constexpr (!Soft && !Law::kShortRange) {  // Newtonian: summed straight in
      node_field<Quad, T>(dx, dy, dz, m[k], q0[k], q1[k], q2[k], q3[k], q4[k], q5[k], bx, by, bz,
                          bp);
    } else {
      const T r2 = dx * dx + dy * dy + dz * dz;
      T nx = 0, ny = 0, nz = 0, np = 0;
      if constexpr (Law::kShortRange) {
        // The expansion of the short-range kernel itself (its derivatives).
        T kK, k1, k2, k3;
        law.node_factors(r2, kK, k1, k2, k3);
        node_field_split<Quad, T>(dx, dy, dz, m[k], q0[k], q1[k], q2[k], q3[k], q4[k], q5[k], kK,
                                  k1, k2, k3, nx, ny, nz, np);
      } else {
        node_field<Quad, T>(dx, dy, dz, m[k], q0[k], q1[k], q2[k], q3[k], q4[k], q5[k], nx, ny, nz,
                            np);
      }
      if constexpr (Soft) {
        // Within h_s of the centre of mass: the softened monopole (times the
        // pair factors with the short-range law).
        T sx = 0, sy = 0, sz = 0, sp = 0, f, g;
        softened_point_field_simd<T>(dx, dy, dz, m[k], hs2, hinv, hs, sx, sy, sz, sp);
        law.factors(r2, f, g);
        const bool outside = r2 >= hs2;
        nx = outside ? nx : f * sx;
        ny = outside ? ny : f * sy;
        nz = outside ? nz : f * sz;
        np = outside ? np : g * sp;
      }
      bx += nx;
      by += ny;
      bz += nz;
      bp += np;
    }
  }
  ax += bx;
  ay += by;
  az += bz;
  phi += bp;
}

//! The Ewald law's correction (monopole, as GADGET-2) of every entry of the
//! list at the target x_i, per unit G in code units; the target's own images
//! included.
template <class T>
void ewald_correction(const tree::Octree<3>& t, const ParticleStore<3>& s, const Group& grp,
                      const Setup& su, const EwaldLaw& law, const Lists<T>& L, std::uint32_t i,
                      double& ax, double& ay, double& az, double& phi) {
  const double xi = s.pos[i][0], yi = s.pos[i][1], zi = s.pos[i][2];
  const double il = 1.0 / su.sl, im = 1.0 / su.sm;
  // Offsets d = x_i - x_j with components in (-L, L) (wrap's range): the
  // list entries relative to the group centre, the rest in the box.
  auto entry = [&](double dx, double dy, double dz, double m) {
    law.wrap(dx, dy, dz);
    law.correct(dx, dy, dz, m, ax, ay, az, phi);
  };
  const double fx = xi - L.c[0], fy = yi - L.c[1], fz = zi - L.c[2];
  auto points = [&](const Points<T>& P, std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k)
      entry(fx - il * P.x[k], fy - il * P.y[k], fz - il * P.z[k], im * P.m[k]);
  };
  points(L.far_n.p, 0, L.far_n.size());
  points(L.far_p, 0, L.far_p.size());
  points(L.soft_n.p, 0, L.soft_n.size());
  const std::size_t self =
      L.own_begin == Lists<T>::npos ? L.soft_p.size() : L.own_begin + (i - grp.begin);
  points(L.soft_p, 0, self);
  if (self < L.soft_p.size()) points(L.soft_p, self + 1, L.soft_p.size());
  for (std::size_t k = 0; k < L.exact_p.size(); ++k)
    entry(xi - L.exact_p.x[k], yi - L.exact_p.y[k], zi - L.exact_p.z[k], L.exact_p.m[k]);
  for (const std::int32_t n : L.exact_n)
    entry(xi - t.com[n][0], yi - t.com[n][1], zi - t.com[n][2], t.mass[n]);
  for (std::uint32_t j = grp.begin; j < grp.end && L.own_begin == Lists<T>::npos; ++j)
    if (j != i) entry(xi - s.pos[j][0], yi - s.pos[j][1], zi - s.pos[j][2], s.mass[j]);
  law.correct(0.0, 0.0, 0.0, s.mass[i], ax, ay, az, phi);  // own images
}

//! Sums the list for every particle of group `grp`; writes acc_grav and potential.
//! Compiled for three instruction-set levels, chosen at run time by the CPU
//! (the SIMD loops run 2.5x faster with AVX-512 than with SSE2 on Evrard).
//! `law` is in code units.
template <bool Quad, class T, class Law>
VIRIAL_SIMD_CLONES void evaluate(const tree::Octree<3>& t, ParticleStore<3>& s, const Group& grp,
                                 const Setup& su, double G, const Law& law, const Lists<T>& L,
                                 const std::uint8_t* active) {
  // Scaled units back to code units: a ~ M / L^2, phi ~ M / L.
  const double aconv = su.sl * su.sl / su.sm, pconv = su.sl / su.sm;
  const double hs = std::sqrt(su.hs2);
  const T hs2_s = static_cast<T>(su.hs2 * su.sl * su.sl), hs_s = static_cast<T>(hs * su.sl),
          hinv_s = hs > 0.0 ? static_cast<T>(1.0 / (hs * su.sl)) : T(0);
  const Law ls = law.scaled(su.sl);  // the law in the lists' units
  const std::uint32_t b = grp.begin, e = grp.end;
  // One exact (double, code units) pair: softened, nearest image, factors.
  auto exact_pair = [&](double dx, double dy, double dz, double m, double& ax, double& ay,
                        double& az, double& phi) {
    law.wrap(dx, dy, dz);
    if constexpr (!Law::kShortRange) {
      softened_point_field(dx, dy, dz, m, su.hs2, su.hinv, ax, ay, az, phi);
      return;
    }
    double tx = 0, ty = 0, tz = 0, tp = 0, f, g;
    softened_point_field(dx, dy, dz, m, su.hs2, su.hinv, tx, ty, tz, tp);
    law.factors(dx * dx + dy * dy + dz * dz, f, g);
    ax += f * tx;
    ay += f * ty;
    az += f * tz;
    phi += g * tp;
  };
  for (std::uint32_t i = b; i < e; ++i) {
    if (active && !active[i]) continue;  // individual time steps: not a target now
    const double xi = s.pos[i][0], yi = s.pos[i][1], zi = s.pos[i][2];
    const T fx = static_cast<T>((xi - L.c[0]) * su.sl), fy = static_cast<T>((yi - L.c[1]) * su.sl),
            fz = static_cast<T>((zi - L.c[2]) * su.sl);
    T bx = 0, by = 0, bz = 0, bp = 0;  // summed per list in T, then in double
    double ax = 0, ay = 0, az = 0, phi = 0;
    auto flush = [&] {
      ax += aconv * double(bx);
      ay += aconv * double(by);
      az += aconv * double(bz);
      phi += pconv * double(bp);
      bx = by = bz = bp = 0;
    };
    sum_nodes<Quad, false>(L.far_n, fx, fy, fz, hs2_s, hinv_s, hs_s, ls, bx, by, bz, bp);
    flush();
    sum_points<false>(L.far_p, 0, L.far_p.size(), fx, fy, fz, hs2_s, hinv_s, hs_s, ls, bx, by, bz,
                      bp);
    flush();
    sum_nodes<Quad, true>(L.soft_n, fx, fy, fz, hs2_s, hinv_s, hs_s, ls, bx, by, bz, bp);
    flush();
    // Every soft point but the target itself (at own_begin + i - b when the
    // group's own particles are in the list).
    const std::size_t self =
        L.own_begin == Lists<T>::npos ? L.soft_p.size() : L.own_begin + (i - b);
    sum_points<true>(L.soft_p, 0, self, fx, fy, fz, hs2_s, hinv_s, hs_s, ls, bx, by, bz, bp);
    if (self < L.soft_p.size())
      sum_points<true>(L.soft_p, self + 1, L.soft_p.size(), fx, fy, fz, hs2_s, hinv_s, hs_s, ls, bx,
                       by, bz, bp);
    flush();
    for (std::size_t k = 0; k < L.exact_p.size(); ++k) {
      exact_pair(xi - L.exact_p.x[k], yi - L.exact_p.y[k], zi - L.exact_p.z[k], L.exact_p.m[k], ax,
                 ay, az, phi);
    }
    for (const std::int32_t n : L.exact_n) {
      double dx = xi - t.com[n][0], dy = yi - t.com[n][1], dz = zi - t.com[n][2];
      law.wrap(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= su.hs2 && !Law::kShortRange) {
        const auto& q = t.quad[n];
        node_field<Quad>(dx, dy, dz, t.mass[n], q[0], q[1], q[2], q[3], q[4], q[5], ax, ay, az,
                         phi);
      } else if (r2 >= su.hs2) {
        const auto& q = t.quad[n];
        if constexpr (Law::kShortRange) {
          double kK, k1, k2, k3;
          law.node_factors(r2, kK, k1, k2, k3);
          node_field_split<Quad, double>(dx, dy, dz, t.mass[n], q[0], q[1], q[2], q[3], q[4], q[5],
                                         kK, k1, k2, k3, ax, ay, az, phi);
        }
      } else {
        exact_pair(dx, dy, dz, t.mass[n], ax, ay, az, phi);
      }
    }
    // The group's own particles, j != i, in index order (unless in soft_p).
    for (std::uint32_t j = b; j < e && L.own_begin == Lists<T>::npos; ++j) {
      if (j == i) continue;
      exact_pair(xi - s.pos[j][0], yi - s.pos[j][1], zi - s.pos[j][2], s.mass[j], ax, ay, az, phi);
    }
    if constexpr (Law::kEwald) ewald_correction(t, s, grp, su, law, L, i, ax, ay, az, phi);
    s.acc_grav[i] = V(G * ax, G * ay, G * az);
    s.potential[i] = G * phi;
  }
}

}  // namespace

template <class Opening, class Law>
GravityStats tree_gravity(ParticleStore<3>& store, const tree::Octree<3>& tree,
                          const GravityParams& params, const Opening& opening, FarField precision,
                          const Law& law, std::span<const std::uint8_t> active) {
  if (!(params.softening >= 0.0)) throw InputError("gravity.softening must be >= 0");
  const std::size_t n = store.size();
  GravityStats stats;
  if (Opening::needs_old_acceleration && store.acc_grav.size() != n)
    throw RuntimeFailure(std::string("tree_gravity: the ") + std::string(Opening::name) +
                         " opening criterion needs the previous accelerations");
  store.acc_grav.resize(n, V::Zero());
  store.potential.resize(n, 0.0);
  store.force_cost.resize(n, 0.0);
  if (n == 0) return stats;
  if (tree.size() == 0 || tree.count(0) != n)
    throw RuntimeFailure("tree_gravity: the tree does not cover the particle store (rebuild it)");

  const double hs = spline_radius(params.softening);
  Setup su;
  su.hs2 = hs * hs;
  su.hinv = hs > 0.0 ? 1.0 / hs : 0.0;
  const double L0 = tree.root_size > 0.0 ? tree.root_size : 1.0;
  const double M0 = tree.mass[0] > 0.0 ? tree.mass[0] : 1.0;
  su.sl = 1.0 / L0;
  su.sm = 1.0 / M0;
  // Far-field entries need r >= 1e-5 L0 so that float r^-7 cannot overflow.
  su.far2 = std::max(su.hs2, 1e-10 * L0 * L0);
  su.soft_simd = su.far2 == su.hs2;
  if constexpr (Law::kPeriodic) su.half_box = 0.5 * law.box;
  if constexpr (Law::kShortRange) {
    su.rcut2 = law.rcut2;
    su.open_l2 = law.open_l2;
  }
  // Relative criterion per unit G: G M l^2 / d^4 <= alpha |a|  <=>  M l^2 <= alpha (|a| / G) d^4.
  const double G = params.G;

  if (!active.empty() && active.size() != n)
    throw RuntimeFailure("tree_gravity: the active mask does not match the particle store");
  const std::uint8_t* act = active.empty() ? nullptr : active.data();
  const std::vector<WalkNode> walk = walk_nodes(tree);
  const tree::WalkGroups<3> groups = tree::walk_groups(tree);
  const auto ngroups = static_cast<std::int64_t>(groups.size());
  std::uint64_t n_part = 0, n_node = 0;
  auto run = [&]<class T>(T) {
#pragma omp parallel reduction(+ : n_part, n_node)
    {
      Lists<T> L;
#pragma omp for schedule(dynamic, 4)
      for (std::int64_t gi = 0; gi < ngroups; ++gi) {
        const auto g = static_cast<std::size_t>(gi);
        Group grp{groups.begin[g], groups.end[g], groups.lo[g], groups.hi[g]};
        std::uint64_t nl = grp.end - grp.begin;  // targets of the group
        if (act) {                               // only the active particles' box needs the walk
          nl = 0;
          for (std::uint32_t i = grp.begin; i < grp.end; ++i) nl += act[i] != 0;
          if (nl == 0) continue;
          tree::target_box(
              store, grp.begin, grp.end, [&](std::uint32_t i) { return act[i] != 0; }, grp.lo,
              grp.hi);
        }
        double a_min = 0.0;
        if constexpr (Opening::needs_old_acceleration) {
          a_min = std::numeric_limits<double>::infinity();
          for (std::uint32_t i = grp.begin; i < grp.end; ++i)
            a_min = std::min(a_min, store.acc_grav[i].norm());
          a_min = G > 0.0 ? a_min / G : 0.0;
        }
        L.clear();
        build_lists(tree, walk, store, grp, su, opening, law, a_min, L);
        if (params.quadrupole)
          evaluate<true>(tree, store, grp, su, G, law, L, act);
        else
          evaluate<false>(tree, store, grp, su, G, law, L, act);
        const std::uint64_t own = L.own_begin == Lists<T>::npos ? nl : 0;  // not in soft_p
        n_part += nl * (L.far_p.size() + L.soft_p.size() + L.exact_p.size() + own - 1);
        n_node += nl * (L.far_n.size() + L.soft_n.size() + L.exact_n.size());
        // Each target's cost: the whole list, its group's other members
        // included (the decomposition's weights, GADGET-4's GravCost). The
        // list is the group's, whatever thread walks it: thread-count
        // independent.
        const std::size_t members =
            L.own_begin == Lists<T>::npos ? std::size_t{grp.end - grp.begin} : 0;
        const double cost =
            static_cast<double>(L.far_p.size() + L.soft_p.size() + L.exact_p.size() + members - 1 +
                                L.far_n.size() + L.soft_n.size() + L.exact_n.size());
        for (std::uint32_t i = grp.begin; i < grp.end; ++i)
          if (!act || act[i]) store.force_cost[i] += cost;
      }
    }
  };
  if (precision == FarField::Single)
    run(float{});
  else
    run(double{});
  stats.particle_interactions = n_part;
  stats.node_interactions = n_node;
  return stats;
}

// Every opening criterion with every pair law.
#define VIRIAL_TREE_GRAVITY(O, W)                                                              \
  template GravityStats tree_gravity<O, W>(ParticleStore<3>&, const tree::Octree<3>&,          \
                                           const GravityParams&, const O&, FarField, const W&, \
                                           std::span<const std::uint8_t>);
VIRIAL_TREE_GRAVITY(GeometricOpening, OpenLaw)
VIRIAL_TREE_GRAVITY(RelativeOpening, OpenLaw)
VIRIAL_TREE_GRAVITY(GeometricOpening, ShortRangeLaw)
VIRIAL_TREE_GRAVITY(RelativeOpening, ShortRangeLaw)
VIRIAL_TREE_GRAVITY(GeometricOpening, EwaldLaw)
VIRIAL_TREE_GRAVITY(RelativeOpening, EwaldLaw)
#undef VIRIAL_TREE_GRAVITY

double potential_energy(const ParticleStore<3>& store) {
  double e = 0.0;
  for (std::size_t i = 0; i < store.size(); ++i) e += store.mass[i] * store.potential[i];
  return 0.5 * e;
}

}  // namespace virial::gravity
