//! Global root cell, weighted splitter search and load statistics of the
//! space-filling-curve decomposition (parallel/domain.hpp).
#include "parallel/domain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/dims.hpp"
#include "core/errors.hpp"

namespace virial::parallel {

template <int Dim>
RootCell<Dim> global_root_cell(const Communicator& comm, std::span<const Vec<Dim>> pos,
                               const Box<Dim>& box) {
  using V = Vec<Dim>;
  RootCell<Dim> root;
  if (box.periodic) {
    root.lo = V::Zero();
    root.size = box.size.maxCoeff();
    if (!(root.size > 0.0)) throw InputError("domain decomposition: periodic box of size <= 0");
    return root;
  }
  // [0, Dim): -min, [Dim, 2 Dim): max, [2 Dim]: count; one Max reduction.
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, 2 * Dim + 2> r;
  r.fill(-inf);
  bool finite = true;
  for (const auto& x : pos) {
    finite = finite && x.allFinite();
    for (int d = 0; d < Dim; ++d) {
      r[d] = std::max(r[d], -x[d]);
      r[Dim + d] = std::max(r[Dim + d], x[d]);
    }
  }
  r[2 * Dim] = pos.empty() ? 0.0 : 1.0;
  r[2 * Dim + 1] = finite ? 0.0 : 1.0;
  comm.allreduce(std::span<double>(r), Op::Max);
  if (r[2 * Dim + 1] > 0)
    throw InputError("domain decomposition: a particle position is not finite (check the IC file)");
  if (r[2 * Dim] == 0) return root;  // no particles anywhere: unit cell at the origin
  V blo, bhi;
  for (int d = 0; d < Dim; ++d) {
    blo[d] = -r[d];
    bhi[d] = r[Dim + d];
  }
  // The same enlargement as tree::build's root cell (docs/notes/tree.md).
  const double ext = (bhi - blo).maxCoeff();
  const double scale = std::max(blo.cwiseAbs().maxCoeff(), bhi.cwiseAbs().maxCoeff());
  if (ext > 0.0) {
    root.size = ext * (1.0 + 1e-6) + 1e-12 * scale;
  } else {
    root.size = scale > 0.0 ? 1e-6 * scale : 1.0;
  }
  root.lo = 0.5 * (blo + bhi) - V::Constant(0.5 * root.size);
  return root;
}

template <int Dim>
int Domain<Dim>::owner(std::uint64_t k) const {
  const auto it = std::upper_bound(splitters.begin(), splitters.end(), k);
  const auto r = static_cast<int>(it - splitters.begin()) - 1;
  return std::clamp(r, 0, pieces() - 1);
}

namespace {

// Weights become integers (w / w_max * 2^bits, the global sum below 2^62):
// integer sums are exact, so every process takes the same bisection steps
// whatever the reduction order, and the cut does not depend on the process count.
std::vector<std::uint64_t> integer_weights(const Communicator& comm,
                                           std::span<const double> weights, std::size_t n) {
  bool ok = true;
  double wmax = 0;
  for (double w : weights) {
    ok = ok && std::isfinite(w) && w >= 0;
    wmax = std::max(wmax, w);
  }
  if (!all_true(comm, ok))
    throw std::invalid_argument("find_splitters: weights must be finite and >= 0");
  const std::uint64_t count = comm.allreduce(std::uint64_t{n}, Op::Sum);
  int bits = 62;
  while (bits > 0 && (std::uint64_t{1} << (62 - bits)) <= count) --bits;
  bits = std::min(bits, 52);
  const double unit = std::ldexp(1.0, bits);
  std::vector<std::uint64_t> q(n, static_cast<std::uint64_t>(unit));
  // Unweighted only when no process has weights: a process that holds no
  // particles has none either way, and must still join the reduction below.
  if (all_true(comm, weights.empty())) return q;
  wmax = comm.allreduce(wmax, Op::Max);  // exact: the same on every process
  for (std::size_t i = 0; i < n; ++i)
    q[i] = wmax > 0 ? static_cast<std::uint64_t>(std::llround(weights[i] / wmax * unit)) : 0;
  return q;
}

//! Moves each exact splitter s[r] (target weight below: target[r - 1]) to
//! the boundary of the coarsest key cell that keeps the weight below it
//! within tolerance / 2 of W / P of the target, so that a piece differs
//! from W / P by at most `tolerance` of it: a cut along a coarse cell is a
//! compact surface, a cut anywhere along the curve a ragged one with more
//! ghosts and exports (docs/notes/parallel.md "Decomposition"). The levels
//! by bisection (finer cells bracket the target at least as tightly): five
//! reductions of 2 (P - 1) integers in 3D. Then each splitter becomes 1 +
//! the largest key below it, the value the resume's domain_of_pieces
//! reconstructs. Collective; `below(x)` is this process's weight below key x.
template <int Dim, class Below>
void snap_to_cells(const Communicator& comm, const std::vector<std::uint64_t>& sorted,
                   const Below& below, const std::vector<std::uint64_t>& target, std::uint64_t mean,
                   double tolerance, std::vector<std::uint64_t>& s) {
  constexpr int bits = tree::kKeyBits<Dim>;
  const std::size_t m = target.size();  // P - 1 splitters
  const auto slack = static_cast<std::uint64_t>(0.5 * tolerance * static_cast<double>(mean));
  auto span_of = [](int level) { return std::uint64_t{1} << ((bits - level) * Dim); };
  // Per splitter: the coarsest level known to work (bits: the exact key's
  // own cell) and the finest known to fail, and the chosen key.
  std::vector<int> good(m, bits), bad(m, 0);
  std::vector<std::uint64_t> best(s.begin() + 1, s.end() - 1);
  for (;;) {
    std::vector<int> level(m, -1);
    bool open = false;
    for (std::size_t j = 0; j < m; ++j)
      if (good[j] - bad[j] > 1) {
        level[j] = (good[j] + bad[j]) / 2;
        open = true;
      }
    if (!open) break;  // alike on every process
    std::vector<std::uint64_t> w(2 * m, 0), x(2 * m, 0);
    for (std::size_t j = 0; j < m; ++j) {
      if (level[j] < 0) continue;
      const std::uint64_t span = span_of(level[j]);
      x[2 * j] = s[j + 1] / span * span;
      x[2 * j + 1] = std::min(x[2 * j] + span, kKeyEnd<Dim>);
      w[2 * j] = below(x[2 * j]);
      w[2 * j + 1] = below(x[2 * j + 1]);
    }
    comm.allreduce(std::span<std::uint64_t>(w), Op::Sum);
    for (std::size_t j = 0; j < m; ++j) {
      if (level[j] < 0) continue;
      const std::uint64_t t = target[j];
      const std::uint64_t d_lo = t - std::min(t, w[2 * j]),
                          d_hi = w[2 * j + 1] - std::min(t, w[2 * j + 1]);
      if (std::min(d_lo, d_hi) <= slack) {
        good[j] = level[j];
        best[j] = d_lo <= d_hi ? x[2 * j] : x[2 * j + 1];
      } else {
        bad[j] = level[j];
      }
    }
  }
  // 1 + the largest key below each chosen splitter (at least 1), in order.
  std::vector<std::uint64_t> past(m, 0);
  for (std::size_t j = 0; j < m; ++j) {
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), best[j]);
    if (it != sorted.begin()) past[j] = *(it - 1) + 1;
  }
  comm.allreduce(std::span<std::uint64_t>(past), Op::Max);
  std::uint64_t run = 1;
  for (std::size_t j = 0; j < m; ++j) {
    run = std::max(run, past[j]);
    s[j + 1] = run;
  }
}

}  // namespace

template <int Dim>
std::vector<std::uint64_t> find_splitters(const Communicator& comm,
                                          std::span<const std::uint64_t> keys,
                                          std::span<const double> weights, double tolerance) {
  const auto P = static_cast<std::uint64_t>(comm.size());
  const std::size_t n = keys.size();
  if (!weights.empty() && weights.size() != n)
    throw std::invalid_argument("find_splitters: one weight per key needed");
  const std::vector<std::uint64_t> q = integer_weights(comm, weights, n);
  // Local keys in order, with the running sum of their weights.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return keys[a] < keys[b] || (keys[a] == keys[b] && a < b);
  });
  std::vector<std::uint64_t> sorted(n), cum(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    sorted[k] = keys[order[k]];
    cum[k + 1] = cum[k] + q[order[k]];
  }
  const auto below = [&](std::uint64_t s) {
    return cum[std::lower_bound(sorted.begin(), sorted.end(), s) - sorted.begin()];
  };
  const std::uint64_t total = comm.allreduce(cum[n], Op::Sum);
  constexpr std::uint64_t end = kKeyEnd<Dim>;
  std::vector<std::uint64_t> s(P + 1, 0);
  s[P] = end;
  if (P == 1) return s;
  if (total == 0) {  // no work anywhere: equal pieces of key space
    for (std::uint64_t r = 1; r < P; ++r) s[r] = end / P * r;
    return s;
  }
  // Splitter r: the smallest s with W(<s) >= t_r = floor(W r / P), by a
  // K-way search on (lo, hi]: each round probes K - 1 points of every open
  // bracket, all splitters together in one reduction, and keeps the probes
  // around the first one that reaches the target. K = 2^b with (P - 1)(K - 1)
  // below 2^16 integers a round: 2 processes cut the 63 key bits in 6 rounds
  // (12 bits a round), 1e4 processes in 32 (2 bits). The result is the
  // unique smallest s, as by bisection.
  std::vector<std::uint64_t> target(P - 1), lo(P - 1, 0), hi(P - 1, end);
  for (std::uint64_t r = 1; r < P; ++r) target[r - 1] = total / P * r + total % P * r / P;
  int bits = 1;
  while (bits < 12 && (P - 1) * ((std::uint64_t{2} << bits) - 1) <= (std::uint64_t{1} << 16))
    ++bits;
  const std::uint64_t K = std::uint64_t{1} << bits;
  std::vector<std::uint64_t> probe((P - 1) * (K - 1)), w(probe.size());
  for (;;) {
    bool open = false;
    for (std::size_t j = 0; j + 1 < P; ++j) {
      open = open || hi[j] - lo[j] > 1;
      for (std::uint64_t k = 1; k < K; ++k) {
        // lo + floor((hi - lo) k / K) without overflow: with hi - lo = q K + r,
        // floor = q k + floor(r k / K) exactly (K = 2^bits, r k < 2^24). In
        // [lo, hi), the last above lo.
        const std::uint64_t span = hi[j] - lo[j];
        const std::uint64_t p = lo[j] + (span >> bits) * k + (((span & (K - 1)) * k) >> bits);
        probe[j * (K - 1) + k - 1] = p;
        w[j * (K - 1) + k - 1] = below(p);
      }
    }
    if (!open) break;  // lo and hi are the same on every process
    comm.allreduce(std::span<std::uint64_t>(w), Op::Sum);
    for (std::size_t j = 0; j + 1 < P; ++j) {
      if (hi[j] - lo[j] <= 1) continue;
      // W(<probe) grows with the probe: those below the target come first.
      for (std::uint64_t k = 0; k + 1 < K; ++k) {
        const std::uint64_t p = probe[j * (K - 1) + k];
        if (p <= lo[j]) continue;  // the bracket is open below: (lo, hi]
        if (w[j * (K - 1) + k] >= target[j]) {
          hi[j] = std::min(hi[j], p);
          break;
        }
        lo[j] = std::max(lo[j], p);
      }
    }
  }
  for (std::uint64_t r = 1; r < P; ++r) s[r] = hi[r - 1];
  if (tolerance > 0) snap_to_cells<Dim>(comm, sorted, below, target, total / P, tolerance, s);
  return s;
}

template <int Dim>
std::vector<KeyCell> cover_key_range(std::uint64_t lo, std::uint64_t hi) {
  if (lo > hi || hi > kKeyEnd<Dim>) throw std::invalid_argument("cover_key_range: bad range");
  constexpr int bits = tree::kKeyBits<Dim>;
  std::vector<KeyCell> out;
  for (std::uint64_t k = lo; k < hi;) {
    // The largest aligned cell that starts at k and ends by hi.
    int level = 0;
    while (level < bits) {
      const int shift = (bits - level) * Dim;
      const std::uint64_t size = std::uint64_t{1} << shift;
      if ((k & (size - 1)) == 0 && hi - k >= size) break;
      ++level;
    }
    out.push_back({k, level});
    k += std::uint64_t{1} << ((bits - level) * Dim);
  }
  return out;
}

template <int Dim>
std::pair<Vec<Dim>, double> cell_geometry(const RootCell<Dim>& root, const KeyCell& c) {
  constexpr int bits = tree::kKeyBits<Dim>;
  const auto q = tree::morton_decode<Dim>(c.first);
  const double unit = root.size / static_cast<double>(std::uint64_t{1} << bits);
  Vec<Dim> lo;
  for (int d = 0; d < Dim; ++d) lo[d] = root.lo[d] + static_cast<double>(q[d]) * unit;
  return {lo, root.size / static_cast<double>(std::uint64_t{1} << c.level)};
}

double total_weight(std::span<const double> weights, std::size_t n) {
  if (weights.empty()) return static_cast<double>(n);
  double t = 0;
  for (double w : weights) t += w;
  return t;
}

Balance balance(const Communicator& comm, double local_weight) {
  std::array<double, 3> r{-local_weight, local_weight, local_weight};
  comm.allreduce(std::span<double>(r.data(), 2), Op::Max);
  comm.allreduce(std::span<double>(r.data() + 2, 1), Op::Sum);
  Balance b;
  b.min = -r[0];
  b.max = r[1];
  b.total = r[2];
  b.mean = r[2] / comm.size();
  return b;
}

template <int Dim>
Domain<Dim> decompose(const Communicator& comm, const ParticleStore<Dim>& store,
                      const Box<Dim>& box, std::span<const double> weights, double tolerance) {
  Domain<Dim> d;
  d.root = global_root_cell<Dim>(comm, store.pos, box);
  std::vector<std::uint64_t> keys;
  tree::compute_keys<Dim>(store.pos, d.root.lo, d.root.size, keys);
  d.splitters = find_splitters<Dim>(comm, keys, weights, tolerance);
  return d;
}

template <int Dim>
Domain<Dim> domain_of_pieces(const Communicator& comm, const ParticleStore<Dim>& store,
                             const Box<Dim>& box) {
  Domain<Dim> d;
  d.root = global_root_cell<Dim>(comm, store.pos, box);
  std::vector<std::uint64_t> keys;
  tree::compute_keys<Dim>(store.pos, d.root.lo, d.root.size, keys);
  // 1 + the largest key, 0 for none.
  std::uint64_t past = 0;
  for (const std::uint64_t k : keys) past = std::max(past, k + 1);
  const std::vector<std::uint64_t> all = comm.allgather(past);
  const auto P = static_cast<std::size_t>(comm.size());
  d.splitters.assign(P + 1, 0);
  d.splitters[P] = kKeyEnd<Dim>;
  std::uint64_t run = 1;
  for (std::size_t r = 1; r < P; ++r) {
    run = std::max(run, all[r - 1]);
    d.splitters[r] = run;
  }
  return d;
}

#define VIRIAL_INSTANTIATE(D)                                                                  \
  template RootCell<D> global_root_cell<D>(const Communicator&, std::span<const Vec<D>>,       \
                                           const Box<D>&);                                     \
  template struct Domain<D>;                                                                   \
  template std::vector<KeyCell> cover_key_range<D>(std::uint64_t, std::uint64_t);              \
  template std::pair<Vec<D>, double> cell_geometry<D>(const RootCell<D>&, const KeyCell&);     \
  template std::vector<std::uint64_t> find_splitters<D>(                                       \
      const Communicator&, std::span<const std::uint64_t>, std::span<const double>, double);   \
  template Domain<D> decompose<D>(const Communicator&, const ParticleStore<D>&, const Box<D>&, \
                                  std::span<const double>, double);                            \
  template Domain<D> domain_of_pieces<D>(const Communicator&, const ParticleStore<D>&,         \
                                         const Box<D>&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::parallel
