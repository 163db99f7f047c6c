#pragma once
//! The change of a gas element's specific energy under a rate du/dt = f(u)
//! at fixed density over one step (docs/physics.md §27.3): sub-steps of the
//! embedded Dormand & Prince (1980) 5(4) Runge-Kutta pair, each accepted
//! when its error estimate is below `tolerance` times u, so that a step of
//! many cooling times follows the temperature path; with a floor u_floor
//! below which no cooling goes. A step that would need more than
//! `max_substeps` sub-steps (stiff gas held at its equilibrium) finishes
//! with one backward-Euler solve, stable at any length, whose error there is
//! that of the equilibrium itself. Steps short against the cooling time
//! (most gas) take one Heun step instead.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

namespace virial::cooling {

//! The relative error per sub-step of integrate_energy in runs (docs/physics.md §27.3).
inline constexpr double kEnergyTolerance = 1e-7;
//! Steps below this fraction of the cooling time u / |du/dt| try one Heun
//! step, accepted when the rate changes by less than this fraction over it
//! and the step is within kHeunTolerance u of the Euler step.
inline constexpr double kHeunFraction = 0.01;
inline constexpr double kHeunTolerance = 1e-5;
//! Sub-steps before the backward-Euler finish.
inline constexpr int kMaxSubsteps = 2000;

//! A floor known exactly (the Floor of integrate_energy: `raise` lifts u to
//! it, `holds` says u is at or below it, `value` is the floor itself).
struct FixedFloor {
  double energy;
  double raise(double u) const { return std::max(u, energy); }
  bool holds(double u) const { return u <= energy; }
  double value() const { return energy; }
};

//! A floor below a known upper bound whose value costs a solve (an
//! ionisation equilibrium at the floor temperature): computed on the first
//! question about an energy at or below the bound, so that gas well above
//! the floor never pays for it. The answers are FixedFloor's.
template <class Solve>
class BoundedFloor {
 public:
  BoundedFloor(double upper_bound, Solve solve) : bound_(upper_bound), solve_(std::move(solve)) {}
  double raise(double u) const { return u > bound_ ? u : std::max(u, value()); }
  bool holds(double u) const { return u > bound_ ? false : u <= value(); }
  double value() const {
    if (!known_) energy_ = solve_(), known_ = true;
    return energy_;
  }

 private:
  double bound_;
  Solve solve_;
  mutable double energy_ = 0;
  mutable bool known_ = false;
};

struct EnergyStep {
  double u = 0;           //!< the energy at the end of the step
  int substeps = 0;       //!< accepted Runge-Kutta sub-steps
  bool implicit = false;  //!< the remainder was one backward-Euler solve
};

//! u' = u + dt f(u') for u' >= u_floor, by bisection in ln u' (f continuous).
template <class Rate>
double backward_euler(Rate&& f, double u, double dt, double u_floor) {
  auto g = [&](double x) { return x - u - dt * f(x); };
  if (g(u_floor) >= 0) return u_floor;
  double lo = u_floor, hi = std::max(u, u_floor);
  for (int k = 0; k < 200 && g(hi) < 0; ++k) hi *= 2;
  for (int k = 0; k < 100 && hi - lo > 1e-15 * hi; ++k) {
    const double mid = std::sqrt(lo * hi);
    (g(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

//! u after time dt >= 0 of du/dt = f(t, u) (t from the step's start; or
//! f(u)), starting at u0 >= floor > 0 (a FixedFloor, a BoundedFloor).
template <class Rate, class Floor>
EnergyStep integrate_energy_above(Rate&& f, double u0, double dt, const Floor& floor,
                                  double tolerance = kEnergyTolerance,
                                  int max_substeps = kMaxSubsteps) {
  // The rate seen by the stages: u never below the floor.
  auto rate = [&](double t, double u) {
    if constexpr (std::is_invocable_v<Rate&, double, double>)
      return f(t, floor.raise(u));
    else
      return f(floor.raise(u));
  };
  EnergyStep r{floor.raise(u0), 0, false};
  double left = dt;
  double k1 = rate(0.0, r.u);
  if (k1 <= 0 && floor.holds(r.u)) return r;  // held at the floor: one evaluation
  // A step of at most 1 % of the cooling time: one Heun step (two
  // evaluations) when the rate changes by at most 1 % over it and the step
  // differs from the Euler step by at most 1e-5 u (its own error, about dt
  // |du/dt| (dt / tau)^2 / 12 for a rate varying on the time tau, is then
  // below ~1e-7 u; gas relaxing to its equilibrium fast, tau << dt, fails
  // the first test); else the sub-steps below.
  if (std::abs(k1) * dt <= kHeunFraction * r.u) {
    const double k2 = rate(dt, r.u + dt * k1);
    if (std::abs(k2 - k1) <= kHeunFraction * std::abs(k1) &&
        0.5 * dt * std::abs(k2 - k1) <= kHeunTolerance * r.u) {
      r.u = floor.raise(r.u + 0.5 * dt * (k1 + k2));
      r.substeps = 1;
      return r;
    }
  }
  // The first sub-step: a tenth of the e-folding time of the initial rate.
  double h = std::abs(k1) > 0 ? std::min(dt, 0.1 * r.u / std::abs(k1)) : dt;
  while (left > 0) {
    if (r.substeps >= max_substeps) {
      const double t1 = dt;
      r.u = backward_euler([&](double u) { return rate(t1, u); }, r.u, left, floor.value());
      r.implicit = true;
      return r;
    }
    h = std::min(h, left);
    // Dormand & Prince (1980) RK5(4), first same as last.
    const double u = r.u, t = dt - left;
    const double k2 = rate(t + h / 5, u + h * (k1 / 5));
    const double k3 = rate(t + 0.3 * h, u + h * (3.0 / 40 * k1 + 9.0 / 40 * k2));
    const double k4 = rate(t + 0.8 * h, u + h * (44.0 / 45 * k1 - 56.0 / 15 * k2 + 32.0 / 9 * k3));
    const double k5 = rate(t + 8.0 / 9 * h, u + h * (19372.0 / 6561 * k1 - 25360.0 / 2187 * k2 +
                                                     64448.0 / 6561 * k3 - 212.0 / 729 * k4));
    const double k6 =
        rate(t + h, u + h * (9017.0 / 3168 * k1 - 355.0 / 33 * k2 + 46732.0 / 5247 * k3 +
                             49.0 / 176 * k4 - 5103.0 / 18656 * k5));
    const double u_new =
        floor.raise(u + h * (35.0 / 384 * k1 + 500.0 / 1113 * k3 + 125.0 / 192 * k4 -
                             2187.0 / 6784 * k5 + 11.0 / 84 * k6));
    const double k7 = rate(t + h, u_new);
    const double err = std::abs(h * (71.0 / 57600 * k1 - 71.0 / 16695 * k3 + 71.0 / 1920 * k4 -
                                     17253.0 / 339200 * k5 + 22.0 / 525 * k6 - 1.0 / 40 * k7));
    const double scale = tolerance * std::max(u, u_new);
    if (err <= scale || h <= 1e-12 * dt) {
      r.u = u_new;
      left = h >= left ? 0.0 : left - h;
      ++r.substeps;
      k1 = k7;
      // At the floor with the gas still cooling: it stays there.
      if (k7 <= 0 && floor.holds(u_new)) return r;
    }
    const double grow = err > 0 ? 0.9 * std::pow(scale / err, 0.2) : 5.0;
    h *= std::clamp(grow, 0.2, 5.0);
  }
  return r;
}

//! integrate_energy_above with the floor u_floor.
template <class Rate>
EnergyStep integrate_energy(Rate&& f, double u0, double dt, double u_floor,
                            double tolerance = kEnergyTolerance, int max_substeps = kMaxSubsteps) {
  return integrate_energy_above(std::forward<Rate>(f), u0, dt, FixedFloor{u_floor}, tolerance,
                                max_substeps);
}

}  // namespace virial::cooling
