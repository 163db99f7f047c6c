//! TreePM and Ewald gravity solvers (gravity/periodic/periodic_solvers.hpp).
#include "gravity/periodic/periodic_solvers.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "gravity/opening.hpp"
#include "gravity/periodic/ewald_table.hpp"
#include "gravity/periodic/pair_laws.hpp"
#include "gravity/periodic/pm_grid.hpp"
#include "gravity/periodic/pm_mesh.hpp"
#include "gravity/tree_gravity.hpp"

namespace virial::gravity {
namespace {

//! The walk with opening criterion O (gravity::with_usable_opening) and pair law `law`.
template <class O, class Law>
GravityStats walk(ParticleStore<3>& store, const tree::Octree<3>& tree, const GravityParams& p,
                  const O& opening, bool first, const Law& law,
                  std::span<const std::uint8_t> active) {
  return with_usable_opening(opening, p, first, store, [&](const auto& usable) {
    return tree_gravity(store, tree, p, usable, FarField::Single, law, active);
  });
}

//! TreePM: the mesh's long-range field plus the tree's short-range sum.
template <class O>
class TreePmSolver final : public GravitySolver {
 public:
  TreePmSolver(const GravityParams& p, double box) : params_(p), opening_(O::from(p)), box_(box) {}
  const GravityParams& params() const override { return params_; }
  void set_softening(double eps) override { params_.softening = checked_softening(eps); }
  std::uint64_t tables_built() const override { return meshes_made_; }

  // One force computation: the tree's short-range sum plus the mesh.
  GravityStats accelerations(ParticleStore<3>& store, const tree::Octree<3>& tree, bool first,
                             std::span<const std::uint8_t> active) const override {
    const GravityStats stats = walk_short(store, tree, first, active);
    mesh_for(store.size()).long_range(store.pos, store.mass, params_.G, acc_, pot_);
    const double self = self_term();
    for (std::size_t i = 0; i < store.size(); ++i) {
      if (!active.empty() && !active[i]) continue;
      store.acc_grav[i] += acc_[i];
      store.potential[i] += pot_[i] + self * store.mass[i];
    }
    return stats;
  }

  bool splits_long_range() const override { return true; }

  GravityStats short_range(ParticleStore<3>& store, const tree::Octree<3>& tree, bool first,
                           std::span<const std::uint8_t> active) const override {
    const GravityStats stats = walk_short(store, tree, first, active);
    const double self = self_term();
    for (std::size_t i = 0; i < store.size(); ++i) {
      if (!active.empty() && !active[i]) continue;
      store.potential[i] += self * store.mass[i];
    }
    return stats;
  }

  void long_range(ParticleStore<3>& store) const override {
    mesh_for(store.size())
        .long_range(store.pos, store.mass, params_.G, store.acc_long, store.potential_long);
  }

  double split_scale(std::size_t n) const override { return mesh_for(n).split_scale(); }

  void share_mesh(std::shared_ptr<const MeshProcesses> processes, std::size_t n_total) override {
    procs_ = std::move(processes);
    n_total_ = n_total;
    pm_.reset();
  }

 private:
  GravityParams params_;
  O opening_;
  double box_;
  GravityStats walk_short(ParticleStore<3>& store, const tree::Octree<3>& tree, bool first,
                          std::span<const std::uint8_t> active) const {
    const double rs = mesh_for(store.size()).split_scale();
    return walk(store, tree, params_, opening_, first,
                ShortRangeLaw::make(box_, rs, kCutOverSplit * rs), active);
  }
  //! The own short-range term's regular part per unit mass, lim (erfc(r / 2
  //! r_s) - 1) / r (mesh_for() has been called).
  double self_term() const {
    return params_.G / (std::sqrt(3.14159265358979323846) * pm_->split_scale());
  }
  //! The mesh for n particles (its size may depend on N: made anew when N changes).
  PmSolver& mesh_for(std::size_t n) const {
    if (n_total_ > 0) n = n_total_;  // several processes: the mesh of the whole run
    if (!pm_ || n != n_) {
      PmOptions o;
      o.grid = resolve_pm_grid(params_.pm_grid, n, "gravity.pm_grid");
      pm_ = std::make_unique<PmSolver>(box_, o, procs_);
      n_ = n;
      ++meshes_made_;
    }
    return *pm_;
  }

  mutable std::unique_ptr<PmSolver> pm_;
  mutable std::size_t n_ = 0;
  mutable std::uint64_t meshes_made_ = 0;
  std::shared_ptr<const MeshProcesses> procs_;  //!< several processes: their slabs
  std::size_t n_total_ = 0;                     //!< several processes: the particles of all
  mutable std::vector<Vec<3>> acc_;
  mutable std::vector<double> pot_;
};

//! Tree at nearest images plus the Ewald table correction.
template <class O>
class EwaldSolver final : public GravitySolver {
 public:
  EwaldSolver(const GravityParams& p, double box) : params_(p), opening_(O::from(p)), box_(box) {}
  const GravityParams& params() const override { return params_; }
  void set_softening(double eps) override { params_.softening = checked_softening(eps); }
  std::uint64_t tables_built() const override { return tables_made_; }

  GravityStats accelerations(ParticleStore<3>& store, const tree::Octree<3>& tree, bool first,
                             std::span<const std::uint8_t> active) const override {
    if (!table_) {
      table_ = std::make_unique<EwaldTable>();  // ~1 s of CPU, once
      ++tables_made_;
    }
    return walk(store, tree, params_, opening_, first, EwaldLaw::make(box_, *table_), active);
  }

 private:
  GravityParams params_;
  O opening_;
  double box_;
  mutable std::unique_ptr<EwaldTable> table_;
  mutable std::uint64_t tables_made_ = 0;
};

}  // namespace

std::unique_ptr<GravitySolver> make_periodic_solver(const GravityParams& p, const Box<3>& box) {
  const double L = box.size[0];
  if (!(L > 0) || box.size[1] != L || box.size[2] != L) {
    throw InputError("periodic gravity needs a cubic box (BoxSize the same along x, y and z)");
  }
  if (p.pm_grid != 0) resolve_pm_grid(p.pm_grid, 0, "gravity.pm_grid");  // the key's checks
  const bool treepm = p.periodic_method == kPeriodicMethods[0];
  if (!treepm && p.periodic_method != kPeriodicMethods[1]) {
    throw InputError("gravity.periodic_method = \"" + p.periodic_method +
                     "\" is not known: use \"treepm\" or \"ewald\"");
  }
  return OpeningCriteria::select(p.opening, "gravity.opening", [&](auto o) {
    using O = typename decltype(o)::type;
    if (treepm) return std::unique_ptr<GravitySolver>(std::make_unique<TreePmSolver<O>>(p, L));
    return std::unique_ptr<GravitySolver>(std::make_unique<EwaldSolver<O>>(p, L));
  });
}

}  // namespace virial::gravity
