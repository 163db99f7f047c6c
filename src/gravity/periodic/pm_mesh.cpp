//! Particle-mesh long-range gravity (Springel 2005, MNRAS 364, 1105, sec. 3,
//! eqs. 5-6; Hockney & Eastwood 1988, ch. 5-8, for the CIC/TSC windows and
//! the 4-point difference).
#include "gravity/periodic/pm_mesh.hpp"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/errors.hpp"
#include "gravity/periodic/pm_stencil.hpp"

namespace virial::gravity {
namespace {

using pm_detail::stencil;
using pm_detail::width;
using pm_detail::wrap_coordinate;

constexpr double kPi = 3.14159265358979323846;

//! sin(x) / x.
inline double sinc(double x) {
  return std::fabs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x;
}

}  // namespace

PmSolver::PmSolver(double box, const PmOptions& options,
                   std::shared_ptr<const MeshProcesses> processes)
    : opt_(options), n_(options.grid), box_(box), procs_(std::move(processes)) {
  if (n_ < 8)
    throw InputError("gravity.pm_grid = " + std::to_string(n_) + " is too small (at least 8)");
  if (!(box > 0.0)) throw InputError("the PM mesh needs a periodic box with BoxSize > 0");
  if (!(opt_.split_cells > 0.0)) throw InputError("the PM split scale must be > 0 mesh cells");
  cell_ = box_ / n_;
  r_s_ = opt_.split_cells * cell_;
  wrap_.resize(static_cast<std::size_t>(n_ + 2 * kGhost));
  for (int k = -kGhost; k < n_ + kGhost; ++k) wrap_[k + kGhost] = (k % n_ + n_) % n_;
  // Several processes: the plans are collective, made in long_range(), which
  // every process calls at the same point of the step.
  if (!procs_) set_up(serial_slab_fft(n_));
}

PmSolver::~PmSolver() = default;

void PmSolver::set_up(std::unique_ptr<SlabFft> fft) {
  fft_ = std::move(fft);
  const SlabLayout& l = fft_->layout();
  const int r = procs_ ? procs_->rank() : 0;
  slab_ = {n_, l.x_start[static_cast<std::size_t>(r)], l.x_start[static_cast<std::size_t>(r) + 1]};
  full_ = slab_.planes() == n_;
  // A slab of at most n - kGhost planes has no plane twice among its
  // ghosts and its own (FFTW's blocks of ceil(n / P) planes: n >= 8, P >= 2).
  if (!full_ && slab_.planes() > n_ - kGhost)
    throw RuntimeFailure("PM mesh: a slab of " + std::to_string(slab_.planes()) + " of " +
                         std::to_string(n_) + " planes is not supported");
  mesh_.assign(static_cast<std::size_t>(slab_.planes() + 2 * kGhost) * n_ * n_, 0.0);
}

// The window's first plane i0 (global, from -1 to n) as a local plane
// index, or kOutside when the window [i0, i0 + wd) misses this slab. One
// slab of all planes: the ghosts take the wrapped parts (fold_ghosts).
int PmSolver::local_first(int i0, int wd) const {
  if (full_) return i0 - slab_.x0 + kGhost;
  for (const int k : {0, -n_, n_}) {
    const int g = i0 + k;
    if (g + wd > slab_.x0 && g < slab_.x1) return g - slab_.x0 + kGhost;
  }
  return kOutside;
}

// Whether local plane lx is one of this process's planes (or a ghost copy of one).
bool PmSolver::owns(int lx) const {
  const int g = ((slab_.x0 - kGhost + lx) % n_ + n_) % n_;
  return g >= slab_.x0 && g < slab_.x1;
}

void PmSolver::assign(const std::vector<Vec<3>>& pos, const std::vector<double>& mass) {
  const int wd = width(opt_.assignment);
  const int* wrap = wrap_.data() + kGhost;  // wrap[k] = k mod n
  const double inv = 1.0 / cell_;
  const int planes = slab_.planes() + 2 * kGhost;
  const std::size_t plane = static_cast<std::size_t>(n_) * n_;
  // Each thread owns a range of planes and goes through every particle in
  // store order, adding the shares that fall on its planes: every mesh
  // point sums its particles in store order, as one thread would, so the
  // mesh is the same bit for bit for any thread count.
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const int p0 = planes * t / nt, p1 = planes * (t + 1) / nt;
    std::fill(mesh_.begin() + static_cast<std::ptrdiff_t>(p0 * plane),
              mesh_.begin() + static_cast<std::ptrdiff_t>(p1 * plane), 0.0);
    for (std::size_t i = 0; i < pos.size(); ++i) {
      double w[3][3];
      int i0[3];
      i0[0] = stencil(opt_.assignment, wrap_coordinate(pos[i][0], box_) * inv + shift_, w[0]);
      const int lx0 = local_first(i0[0], wd);
      if (lx0 == kOutside) continue;  // another slab's particle (interlacing: the other mesh's)
      const int a0 = std::max(0, p0 - lx0), a1 = std::min(wd, p1 - lx0);
      if (a0 >= a1) continue;  // none of its planes is this thread's
      for (int d = 1; d < 3; ++d)
        i0[d] = stencil(opt_.assignment, wrap_coordinate(pos[i][d], box_) * inv + shift_, w[d]);
      for (int a = a0; a < a1; ++a) {
        const double wa = mass[i] * w[0][a];
        for (int b = 0; b < wd; ++b) {
          const int y = wrap[i0[1] + b];
          const double wab = wa * w[1][b];
          double* rowp = &mesh_[at(lx0 + a, y, 0)];
          for (int c = 0; c < wd; ++c) rowp[wrap[i0[2] + c]] += wab * w[2][c];
        }
      }
    }
  }
}

// The ghost planes hold mass of the planes beyond this slab. One slab of all
// planes: they are its own planes across the periodic boundary, added there.
// Several slabs: another slab's planes; its owner received the particle too
// (every owner of a plane in its window does) and assigns that share itself.
void PmSolver::fold_ghosts() {
  const int total = slab_.planes() + 2 * kGhost;
  const std::size_t plane = static_cast<std::size_t>(n_) * n_;
  for (int lx = 0; lx < total; ++lx) {
    if (lx >= kGhost && lx < kGhost + slab_.planes()) continue;
    double* src = &mesh_[at(lx, 0, 0)];
    if (owns(lx)) {
      const int g = ((slab_.x0 - kGhost + lx) % n_ + n_) % n_;
      double* dst = &mesh_[at(g - slab_.x0 + kGhost, 0, 0)];
      for (std::size_t k = 0; k < plane; ++k) dst[k] += src[k];
    }
    std::fill(src, src + plane, 0.0);
  }
}

// Inverse of fold_ghosts: the ghost planes receive copies of the owners' planes.
void PmSolver::fill_ghosts() {
  if (!full_) {
    // Only the 4-point differences read beyond the owned planes (each
    // process interpolates its own planes' share).
    if (opt_.gradient == MeshGradient::FourPoint) fill_ghosts_from_neighbours();
    return;
  }
  const int total = slab_.planes() + 2 * kGhost;
  const std::size_t plane = static_cast<std::size_t>(n_) * n_;
  for (int lx = 0; lx < total; ++lx) {
    if (lx >= kGhost && lx < kGhost + slab_.planes()) continue;
    const int g = ((slab_.x0 - kGhost + lx) % n_ + n_) % n_;
    const double* src = &mesh_[at(g - slab_.x0 + kGhost, 0, 0)];
    double* dst = &mesh_[at(lx, 0, 0)];
    std::copy(src, src + plane, dst);
  }
}

void PmSolver::copy_to_fft() {
  const std::size_t row = 2 * (n_ / 2 + 1);
  const int planes = slab_.planes(), n = n_;
  double* fft = fft_->data();
#pragma omp parallel for schedule(static)
  for (int p = 0; p < planes; ++p)
    for (int y = 0; y < n; ++y) {
      const double* src = &mesh_[at(p + kGhost, y, 0)];
      double* dst = fft + (static_cast<std::size_t>(p) * n + y) * row;
      std::copy(src, src + n, dst);
    }
}

void PmSolver::copy_from_fft() {
  const std::size_t row = 2 * (n_ / 2 + 1);
  const int planes = slab_.planes(), n = n_;
  double* fft = fft_->data();
#pragma omp parallel for schedule(static)
  for (int p = 0; p < planes; ++p)
    for (int y = 0; y < n; ++y) {
      const double* src = fft + (static_cast<std::size_t>(p) * n + y) * row;
      std::copy(src, src + n, &mesh_[at(p + kGhost, y, 0)]);
    }
}

// phi_k = -4 pi G rho_k exp(-k^2 r_s^2) / (k^2 W(k)^2), rho = assigned mass /
// cell^3; FFTW's unnormalised round trip divided out. k = 0 is zero.
void PmSolver::apply_green(double G) {
  const int n = n_, nz = n_ / 2 + 1;
  const double kf = 2.0 * kPi / box_, rs2 = r_s_ * r_s_;
  const double norm = 1.0 / (std::pow(cell_, 3) * std::pow(static_cast<double>(n), 3));
  const int p = opt_.assignment == MassAssignment::Cic ? 2 : 3;
  // Separable per axis: exp(-k_d^2 r_s^2) / W_d^2 with W_d = sinc(k_d cell / 2)^p.
  std::vector<double> f(n), q2(n);
  for (int i = 0; i < n; ++i) {
    const int q = i <= n / 2 ? i : i - n;
    const double kd = kf * q;
    f[i] = std::exp(-kd * kd * rs2) / std::pow(sinc(kPi * q / n), 2 * p);
    q2[i] = kd * kd;
  }
  const double c0 = -4.0 * kPi * G * norm;
  auto* c = reinterpret_cast<fftw_complex*>(fft_->data());
  // This process's k planes: all k_x with one process; FFTW-MPI's
  // transposed output holds planes of k_y ([k_y][k_x][k_z]).
  const SlabLayout& l = fft_->layout();
  const int k0 = l.k0, k1 = l.k1;
  const bool tr = l.transposed;
#pragma omp parallel for schedule(static)
  for (int o = k0; o < k1; ++o) {
    for (int in = 0; in < n; ++in) {
      const int ix = tr ? in : o, iy = tr ? o : in;
      const double fxy = c0 * f[ix] * f[iy], kxy = q2[ix] + q2[iy];
      const std::size_t kk = (static_cast<std::size_t>(o - k0) * n + in) * nz;
      for (int iz = 0; iz < nz; ++iz) {
        const double k2 = kxy + q2[iz];
        const double g = k2 > 0.0 ? fxy * f[iz] / k2 : 0.0;  // k = 0: zero (mean added later)
        c[kk + iz][0] *= g;
        c[kk + iz][1] *= g;
      }
    }
  }
}

void PmSolver::interpolate(const std::vector<Vec<3>>& pos, std::vector<Vec<3>>& acc,
                           std::vector<double>& pot, int component) const {
  const int wd = width(opt_.assignment);
  const double inv = 1.0 / cell_, fd = 1.0 / (12.0 * cell_);
  const bool four_point = component < 0 && opt_.gradient == MeshGradient::FourPoint;
  const auto np = static_cast<std::int64_t>(pos.size());
  const int* wrap = wrap_.data() + kGhost;  // wrap[k] = k mod n for k in [-kGhost, n + kGhost)
  const std::size_t row = static_cast<std::size_t>(n_), plane = row * n_;
  const double* mesh = mesh_.data();
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < np; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    double w[3][3];
    int i0[3];
    for (int d = 0; d < 3; ++d)
      i0[d] = stencil(opt_.assignment, wrap_coordinate(pos[i][d], box_) * inv + shift_, w[d]);
    const int lx0 = local_first(i0[0], wd);
    if (lx0 == kOutside) continue;  // no plane of this slab (its field is zero here)
    double phi = 0.0, gx = 0.0, gy = 0.0, gz = 0.0;
    for (int a = 0; a < wd; ++a) {
      // Several slabs: this slab's share (the other owners add theirs).
      if (!full_ && !owns(lx0 + a)) continue;
      const std::size_t px = static_cast<std::size_t>(lx0 + a) * plane;
      for (int b = 0; b < wd; ++b) {
        const int yb = i0[1] + b;
        const std::size_t y = wrap[yb] * row;
        const double wab = w[0][a] * w[1][b];
        for (int c = 0; c < wd; ++c) {
          const int zc = i0[2] + c;
          const std::size_t z = wrap[zc];
          const double wt = wab * w[2][c];
          const double* m = mesh + px + y + z;
          phi += wt * *m;
          if (four_point) {
            gx += wt * (8.0 * (m[plane] - m[-static_cast<std::ptrdiff_t>(plane)]) -
                        (m[2 * plane] - m[-2 * static_cast<std::ptrdiff_t>(plane)]));
            const double* r = mesh + px + z;
            gy += wt * (8.0 * (r[wrap[yb + 1] * row] - r[wrap[yb - 1] * row]) -
                        (r[wrap[yb + 2] * row] - r[wrap[yb - 2] * row]));
            const double* q = mesh + px + y;
            gz += wt *
                  (8.0 * (q[wrap[zc + 1]] - q[wrap[zc - 1]]) - (q[wrap[zc + 2]] - q[wrap[zc - 2]]));
          }
        }
      }
    }
    if (component >= 0) {
      acc[i][component] = phi;  // the mesh holds that component of the acceleration
    } else {
      pot[i] = phi;
      if (four_point) acc[i] = Vec<3>(-gx * fd, -gy * fd, -gz * fd);
    }
  }
}

void PmSolver::long_range(const std::vector<Vec<3>>& pos, const std::vector<double>& mass, double G,
                          std::vector<Vec<3>>& acc, std::vector<double>& pot) {
  if (procs_)
    distributed_meshes(pos, mass, G, acc, pot);
  else
    meshes(pos, mass, G, acc, pot);
  // The k = 0 limit of the long-range Green's function, -4 pi G (exp(-k^2
  // r_s^2) - 1) / k^2 -> 4 pi G r_s^2, times the mean density: the short-range
  // kernel erfc(r / 2 r_s) / r has a non-zero mean, and this constant makes
  // mesh + short range have zero mean, as the Ewald potential (with several
  // processes, the total mass is a sum over them).
  double mtot = 0.0;
  for (const double m : mass) mtot += m;
  if (procs_) procs_->sum(std::span<double>(&mtot, 1));
  const double offset = 4.0 * kPi * G * r_s_ * r_s_ * mtot / (box_ * box_ * box_);
  for (double& p : pot) p += offset;
}

// The mesh (and its interlaced twin) of these particles, on this slab.
void PmSolver::meshes(const std::vector<Vec<3>>& pos, const std::vector<double>& mass, double G,
                      std::vector<Vec<3>>& acc, std::vector<double>& pot) {
  one_mesh(pos, mass, G, 0.0, acc, pot);
  if (opt_.interlace) {
    std::vector<Vec<3>> a2;
    std::vector<double> p2;
    one_mesh(pos, mass, G, 0.5, a2, p2);
    const auto np = static_cast<std::int64_t>(pos.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < np; ++i) {
      acc[i] = 0.5 * (acc[i] + a2[i]);
      pot[i] = 0.5 * (pot[i] + p2[i]);
    }
  }
}

void PmSolver::one_mesh(const std::vector<Vec<3>>& pos, const std::vector<double>& mass, double G,
                        double shift, std::vector<Vec<3>>& acc, std::vector<double>& pot) {
  shift_ = shift;
  acc.assign(pos.size(), Vec<3>::Zero());
  pot.assign(pos.size(), 0.0);
  assign(pos, mass);
  fold_ghosts();
  copy_to_fft();
  fft_->forward();
  apply_green(G);
  const bool spectral = opt_.gradient == MeshGradient::Spectral;
  const SlabLayout& l = fft_->layout();
  const std::size_t ncplx = static_cast<std::size_t>(l.k1 - l.k0) * n_ * (n_ / 2 + 1);
  if (spectral) {  // a copy of 2 ncplx doubles: on every thread
    phik_.resize(2 * ncplx);
    const double* src = fft_->data();
    const auto nc = static_cast<std::int64_t>(2 * ncplx);
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < nc; ++k) phik_[k] = src[k];
  }
  fft_->backward();
  copy_from_fft();
  fill_ghosts();
  interpolate(pos, acc, pot, -1);
  if (!spectral) return;
  // a_k = -i k phi_k per axis (the Nyquist plane's derivative set to zero).
  const int n = n_, nz = n_ / 2 + 1;
  const double kf = 2.0 * kPi / box_;
  const int k0 = l.k0, k1 = l.k1;
  const bool tr = l.transposed;
  for (int d = 0; d < 3; ++d) {
    auto* c = reinterpret_cast<fftw_complex*>(fft_->data());
    const auto* s = reinterpret_cast<const fftw_complex*>(phik_.data());
#pragma omp parallel for schedule(static)
    for (int o = k0; o < k1; ++o)
      for (int in = 0; in < n; ++in)
        for (int iz = 0; iz < nz; ++iz) {
          const int ix = tr ? in : o, iy = tr ? o : in;
          const int q[3] = {ix <= n / 2 ? ix : ix - n, iy <= n / 2 ? iy : iy - n, iz};
          const int qd = q[d];
          const double kd = (2 * std::abs(qd) == n) ? 0.0 : kf * qd;
          const std::size_t k = (static_cast<std::size_t>(o - k0) * n + in) * nz + iz;
          c[k][0] = kd * s[k][1];
          c[k][1] = -kd * s[k][0];
        }
    fft_->backward();
    copy_from_fft();
    fill_ghosts();
    interpolate(pos, acc, pot, d);
  }
}

}  // namespace virial::gravity
