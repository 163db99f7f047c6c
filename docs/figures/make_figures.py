#!/usr/bin/python3
"""Makes the validation figures of docs/validation.md from the outputs the
validation tests leave in build/tests/validation-runs/ (run scripts/test
first).

usage: docs/figures/make_figures.py [VALIDATION_RUNS_DIR]
"""
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "build", "tests",
                                                             "validation-runs")


def sod(dim):
    runs = sorted(glob.glob(os.path.join(RUNS, f"sod_{dim}d_*", "profile.csv")),
                  key=lambda p: int(p.split("_")[-1].split(os.sep)[0]))
    if not runs:
        return
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    for k, path in enumerate(runs):
        d = np.loadtxt(path)
        n = path.split(os.sep)[-2].split("_")[-1]
        order = np.argsort(d[:, 0])
        d = d[order]
        for ax, col, name in zip(axes, (1, 2, 3), ("density", "velocity", "pressure")):
            ax.plot(d[:, 0], d[:, col], ".", ms=1.5 if dim == 3 else 3, alpha=0.6,
                    label=f"virial N = {n}", color=f"C{k}")
            if k == len(runs) - 1:
                ax.plot(d[:, 0], d[:, col + 3], "k-", lw=1, label="exact")
            ax.set_xlabel("x")
            ax.set_title(name)
    axes[0].legend(markerscale=5)
    fig.suptitle(f"Sod shock tube, {dim}D, t = 0.2 (gamma = 1.4)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, f"sod_{dim}d.png"), dpi=100)


def sedov():
    paths = sorted(glob.glob(os.path.join(RUNS, "sedov", "profile_*.csv")))
    if not paths:
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    for k, path in enumerate(paths):
        d = np.loadtxt(path)
        t = 0.05 * (k + 1)
        r_s = 1.15167 * (t * t) ** 0.2
        ax.plot(d[:, 0], d[:, 1], "o-", ms=3, label=f"t = {t:.2f}", color=f"C{k}")
        ax.axvline(r_s, color=f"C{k}", ls="--", lw=1)
    ax.axhline(4, color="grey", ls=":", label="strong-shock limit")
    ax.set_xlabel("r")
    ax.set_ylabel("mean density")
    ax.set_title("Sedov blast, 3D, N = 32^3 (dashed: similarity radius)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "sedov.png"), dpi=100)


if __name__ == "__main__":
    sod(1)
    sod(3)
    sedov()
    print("figures in", HERE)
