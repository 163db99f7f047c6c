#!/usr/bin/python3
"""Plots an Evrard run: energies against time with the reference values, and
radial profiles at t = 0.778 against the 1D PPM solution. Prints the L1
errors and the maximum energy error.

usage: plot.py RUN_DIR        (writes RUN_DIR/energies.png, RUN_DIR/profiles.png and,
                               with `virial render`, RUN_DIR/column_density.png)
"""
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import evrard_reference as ref  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import virial  # noqa: E402  (python/virial, docs/analysis.md)


def snapshot_at(run_dir, t):
    best, best_dt = None, np.inf
    for p in virial.list_snapshots(run_dir):
        dt = abs(virial.read(p).header.time - t)
        if dt < best_dt:
            best, best_dt = p, dt
    return best


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    stats = virial.read_statistics(os.path.join(run, "statistics.txt"))
    t = stats["time"]
    e0 = stats["E_tot"][0]
    max_err = float(np.max(np.abs(stats["E_tot"] - e0) / abs(e0)))
    ppm = ref.load_ppm()
    ppm_e = ref.ppm_energies(ppm)

    fig, ax = plt.subplots(figsize=(7, 5))
    for key, colour in (("E_kin", "C0"), ("E_int", "C1"), ("E_pot", "C2"), ("E_tot", "k")):
        ax.plot(t, stats[key], color=colour, label=key)
    e_ref_tot = ppm_e["E_kin"] + ppm_e["E_int"] + ppm_e["E_pot"]
    for key, colour, val in (("E_kin", "C0", ppm_e["E_kin"]), ("E_int", "C1", ppm_e["E_int"]),
                             ("E_pot", "C2", ppm_e["E_pot"]), ("E_tot", "k", e_ref_tot)):
        ax.plot([ref.T_REF], [val], "o", mfc="none", color=colour)
    ax.plot([0, 0, 0], [ref.E_POT0, ref.E_INT0, ref.E_POT0 + ref.E_INT0], "x", color="grey")
    ax.plot([], [], "o", mfc="none", color="grey", label="1D PPM at t = 0.778")
    ax.set_xlabel("t [G = M = R = 1]")
    ax.set_ylabel("energy")
    n_gas = virial.read(snapshot_at(run, 0.0)).gas.count
    ax.set_title(f"Evrard collapse, N = {n_gas}, max |dE/E| = {max_err:.2e}")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(run, "energies.png"), dpi=110)

    snap = snapshot_at(run, ref.T_REF)
    s = virial.read(snap, physical=False)  # code units: G = M = R = 1
    time, g = s.header.time, s.gas
    pos, vel = np.asarray(g.coordinates), np.asarray(g.velocities)
    rho, A, m = np.asarray(g.densities), np.asarray(g.entropies), np.asarray(g.masses)
    com = np.average(pos, axis=0, weights=m)
    bins = np.logspace(-2.3, 0.3, 40)
    centres, prof = ref.radial_profiles(pos - com, vel, rho, A, m, bins)
    l1 = ref.l1_errors(centres, prof, ppm)

    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    axes[0].plot(ppm["r"], np.log10(ppm["rho"]), "k-", label="1D PPM")
    axes[0].plot(centres, prof["logrho"], "o", ms=3, label="virial")
    axes[0].set_ylabel("log10 density")
    axes[1].plot(ppm["r"], ppm["v"], "k-")
    axes[1].plot(centres, prof["vr"], "o", ms=3)
    axes[1].set_ylabel("radial velocity")
    axes[2].plot(ppm["r"], ppm["A"], "k-")
    axes[2].plot(centres, prof["A"], "o", ms=3)
    axes[2].set_ylabel("entropy A = P / rho^gamma")
    axes[2].set_yscale("log")
    finite = prof["A"][np.isfinite(prof["A"])]
    if finite.size:
        axes[2].set_ylim(0.3 * finite.min(), 3 * finite.max())
    for a in axes:
        a.set_xscale("log")
        a.set_xlim(5e-3, 2)
        a.set_xlabel("r")
    axes[0].legend()
    fig.suptitle(f"t = {time:.3f} (reference t = 0.778): L1 log rho = {l1['logrho']:.3f}, "
                 f"L1 v_r = {l1['vr']:.3f}  (0.05 < r < 0.8)")
    fig.tight_layout()
    fig.savefig(os.path.join(run, "profiles.png"), dpi=110)

    # Column density at the reference time, drawn by `virial render` (VIRIAL: the binary).
    virial_bin = os.environ.get("VIRIAL",
                                os.path.join(os.path.dirname(__file__), "../../build/virial"))
    subprocess.run([virial_bin, "render", snap, "-o", os.path.join(run, "column_density.png"),
                    "--log", "--center=0,0,0", "--width", "2.4", "--pixels", "600"], check=True)

    print(f"max |E_tot - E_tot(0)| / |E_tot(0)| over the run: {max_err:.3e}")
    print(f"profiles at t = {time:.3f}: L1(log10 rho) = {l1['logrho']:.4f}, "
          f"L1(v_r) = {l1['vr']:.4f} for 0.05 < r < 0.8")
    i_kin = int(np.argmax(stats["E_kin"]))
    i_pot = int(np.argmin(stats["E_pot"]))
    print(f"peak E_kin at t = {t[i_kin]:.3f}, minimum E_pot at t = {t[i_pot]:.3f}")


if __name__ == "__main__":
    main()
