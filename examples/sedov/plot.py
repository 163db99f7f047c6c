#!/usr/bin/python3
"""Plots a Sedov-Taylor run: the radially binned density at each snapshot
against the similarity solution (Sedov 1959; in the parametric form of Kamm &
Timmes 2007, spherical, uniform ambient density), and prints the shock radius
against R_s = xi_0 (E t^2 / rho)^(1/5), xi_0 = 1.15167 for gamma = 5/3, the
peak density and the L1 error of the binned density profile for r < 1.5 R_s
(inside the box's inscribed sphere). The shock radius is measured as in tests/validation/sedov.cpp: where the
outer flank of the binned density falls halfway between its peak and the
ambient density.

usage: plot.py RUN_DIR        (writes RUN_DIR/profiles.png)
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import virial  # noqa: E402  (python/virial, docs/analysis.md)

XI_0 = 1.15167  # gamma = 5/3, spherical, uniform density


def similarity_density(gamma, n=4000):
    """(lambda = r / R_s, rho / rho_0) of the spherical Sedov solution in a
    uniform medium (Kamm & Timmes 2007, the standard case, j = 3, w = 0)."""
    j, w, g = 3.0, 0.0, gamma
    a = (j + 2 - w) * (g + 1) / 4
    b = (g + 1) / (g - 1)
    c = (j + 2 - w) * g / 2
    d = (j + 2 - w) * (g + 1) / ((j + 2 - w) * (g + 1) - 2 * (2 + j * (g - 1)))
    e = (2 + j * (g - 1)) / 2
    alpha0 = 2 / (j + 2 - w)
    alpha2 = -(g - 1) / (2 * (g - 1) + j - g * w)
    alpha1 = ((j + 2 - w) * g / (2 + j * (g - 1))
              * (2 * (j * (2 - g) - w) / (g * (j + 2 - w) ** 2) - alpha2))
    alpha3 = (j - w) / (2 * (g - 1) + j - g * w)
    alpha4 = (j + 2 - w) * (j - w) / (j * (2 - g) - w) * alpha1
    alpha5 = (w * (1 + g) - 2 * j) / (j * (2 - g) - w)
    v0, v2 = 2 / ((j + 2 - w) * g), 4 / ((j + 2 - w) * (g + 1))
    # V from just above V0 (the centre) to V2 (the shock), denser near V0.
    s = np.linspace(0, 1, n)[1:]
    V = v0 + (v2 - v0) * s**4
    x1, x2, x3, x4 = a * V, b * (c * V - 1), d * (1 - e * V), b * (1 - c * V / g)
    lam = x1**-alpha0 * x2**-alpha2 * x3**-alpha1
    G = x1 ** (alpha0 * w) * x2 ** (alpha3 + alpha2 * w) * x3 ** (alpha4 + alpha1 * w) * x4**alpha5
    return np.concatenate([[0.0], lam]), b * np.concatenate([[0.0], G])


def binned_density(pos, rho, box, nbins=50):
    """Mean density in nbins radial shells about the box centre out to box / 2."""
    r = np.linalg.norm(pos - 0.5 * box, axis=1)
    r_max = 0.5 * box.min()
    b = (r / r_max * nbins).astype(int)
    sel = b < nbins
    sums = np.bincount(b[sel], weights=rho[sel], minlength=nbins)
    counts = np.bincount(b[sel], minlength=nbins)
    centres = (np.arange(nbins) + 0.5) * r_max / nbins
    return centres, np.where(counts > 0, sums / np.maximum(counts, 1), 0.0)


def shock_radius(centres, prof, rho0):
    """Where the outer flank falls to halfway between the peak and rho0."""
    peak = int(np.argmax(prof))
    half = 0.5 * (prof[peak] + rho0)
    for k in range(peak, len(prof) - 1):
        if prof[k + 1] < half:
            return centres[k] + (centres[k + 1] - centres[k]) * (prof[k] - half) / (prof[k] - prof[k + 1])
    return centres[-1]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    stats = virial.read_statistics(os.path.join(run, "statistics.txt"))
    e0 = stats["E_tot"][0]
    de = float(np.max(np.abs(stats["E_tot"] / e0 - 1)))
    snaps = virial.list_snapshots(run)
    fig, ax = plt.subplots(figsize=(7, 5))
    print(f"Sedov blast, E = {e0:.4f}; max |E_tot - E_tot(0)| / E_tot(0) over the run: {de:.2e}")
    for k, snap in enumerate(snaps):
        s = virial.read(snap, physical=False)  # code units, as the run's parameters
        t = s.header.time
        box = np.broadcast_to(np.asarray(s.header.box_size, dtype=float), (3,))
        pos, rho, m = (np.asarray(q) for q in (s.gas.coordinates, s.gas.densities, s.gas.masses))
        gamma = float(s.parameters.get("hydro:gamma", 5.0 / 3.0))
        if t <= 0:
            continue
        rho0 = m.sum() / np.prod(box)
        centres, prof = binned_density(pos, rho, box)
        r_exact = XI_0 * (e0 * t * t / rho0) ** 0.2
        r_meas = shock_radius(centres, prof, rho0)
        lam, rho_sim = similarity_density(gamma)
        exact = rho0 * np.interp(centres / r_exact, lam, rho_sim, right=1.0)
        inside = centres < 1.5 * r_exact
        l1 = float(np.mean(np.abs(prof[inside] - exact[inside])))
        print(f"  t = {t:.3f}: shock radius {r_meas:.4f} against R_s = {r_exact:.4f} "
              f"({100 * (r_meas / r_exact - 1):+.1f} %), peak density {prof.max():.2f} rho_0 "
              f"(similarity: {rho_sim.max():.0f}), L1(rho) for r < 1.5 R_s = {l1:.3f} rho_0")
        colour = f"C{k % 10}"
        ax.plot(centres, prof / rho0, "o", ms=3, color=colour, label=f"virial, t = {t:.3f}")
        rr = np.linspace(0, min(1.5 * r_exact, 0.5 * box.min()), 600)
        ax.plot(rr, np.interp(rr / r_exact, lam, rho_sim, right=1.0), "-", color=colour, lw=1)
        ax.axvline(r_meas, color=colour, ls=":", lw=1)
    ax.plot([], [], "k-", lw=1, label="similarity solution")
    ax.set_xlabel("r")
    ax.set_ylabel("rho / rho_0")
    ax.set_title(f"Sedov-Taylor, N = {len(m)}, gamma = {gamma:.3f}")
    ax.legend()
    fig.tight_layout()
    out = os.path.join(run, "profiles.png")
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
