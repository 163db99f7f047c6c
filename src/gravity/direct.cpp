//! Direct summation of GADGET-2 spline-softened gravity (Springel 2005,
//! MNRAS 364, 1105, eq. 4; docs/physics.md §9, §11).
#include "gravity/direct.hpp"

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "gravity/softening.hpp"

namespace virial::gravity {
namespace {

//! The all-pairs sum over the store's particles: positions and masses in
//! contiguous arrays (so that the inner loop streams), the softening's
//! constants, and the sum at one particle in a fixed order (j < i, then
//! j > i, no self term), so that every caller gets the same bits.
class DirectSum {
 public:
  DirectSum(const ParticleStore<3>& store, const GravityParams& params)
      : n_(store.size()), x_(n_), y_(n_), z_(n_), m_(n_) {
    if (!(params.softening >= 0.0)) throw InputError("gravity.softening must be >= 0");
    for (std::size_t j = 0; j < n_; ++j) {
      x_[j] = store.pos[j][0];
      y_[j] = store.pos[j][1];
      z_[j] = store.pos[j][2];
      m_[j] = store.mass[j];
    }
    hs_ = spline_radius(params.softening);
    hs2_ = hs_ * hs_;
    hinv_ = hs_ > 0.0 ? 1.0 / hs_ : 0.0;
    G_ = params.G;
  }

  //! G times the acceleration and the potential at particle i.
  void at(std::size_t i, Vec<3>& acc, double& potential) const {
    double ax = 0, ay = 0, az = 0, phi = 0;
    auto sum = [&](std::size_t j0, std::size_t j1) {
      for (std::size_t j = j0; j < j1; ++j) {
        const double dx = x_[i] - x_[j], dy = y_[i] - y_[j], dz = z_[i] - z_[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 == 0.0 && hs_ == 0.0) continue;
        double g, w;
        softened_pair(r2, hs2_, hinv_, g, w);
        ax -= m_[j] * g * dx;
        ay -= m_[j] * g * dy;
        az -= m_[j] * g * dz;
        phi += m_[j] * w;
      }
    };
    sum(0, i);
    sum(i + 1, n_);
    acc = Vec<3>(G_ * ax, G_ * ay, G_ * az);
    potential = G_ * phi;
  }

 private:
  std::size_t n_;
  std::vector<double> x_, y_, z_, m_;
  double hs_ = 0, hs2_ = 0, hinv_ = 0, G_ = 0;
};

}  // namespace

void direct_gravity(ParticleStore<3>& store, const GravityParams& params) {
  const DirectSum direct(store, params);
  const std::size_t n = store.size();
  store.acc_grav.assign(n, Vec<3>::Zero());
  store.potential.assign(n, 0.0);
  const auto ni = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t i = 0; i < ni; ++i) {
    const auto k = static_cast<std::size_t>(i);
    direct.at(k, store.acc_grav[k], store.potential[k]);
  }
}

std::vector<Vec<3>> direct_gravity_at(const ParticleStore<3>& store, const GravityParams& params,
                                      std::span<const std::size_t> targets) {
  const std::size_t n = store.size();
  for (const std::size_t i : targets)
    if (i >= n) throw RuntimeFailure("direct_gravity_at: target index beyond the store");
  const DirectSum direct(store, params);
  std::vector<Vec<3>> acc(targets.size(), Vec<3>::Zero());
  const auto nt = static_cast<std::int64_t>(targets.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::int64_t k = 0; k < nt; ++k) {
    double phi = 0;
    direct.at(targets[static_cast<std::size_t>(k)], acc[static_cast<std::size_t>(k)], phi);
  }
  return acc;
}

}  // namespace virial::gravity
