#!/usr/bin/python3
"""The Brio & Wu (1988) MHD shock tube in 1D (1.5D MHD: v_y and B_y off the
line) and 3D against a high-resolution grid solution (docs/validation.md
"Brio-Wu shock tube").

The reference is tests/support/mhd_reference.py (second-order HLL finite
volumes, 4000 cells on [0, 1]), checked first: on Sod's tube against the
exact Riemann solution, and on Brio-Wu at t = 0.1 against what is exact
there (the heads of the fast rarefactions move at the undisturbed states'
fast speeds; the contact and the slow shock satisfy the Rankine-Hugoniot
conditions at the speeds their positions give) and against the published
solution of Brio & Wu (1988, J. Comput. Phys. 75, 400) as tabulated from
Ryu & Jones (1995, ApJ 442, 228) in SPLASH's exact MHD shock solutions
(Price 2007, PASA 24, 159): left to right a fast rarefaction, the slow
compound wave at x = 0.47, the contact at 0.56, the slow shock at 0.647 and
a fast rarefaction, with the states either side of the contact.

Then `virial ic brio-wu --dim 1 --n 4500` (lattices of spacing 1/4000 and
8/4000) and `virial ic brio-wu` (3D, N = 25 137 on lattices, tube width
0.123 so that the light gas keeps its 110 quintic neighbours within half
the box) are run with [mhd] and the default hydro (quintic, Cullen-Dehnen,
conduction), gamma = 2, gravity off, to t = 0.1. The particles are binned
in x over the tube's [0.5, 1.5] (the reference's [0, 1] shifted by 0.5:
the main interface x = 1; the waves of the wrapped interface x = 0 = 2
reach neither end of the window before t = 0.136), 40 bins of width 0.025
(volume-weighted means, weights m / rho; the light lattice's spacing is
0.0175), and the L1 errors of rho, v_x, v_y, B_y and P against the
reference's means over the same bins are bounded.

usage: test_brio_wu.py VIRIAL_BINARY SOURCE_DIR [PROFILE.png]
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

from script_support import ENV, check, failures

VIRIAL, SRC = sys.argv[1], sys.argv[2]
FIGURE = sys.argv[3] if len(sys.argv) > 3 else None
sys.path.insert(0, os.path.join(SRC, "tests", "support"))
import mhd_reference as ref  # noqa: E402

T_END = 0.1

# The reference solver on Sod's tube (gamma = 1.4, t = 0.2, 1000 cells):
# measured L1 rho / v / P = 7.1e-4 / 1.2e-3 / 3.9e-4 (first order at the
# shock and the contact: 3.8e-4 / 4.5e-4 / 1.7e-4 at 2000 cells); bounds 2e-3.
start = time.time()
sod = ref.sod_l1(1000)
check(max(sod) < 2e-3, "the reference solver on Sod's tube, 1000 cells: L1 rho / v / P = "
      "%.1e / %.1e / %.1e of the exact solution" % sod)

xr, wr = ref.brio_wu(T_END, n=4000)
f = ref.brio_wu_features(xr, wr)
fast_l, fast_r = ref.fast_head_speeds()
# Heads of the fast rarefactions at 0.5 - 0.1 c_f,L = 0.3208 and 0.5 + 0.1
# c_f,R = 0.8684: measured 0.3209 and 0.8721 (first cells 0.1 % off the
# initial density; the right head's foot spreads over a few cells); bound 0.005.
check(abs(f["fast_left_head"] - (0.5 - T_END * fast_l)) < 0.005
      and abs(f["fast_right_head"] - (0.5 + T_END * fast_r)) < 0.005,
      "reference: fast rarefaction heads at %.4f and %.4f (exact %.4f and %.4f)"
      % (f["fast_left_head"], f["fast_right_head"], 0.5 - T_END * fast_l, 0.5 + T_END * fast_r))
# Positions: measured 0.4700 / 0.5600 / 0.6430 (4000 cells; 0.4695 / 0.5600 /
# 0.6435 at 2000) where the published solution has the compound wave at
# 0.47, the contact at 0.56 and the slow shock at 0.647 (positions read off
# figures); bound 0.01 (4 % of the distances the waves travel).
check(abs(f["compound"] - 0.47) < 0.01 and abs(f["contact"] - 0.56) < 0.01
      and abs(f["slow_shock"] - 0.64) < 0.01,
      "reference: compound wave at %.4f, contact at %.4f, slow shock at %.4f"
      % (f["compound"], f["contact"], f["slow_shock"]))
# States either side of the contact against Ryu & Jones's (rho, v_x, v_y, P,
# B_y) = (0.6962 | 0.2352, 0.600, -1.584, 0.516, -1.9 / sqrt(4 pi)): measured
# (0.6997 | 0.2352, 0.5968, -1.5799, 0.5171, -0.5322) on the left, at most
# 0.71 % off (B_y); bound 1.5 % (B_x = 0.6 in place of 0.75 puts B_y 2.8 %,
# v_x 2.2 % and P 2.1 % off).
PUBLISHED = {"left_of_contact": (0.6962, 0.600, -1.584, 0.516, -1.9 / np.sqrt(4 * np.pi)),
             "right_of_contact": (0.2352, 0.600, -1.584, 0.516, -1.9 / np.sqrt(4 * np.pi))}
for side, published in PUBLISHED.items():
    mine = f[side][[ref.RHO, ref.VX, ref.VY, ref.P, ref.BY]]
    worst = float(np.max(np.abs(mine / np.array(published) - 1)))
    check(worst < 0.015, "reference: %s (rho, v_x, v_y, P, B_y) = %s, published %s: %.2f %% off"
          % (side, np.round(mine, 4), np.round(published, 4), 100 * worst))
# Jumps: measured Rankine-Hugoniot residuals 2.1e-3 (slow shock, speed 1.430
# from its position) and 3.4e-3 (contact, speed 0.598: v_x of its right
# plateau; rho falls from 0.70 to 0.235 while v, B_y and P stay 0.598, -0.53,
# 0.515); a state or speed wrong by 1 % gives 1e-2; bound 1e-2.
slow_res = ref.jump_residual(f["right_of_contact"], f["right_of_slow"],
                             (f["slow_shock"] - 0.5) / T_END)
contact_res = ref.jump_residual(f["left_of_contact"], f["right_of_contact"],
                                f["right_of_contact"][ref.VX])
check(slow_res < 1e-2 and contact_res < 1e-2,
      "reference: Rankine-Hugoniot residuals %.1e (slow shock), %.1e (contact)"
      % (slow_res, contact_res))
print("reference solutions: %.1f s" % (time.time() - start), flush=True)

work = tempfile.mkdtemp(prefix="virial-brio-wu-")
grid = {"rho": wr[ref.RHO], "v_x": wr[ref.VX], "v_y": wr[ref.VY], "B_y": wr[ref.BY],
        "P": wr[ref.P]}
N_BINS = 40
edges = np.linspace(0.0, 1.0, N_BINS + 1)


def run_tube(dim, ic_args):
    """The tube of `virial ic brio-wu IC_ARGS` run to T_END; returns the L1
    errors of the bins and the particles' x - 0.5 and fields."""
    ics = os.path.join(work, f"ics{dim}.h5")
    r = subprocess.run([VIRIAL, "ic", "brio-wu", *ic_args, "-o", ics],
                       capture_output=True, text=True, env=ENV)
    check(r.returncode == 0, f"virial ic brio-wu {' '.join(ic_args)}: " + r.stderr[-200:])
    params = os.path.join(work, "params.toml")
    with open(params, "w") as fp:
        fp.write(f'[ic]\nfile = "{ics}"\n[output]\ninterval = {T_END}\n[time]\nt_end = {T_END}\n'
                 "[gravity]\nenabled = false\n[hydro]\ngamma = 2.0\n[mhd]\nenabled = true\n")
    out = os.path.join(work, f"out{dim}")
    start = time.time()
    r = subprocess.run([VIRIAL, "run", params, "--threads", "1", "--out", out],
                       capture_output=True, text=True, env=ENV)
    check(r.returncode == 0 and "capped" not in r.stderr,
          "%dD: virial run with [mhd] to t = 0.1, no smoothing length capped (%.0f s): %s"
          % (dim, time.time() - start, r.stderr[-300:]))
    with h5py.File(os.path.join(out, "snapshot_0001.h5"), "r") as snap:
        g = snap["PartType0"]
        x = g["Coordinates"][:, 0] - 0.5
        # In 1D v_y is the velocity off the line (the third columns of 1.5D MHD).
        v, b = g["Velocities"][:], g["MagneticFluxDensities"][:]
        weight = g["Masses"][:] / g["Density"][:]
        sph = {"rho": g["Density"][:], "v_x": v[:, 0], "v_y": v[:, 1], "B_y": b[:, 1],
               "P": g["Pressure"][:]}
    bin_p = np.digitize(x, edges) - 1
    inside = (bin_p >= 0) & (bin_p < N_BINS)
    bin_r = np.digitize(xr, edges) - 1
    count_r = np.bincount(bin_r, minlength=N_BINS)
    vol_p = np.bincount(bin_p[inside], weight[inside], N_BINS)
    check(vol_p.min() > 0, f"{dim}D: every bin holds particles")
    l1 = {}
    for name, q in sph.items():
        mean_p = np.bincount(bin_p[inside], (weight * q)[inside], N_BINS) / vol_p
        mean_r = np.bincount(bin_r, grid[name], N_BINS) / count_r
        l1[name] = float(np.mean(np.abs(mean_p - mean_r)))
    print(f"{dim}D, N = {len(x)}: L1 at t = 0.1 over x - 0.5 in [0, 1]: "
          + ", ".join(f"{k} {e:.4f}" for k, e in l1.items()), flush=True)
    return l1, x[inside], {k: q[inside] for k, q in sph.items()}


l1_1d, x_1d, sph_1d = run_tube(1, ["--dim", "1", "--n", "4500"])
l1, x, sph = run_tube(3, ["--n", "25000", "--width", "0.125"])

# Measured at N = 25 137 (docs/validation.md): rho 0.0106, v_x 0.0481,
# v_y 0.0587, B_y 0.0311, P 0.0218; bounds about 1.28 x these (the run is
# deterministic; the margin is for other compilers' round-off, amplified in
# the noisy post-shock flow). Mutations: the run with the default gamma =
# 5/3 (ICs of gamma 2 read with the wrong equation of state) gives 0.0213 /
# 0.0892 / 0.0736 / 0.0448 / 0.1601 and fails the rho, v_x, B_y and P
# bounds; against the reference of B_x = 0.6 in place of 0.75 the right
# run gives 0.0136 / 0.0738 / 0.1138 / 0.0586 / 0.0300, failing v_x, v_y,
# B_y and P; without the compression term B (div v) of the induction
# equation particles leave the window's bins empty by t = 0.1.
bounds = {"rho": 0.0135, "v_x": 0.062, "v_y": 0.076, "B_y": 0.040, "P": 0.028}
for name, bound in bounds.items():
    check(l1[name] < bound, f"3D: L1({name}) = {l1[name]:.4f} < {bound}")
# 1D, N = 4500 (docs/validation.md): rho 0.0032, v_x 0.0223, v_y 0.0293,
# B_y 0.0140, P 0.0071 (N = 1125: 0.0064 / 0.0399 / 0.0417 / 0.0208 /
# 0.0124; N = 18 000: 0.0023 / 0.0186 / 0.0268 / 0.0126 / 0.0058); bounds
# about 1.3 x. Without the velocity off the line (its kick dropped) v_y stays
# 0 against the reference's -1.58 behind the compound wave: L1 rho / v_x /
# v_y / B_y / P 0.025 / 0.176 / 0.329 / 0.226 / 0.052, failing every bound.
bounds_1d = {"rho": 0.0042, "v_x": 0.029, "v_y": 0.038, "B_y": 0.018, "P": 0.0092}
for name, bound in bounds_1d.items():
    check(l1_1d[name] < bound, f"1D: L1({name}) = {l1_1d[name]:.4f} < {bound}")

if FIGURE:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, rows = plt.subplots(2, 5, figsize=(17, 6.6))
    for axes, dim, xs, fields, errors in ((rows[0], 1, x_1d, sph_1d, l1_1d),
                                          (rows[1], 3, x, sph, l1)):
        for ax, name in zip(axes, fields):
            ax.plot(xs, fields[name], ".", ms=1, color="0.6", label=f"particles ({dim}D)")
            ax.plot(xr, grid[name], "k-", lw=0.8, label="reference (4000 cells)")
            ax.set_xlabel("x - 0.5")
            ax.set_title(f"{dim}D {name}   L1 = {errors[name]:.4f}")
        axes[0].legend(loc="lower left", fontsize=7, markerscale=6)
    fig.suptitle(f"Brio-Wu, SPMHD at t = {T_END}, particles in the window: 1D (1.5D) "
                 f"{len(x_1d)}, 3D {len(x)}")
    fig.tight_layout()
    fig.savefig(FIGURE, dpi=110)

shutil.rmtree(work)
sys.exit(1 if failures else 0)
