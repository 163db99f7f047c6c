#pragma once
//! Exact solution of the Riemann problem for an ideal gas (Toro 2009,
//! "Riemann Solvers and Numerical Methods for Fluid Dynamics", ch. 4:
//! pressure function eqs. 4.6-4.7, Newton iteration for p*, sampling 4.4).
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace virial::validation {

struct GasState {
  double rho, u, p;
};

class ExactRiemann {
 public:
  ExactRiemann(GasState left, GasState right, double gamma) : L_(left), R_(right), g_(gamma) {
    cL_ = std::sqrt(g_ * L_.p / L_.rho);
    cR_ = std::sqrt(g_ * R_.p / R_.rho);
    solve_star();
  }
  double p_star() const { return p_star_; }
  double u_star() const { return u_star_; }

  //! The state at similarity coordinate xi = (x - x0) / t.
  GasState sample(double xi) const {
    const double g = g_;
    if (xi <= u_star_) {     // left of the contact
      if (p_star_ > L_.p) {  // left shock
        const double pr = p_star_ / L_.p;
        const double s = L_.u - cL_ * std::sqrt((g + 1) / (2 * g) * pr + (g - 1) / (2 * g));
        if (xi <= s) return L_;
        return {L_.rho * (pr + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * pr + 1), u_star_, p_star_};
      }
      const double head = L_.u - cL_;
      const double c_star = cL_ * std::pow(p_star_ / L_.p, (g - 1) / (2 * g));
      const double tail = u_star_ - c_star;
      if (xi <= head) return L_;
      if (xi >= tail) return {L_.rho * std::pow(p_star_ / L_.p, 1 / g), u_star_, p_star_};
      const double f = 2 / (g + 1) + (g - 1) / ((g + 1) * cL_) * (L_.u - xi);
      return {L_.rho * std::pow(f, 2 / (g - 1)), 2 / (g + 1) * (cL_ + (g - 1) / 2 * L_.u + xi),
              L_.p * std::pow(f, 2 * g / (g - 1))};
    }
    if (p_star_ > R_.p) {  // right shock
      const double pr = p_star_ / R_.p;
      const double s = R_.u + cR_ * std::sqrt((g + 1) / (2 * g) * pr + (g - 1) / (2 * g));
      if (xi >= s) return R_;
      return {R_.rho * (pr + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * pr + 1), u_star_, p_star_};
    }
    const double head = R_.u + cR_;
    const double c_star = cR_ * std::pow(p_star_ / R_.p, (g - 1) / (2 * g));
    const double tail = u_star_ + c_star;
    if (xi >= head) return R_;
    if (xi <= tail) return {R_.rho * std::pow(p_star_ / R_.p, 1 / g), u_star_, p_star_};
    const double f = 2 / (g + 1) - (g - 1) / ((g + 1) * cR_) * (R_.u - xi);
    return {R_.rho * std::pow(f, 2 / (g - 1)), 2 / (g + 1) * (-cR_ + (g - 1) / 2 * R_.u + xi),
            R_.p * std::pow(f, 2 * g / (g - 1))};
  }

 private:
  //! Toro eq. 4.6/4.7: f_K(p) and its derivative.
  void pressure_function(double p, const GasState& K, double c, double& f, double& df) const {
    const double g = g_;
    if (p > K.p) {
      const double A = 2 / ((g + 1) * K.rho), B = (g - 1) / (g + 1) * K.p;
      const double q = std::sqrt(A / (p + B));
      f = (p - K.p) * q;
      df = q * (1 - 0.5 * (p - K.p) / (B + p));
    } else {
      f = 2 * c / (g - 1) * (std::pow(p / K.p, (g - 1) / (2 * g)) - 1);
      df = 1 / (K.rho * c) * std::pow(p / K.p, -(g + 1) / (2 * g));
    }
  }
  void solve_star() {
    double p = std::max(1e-12, 0.5 * (L_.p + R_.p));
    for (int it = 0; it < 100; ++it) {
      double fL, dL, fR, dR;
      pressure_function(p, L_, cL_, fL, dL);
      pressure_function(p, R_, cR_, fR, dR);
      const double next = std::max(1e-14, p - (fL + fR + R_.u - L_.u) / (dL + dR));
      if (std::abs(next - p) < 1e-14 * (next + p)) {
        p = next;
        break;
      }
      p = next;
    }
    double fL, dL, fR, dR;
    pressure_function(p, L_, cL_, fL, dL);
    pressure_function(p, R_, cR_, fR, dR);
    p_star_ = p;
    u_star_ = 0.5 * (L_.u + R_.u) + 0.5 * (fR - fL);
  }

  GasState L_, R_;
  double g_, cL_, cR_, p_star_ = 0, u_star_ = 0;
};

}  // namespace virial::validation
