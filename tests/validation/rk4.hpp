#pragma once
//! The classical fourth-order Runge-Kutta integration that validation
//! problems take as their independent reference solution of an ODE.

namespace virial::validation {

//! y(t) of dy/dt = f(y) from y0, in `steps` equal steps.
template <class F>
double rk4(F&& f, double y0, double t, int steps) {
  double y = y0;
  const double h = t / steps;
  for (int k = 0; k < steps; ++k) {
    const double k1 = f(y), k2 = f(y + 0.5 * h * k1);
    const double k3 = f(y + 0.5 * h * k2), k4 = f(y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return y;
}

}  // namespace virial::validation
