#!/usr/bin/python3
"""Plots a Boss-Bodenheimer run: the sink masses and the separation of the two
most massive sinks against t / t_ff, and (with `virial render`) the column
density of the last snapshot (gas only: `virial render` draws no sink
markers; the accreted gas leaves holes where the sinks are). Prints the final sink
masses, their ratio and the conservation of mass and angular momentum.

usage: plot.py RUN_DIR   (writes RUN_DIR/sinks.png and RUN_DIR/column_density.png)
"""
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import virial  # noqa: E402  (python/virial, docs/analysis.md)

T_FF = 10.77  # sqrt(3 pi / (32 G rho0)) in units of 1e11 s
M_SUN = 1.0   # mass unit


def main(run_dir):
    snaps = virial.list_snapshots(run_dir)
    if not snaps:
        sys.exit("plot.py: no snapshots in " + run_dir)
    times, masses, separations, totals = [], [], [], []
    for p in snaps:
        s = virial.read(p, physical=False)  # code units: 1e16 cm, 1 Msun
        t = s.header.time
        kinds = [k for k in (s.gas, s.dark_matter, s.sinks, s.stars) if k.count]
        m_tot = sum(np.asarray(k.masses).sum() for k in kinds)
        ms = np.array([])
        sep = np.nan
        if s.sinks.count:
            ms = np.asarray(s.sinks.masses)
            x = np.asarray(s.sinks.coordinates)
            order = np.argsort(ms)[::-1]
            if len(ms) >= 2:
                sep = np.linalg.norm(x[order[0]] - x[order[1]]) * 1e16
            ms = ms[order]
        times.append(t / T_FF)
        masses.append(ms)
        separations.append(sep)
        totals.append(m_tot)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 7), sharex=True)
    n_max = max(len(m) for m in masses)
    for k in range(min(n_max, 6)):
        a1.plot(times, [m[k] if len(m) > k else np.nan for m in masses], "o-", ms=3,
                label=f"sink {k + 1}")
    a1.set_ylabel("sink mass [Msun]")
    if n_max:
        a1.legend()
    a2.plot(times, separations, "o-", ms=3)
    a2.set_ylabel("separation of the two most massive sinks [cm]")
    a2.set_xlabel("t / t_ff")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "sinks.png"), dpi=120)
    last = masses[-1]
    print(f"t = {times[-1]:.3f} t_ff: {len(last)} sinks, masses {np.round(last, 4).tolist()} Msun")
    if len(last) >= 2:
        print(f"mass ratio of the two most massive: {last[1] / last[0]:.3f}, "
              f"separation {separations[-1]:.3e} cm")
    print(f"total mass: first {totals[0]:.12f}, last {totals[-1]:.12f} "
          f"(relative change {totals[-1] / totals[0] - 1:.2e})")
    stats = os.path.join(run_dir, "statistics.txt")
    if os.path.exists(stats):
        s = virial.read_statistics(stats)
        print(f"L_z: first {s['L_z'][0]:.6e}, last {s['L_z'][-1]:.6e} "
              f"(relative change {s['L_z'][-1] / s['L_z'][0] - 1:.2e})")
    virial_bin = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build",
                          "virial")
    png = os.path.join(run_dir, "column_density.png")
    if os.path.exists(virial_bin):
        subprocess.run([virial_bin, "render", snaps[-1], "-o", png, "--log", "--width", "1.5",
                        "--center=0,0,0"], check=False)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
