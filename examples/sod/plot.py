#!/usr/bin/python3
"""Plots a Sod run at its last snapshot against the exact Riemann solution
(Toro 2009, ch. 4) and prints the L1 errors of density, velocity and
pressure on the standard domain [0, 1] (tube x - 0.5), volume-weighted as in
tests/validation/sod.cpp: sum (m/rho) |q - q_exact| / sum (m/rho).

usage: plot.py RUN_DIR        (writes RUN_DIR/profiles.png)
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import virial  # noqa: E402  (python/virial, docs/analysis.md)


class ExactRiemann:
    """Exact ideal-gas Riemann solution (Toro 2009: pressure function
    eqs. 4.6-4.7, Newton iteration for p*, sampling sec. 4.5)."""

    def __init__(self, left, right, gamma):
        self.L, self.R, self.g = left, right, gamma
        self.cL = math.sqrt(gamma * left[2] / left[0])
        self.cR = math.sqrt(gamma * right[2] / right[0])
        p = max(1e-12, 0.5 * (left[2] + right[2]))
        for _ in range(100):
            fL, dL = self._f(p, left, self.cL)
            fR, dR = self._f(p, right, self.cR)
            new = max(1e-14, p - (fL + fR + right[1] - left[1]) / (dL + dR))
            done = abs(new - p) < 1e-14 * (new + p)
            p = new
            if done:
                break
        fL, _ = self._f(p, left, self.cL)
        fR, _ = self._f(p, right, self.cR)
        self.p_star = p
        self.u_star = 0.5 * (left[1] + right[1]) + 0.5 * (fR - fL)

    def _f(self, p, K, c):
        g, (rho, _, pk) = self.g, K
        if p > pk:
            A, B = 2 / ((g + 1) * rho), (g - 1) / (g + 1) * pk
            q = math.sqrt(A / (p + B))
            return (p - pk) * q, q * (1 - 0.5 * (p - pk) / (B + p))
        return (2 * c / (g - 1) * ((p / pk) ** ((g - 1) / (2 * g)) - 1),
                1 / (rho * c) * (p / pk) ** (-(g + 1) / (2 * g)))

    def sample(self, xi):
        """(rho, u, p) at similarity coordinate xi = (x - x0) / t."""
        g, ps, us = self.g, self.p_star, self.u_star
        if xi <= us:
            (rho, u, p), c, sign = self.L, self.cL, 1
        else:
            (rho, u, p), c, sign = self.R, self.cR, -1
        # Mirror the right side onto the left-side formulas (x -> -x, u -> -u).
        x, u_k, u_s = sign * xi, sign * u, sign * us
        if ps > p:  # shock
            pr = ps / p
            s = u_k - c * math.sqrt((g + 1) / (2 * g) * pr + (g - 1) / (2 * g))
            if x <= s:
                return rho, u, p
            return rho * (pr + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * pr + 1), us, ps
        head = u_k - c
        tail = u_s - c * (ps / p) ** ((g - 1) / (2 * g))
        if x <= head:
            return rho, u, p
        if x >= tail:
            return rho * (ps / p) ** (1 / g), us, ps
        f = 2 / (g + 1) + (g - 1) / ((g + 1) * c) * (u_k - x)
        return (rho * f ** (2 / (g - 1)), sign * 2 / (g + 1) * (c + (g - 1) / 2 * u_k + x),
                p * f ** (2 * g / (g - 1)))


def last_snapshot(run_dir):
    snaps = virial.list_snapshots(run_dir)
    if not snaps:
        sys.exit(f"plot.py: no snapshot_* in {run_dir}")
    return snaps[-1]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    snap = last_snapshot(run)
    s = virial.read(snap, physical=False)  # code units, as the run's parameters
    t, dim, g = s.header.time, s.header.dimension, s.gas
    x = np.asarray(g.coordinates[:, 0]) - 0.5
    v = np.asarray(g.velocities[:, 0])
    rho, P, m = np.asarray(g.densities), np.asarray(g.pressures), np.asarray(g.masses)
    gamma = float(s.parameters.get("hydro:gamma", 1.4))
    if t <= 0:
        sys.exit(f"plot.py: {snap} is at t = 0; the run has not advanced")
    exact = ExactRiemann((1.0, 0.0, 1.0), (0.125, 0.0, 0.1), gamma)
    inside = (x >= 0) & (x <= 1)
    q = np.array([exact.sample((xi - 0.5) / t) for xi in x[inside]])
    w = m[inside] / rho[inside]
    l1 = {name: float(np.sum(w * np.abs(val[inside] - q[:, k])) / np.sum(w))
          for k, (name, val) in enumerate((("rho", rho), ("v", v), ("P", P)))}

    xs = np.linspace(0, 1, 2001)
    qs = np.array([exact.sample((xi - 0.5) / t) for xi in xs])
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    alpha = min(1.0, 3000 / len(x))  # a 3D tube has many particles at each x
    for a, (label, val), k in zip(axes, (("density", rho), ("velocity v_x", v), ("pressure", P)),
                                  range(3)):
        a.plot(x[inside], val[inside], ".", ms=2, alpha=alpha, color="C0", label="virial")
        a.plot(xs, qs[:, k], "k-", lw=1, label="exact")
        a.set_xlabel("x - 0.5")
        a.set_ylabel(label)
        a.set_xlim(0, 1)
    axes[0].legend(markerscale=8)
    fig.suptitle(f"Sod, {dim}D, N = {len(x)}, t = {t:.3f}: L1 rho = {l1['rho']:.4f}, "
                 f"v = {l1['v']:.4f}, P = {l1['P']:.4f}")
    fig.tight_layout()
    out = os.path.join(run, "profiles.png")
    fig.savefig(out, dpi=110)
    print(f"Sod at t = {t:.3f} ({dim}D, N = {len(x)}) against the exact Riemann solution "
          f"(P* = {exact.p_star:.5f}, u* = {exact.u_star:.5f}), 0 < x - 0.5 < 1:")
    print(f"  L1(rho) = {l1['rho']:.4f}, L1(v) = {l1['v']:.4f}, L1(P) = {l1['P']:.4f}")


if __name__ == "__main__":
    main()
