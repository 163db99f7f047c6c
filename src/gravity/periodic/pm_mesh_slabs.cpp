//! The PM mesh on several processes' slabs (gravity/periodic/pm_mesh.hpp;
//! docs/notes/parallel.md "TreePM on slabs"): the particles travel to the
//! slabs, not the mesh to the particles. A process's particles lie in its
//! domain along the space-filling curve, which may span every x-plane, so a
//! patch mesh over their x-range could be the whole mesh; sending each
//! particle (position and mass, 32 B) to the owners of the planes its window
//! touches keeps every process's memory at its slab. Each owner assigns the
//! particles it received on its planes, takes part in FFTW-MPI's transforms,
//! and interpolates its planes' share of the field at them; the shares go
//! back along the same routes and are summed by the particle's process in
//! rank order.
#include <algorithm>
#include <array>
#include <string>

#include "core/errors.hpp"
#include "gravity/periodic/pm_mesh.hpp"
#include "gravity/periodic/pm_stencil.hpp"

namespace virial::gravity {
namespace {

//! The process that owns global plane g in [0, n): the last r with
//! x_start[r] <= g (empty slabs share their start with the next).
int owner_of(const SlabLayout& l, int g) {
  const auto it = std::upper_bound(l.x_start.begin(), l.x_start.end(), g);
  return static_cast<int>(it - l.x_start.begin()) - 1;
}

//! The planes beyond process r's slab that the 4-point differences of its
//! own planes read: [x0 - 2, x0) and [x1, x1 + 2), unwrapped, in order.
std::vector<int> stencil_ghosts(const SlabLayout& l, int r) {
  const int x0 = l.x_start[static_cast<std::size_t>(r)];
  const int x1 = l.x_start[static_cast<std::size_t>(r) + 1];
  if (x1 == x0) return {};
  return {x0 - 2, x0 - 1, x1, x1 + 1};
}

}  // namespace

void PmSolver::distributed_meshes(const std::vector<Vec<3>>& pos, const std::vector<double>& mass,
                                  double G, std::vector<Vec<3>>& acc, std::vector<double>& pot) {
  if (!fft_) set_up(procs_->transform(n_));
  const SlabLayout& l = fft_->layout();
  const auto P = static_cast<std::size_t>(procs_->size());
  const int wd = pm_detail::width(opt_.assignment);
  const double inv = 1.0 / cell_;
  // 1. Routes: particle i to every owner of a plane of its window (both
  // meshes' windows when interlaced), in store order per owner.
  std::vector<std::vector<std::uint32_t>> route(P);
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const double u = pm_detail::wrap_coordinate(pos[i][0], box_) * inv;
    std::array<int, 6> owners{};
    int found = 0;
    for (const double shift : {0.0, 0.5}) {
      if (shift > 0.0 && !opt_.interlace) break;
      double w[3];
      const int i0 = pm_detail::stencil(opt_.assignment, u + shift, w);
      for (int a = 0; a < wd; ++a) {
        const int r = owner_of(l, ((i0 + a) % n_ + n_) % n_);
        if (std::find(owners.begin(), owners.begin() + found, r) == owners.begin() + found)
          owners[static_cast<std::size_t>(found++)] = r;
      }
    }
    for (int k = 0; k < found; ++k)
      route[static_cast<std::size_t>(owners[static_cast<std::size_t>(k)])].push_back(
          static_cast<std::uint32_t>(i));
  }
  std::vector<double> send;
  std::vector<std::size_t> counts(P);
  for (std::size_t r = 0; r < P; ++r) {
    counts[r] = 4 * route[r].size();
    for (const std::uint32_t i : route[r]) {
      send.insert(send.end(), {pos[i][0], pos[i][1], pos[i][2], mass[i]});
    }
  }
  std::vector<std::size_t> got_counts;
  const std::vector<double> got = procs_->exchange(send, counts, got_counts);
  // 2. The meshes of the received particles on this slab (by source rank,
  // then source order: the assignment's sums have a fixed order).
  const std::size_t nw = got.size() / 4;
  std::vector<Vec<3>> wpos(nw), wacc;
  std::vector<double> wmass(nw), wpot;
  for (std::size_t k = 0; k < nw; ++k) {
    wpos[k] = Vec<3>(got[4 * k], got[4 * k + 1], got[4 * k + 2]);
    wmass[k] = got[4 * k + 3];
  }
  meshes(wpos, wmass, G, wacc, wpot);
  // 3. This slab's share of each field back to the particle's process.
  send.clear();
  send.reserve(4 * nw);
  for (std::size_t k = 0; k < nw; ++k)
    send.insert(send.end(), {wpot[k], wacc[k][0], wacc[k][1], wacc[k][2]});
  std::vector<std::size_t> back_counts;
  const std::vector<double> back = procs_->exchange(send, got_counts, back_counts);
  std::size_t sent = 0;
  for (const std::size_t c : counts) sent += c;
  if (back.size() != sent)
    throw RuntimeFailure("PM mesh: the slabs returned " + std::to_string(back.size() / 4) +
                         " shares for " + std::to_string(sent / 4) + " particles sent");
  acc.assign(pos.size(), Vec<3>::Zero());
  pot.assign(pos.size(), 0.0);
  std::size_t at_back = 0;
  for (std::size_t r = 0; r < P; ++r)
    for (const std::uint32_t i : route[r]) {
      pot[i] += back[at_back];
      acc[i] += Vec<3>(back[at_back + 1], back[at_back + 2], back[at_back + 3]);
      at_back += 4;
    }
}

// The 4-point differences' planes beyond this slab, from their owners (one
// exchange; each process knows every slab, so sender and receiver list the
// same planes in the same order).
void PmSolver::fill_ghosts_from_neighbours() {
  const SlabLayout& l = fft_->layout();
  const int P = procs_->size(), me = procs_->rank();
  const std::size_t plane = static_cast<std::size_t>(n_) * n_;
  auto wrapped = [&](int g) { return (g % n_ + n_) % n_; };
  std::vector<double> send;
  std::vector<std::size_t> counts(static_cast<std::size_t>(P), 0);
  for (int r = 0; r < P; ++r)
    for (const int g : stencil_ghosts(l, r)) {
      if (owner_of(l, wrapped(g)) != me) continue;
      const double* src = &mesh_[at(wrapped(g) - slab_.x0 + kGhost, 0, 0)];
      send.insert(send.end(), src, src + plane);
      counts[static_cast<std::size_t>(r)] += plane;
    }
  std::vector<std::size_t> got_counts;
  const std::vector<double> got = procs_->exchange(send, counts, got_counts);
  const std::vector<int> mine = stencil_ghosts(l, me);
  std::size_t off = 0;
  for (int s = 0; s < P; ++s)
    for (const int g : mine) {
      if (owner_of(l, wrapped(g)) != s) continue;
      std::copy(got.begin() + static_cast<std::ptrdiff_t>(off),
                got.begin() + static_cast<std::ptrdiff_t>(off + plane),
                &mesh_[at(g - slab_.x0 + kGhost, 0, 0)]);
      off += plane;
    }
  if (off != got.size()) throw RuntimeFailure("PM mesh: ghost planes do not match the slabs");
}

}  // namespace virial::gravity
