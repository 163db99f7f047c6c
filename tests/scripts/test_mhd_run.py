#!/usr/bin/python3
"""Runs with [mhd] (docs/physics.md §30) through the command line: the
input error of a field in the ICs of a run without [mhd], and a 1D run; the
circularly polarised Alfven wave of `virial ic alfven-wave` run for half a
period (and its 2D version, 2.5D MHD, through a restart): statistics.txt ends with E_mag and keeps E_tot (which holds it),
the snapshots carry MagneticFluxDensities and DivergenceCleaningField (read
by python/virial), the field is the travelling wave's; a run stopped by
SIGTERM and continued with `virial restart` ends bit-identical to the
uninterrupted one; with mpirun, two processes give the one-process gas bit
for bit.

usage: test_mhd_run.py VIRIAL_BINARY SOURCE_DIR
"""
import glob
import math
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

from script_support import ENV, check, failures, gas_of, interrupt_and_restart, runner

VIRIAL, SRC = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(SRC, "python"))
import virial as vpy  # noqa: E402


virial = runner(VIRIAL)

work = tempfile.mkdtemp(prefix="virial-mhd-")
params = os.path.join(work, "params.toml")


def write_params(ics, mhd=True, t_end=0.5):
    with open(params, "w") as f:
        f.write(f'[ic]\nfile = "{ics}"\n[output]\ninterval = 0.25\n[time]\nt_end = {t_end}\n'
                f"[gravity]\nenabled = false\n[mhd]\nenabled = {'true' if mhd else 'false'}\n")


line = os.path.join(work, "line.h5")
r = virial("ic", "uniform", "--dim", "1", "--n", "64", "--box", "1", "-o", line)
check(r.returncode == 0, "virial ic uniform --dim 1: " + r.stderr[-200:])
write_params(line)
r = virial("run", params, "--out", os.path.join(work, "oned"))
check(r.returncode == 0, f"[mhd] in 1D (1.5D MHD) runs: {r.stderr.strip()[-200:]}")

ics = os.path.join(work, "wave.h5")
r = virial("ic", "alfven-wave", "--n", "1024", "-o", ics)  # 16 spacings per wavelength
check(r.returncode == 0, "virial ic alfven-wave: " + r.stderr[-200:])
write_params(ics, mhd=False)
r = virial("run", params, "--out", os.path.join(work, "nomhd"))
msg = r.stdout + r.stderr
check(r.returncode == 2 and "MagneticFluxDensities" in msg and "mhd.enabled = false" in msg,
      f"a field without [mhd]: exit 2 naming the dataset and the key ({msg.strip()[-200:]})")

write_params(ics)
ref = os.path.join(work, "ref")
r = virial("run", params, "--threads", "1", "--out", ref)
check(r.returncode == 0, "the wave runs: " + r.stderr[-300:])
with open(os.path.join(ref, "statistics.txt")) as f:
    header = f.readline().split()[1:]
    units = f.readline()
rows = np.loadtxt(os.path.join(ref, "statistics.txt"))
col = {name: k for k, name in enumerate(header)}
check(header[-1] == "E_mag" and units.split(";")[0].split()[-1] == "E",
      "statistics.txt ends with E_mag, an energy")
e_sum = rows[:, col["E_kin"]] + rows[:, col["E_int"]] + rows[:, col["E_mag"]]
check(np.allclose(e_sum, rows[:, col["E_tot"]], rtol=1e-14, atol=0),
      "E_tot = E_kin + E_int + E_pot + E_mag")
drift = np.abs(rows[:, col["E_tot"]] / rows[0, col["E_tot"]] - 1).max()
# Measured 2.1e-6 over half a period at 16 spacings per wavelength.
check(drift < 1e-4 and rows[0, col["E_mag"]] > 0.5 * rows[0, col["E_int"]],
      f"E_tot kept to {drift:.1e} with E_mag a share of it")

final = "snapshot_0002.h5"
with h5py.File(os.path.join(ref, final), "r") as f:
    g = f["PartType0"]
    b = g["MagneticFluxDensities"][:]
    x = g["Coordinates"][:, 0]
    check(g["MagneticFluxDensities"].attrs["U_M exponent"] == 0.5 and "DivergenceCleaningField" in g
          and "MagneticDivergences" in g, "snapshots carry B (U_M exponent 1/2), psi and div B")
# The wave after half a period: B_y = 0.1 sin 2 pi (x - 0.5). Measured mean
# error 6.7e-3 at 16 spacings (a wave standing still: 0.13); B_x spread 1e-6.
err = np.abs(b[:, 1] - 0.1 * np.sin(2 * math.pi * (x - 0.5))).mean()
spread = np.ptp(b[:, 0])
check(err < 0.02 and spread < 1e-3,
      f"B_y is the travelling wave's to {err:.1e}, B_x uniform to {spread:.1e}")
snap = vpy.read(os.path.join(ref, final))
check(np.array_equal(np.asarray(snap.gas.magnetic_flux_densities), b),
      "python/virial reads gas.magnetic_flux_densities")

cut = os.path.join(work, "cut")
status, early, r = interrupt_and_restart(VIRIAL, params, cut, 20, final)
check(status == 3 and early,
      f"SIGTERM stops the run mid-way with a checkpoint (status {status})")
check(r.returncode == 0, "virial restart continues the MHD run: " + r.stderr[-300:])
a, c = gas_of([os.path.join(ref, final)]), gas_of([os.path.join(cut, final)])
differ = [k for k in a if not np.array_equal(a[k], c[k])]
check(not differ, f"restart with [mhd]: the final gas bit-identical (differ: {differ})")

# 2.5D: the 2D wave's v_z and B_z (Velocities' and MagneticFluxDensities'
# third columns) through a checkpoint (format 11: vel_out) bit for bit.
ics2 = os.path.join(work, "wave2.h5")
r = virial("ic", "alfven-wave", "--dim", "2", "--n", "256", "-o", ics2)
check(r.returncode == 0, "virial ic alfven-wave --dim 2: " + r.stderr[-200:])
write_params(ics2)
ref2, cut2 = os.path.join(work, "ref2"), os.path.join(work, "cut2")
r = virial("run", params, "--threads", "1", "--out", ref2)
check(r.returncode == 0, "the 2D wave runs: " + r.stderr[-300:])
status, early, r = interrupt_and_restart(VIRIAL, params, cut2, 20, final)
check(status == 3 and early and r.returncode == 0,
      f"2D: SIGTERM and virial restart (status {status}): {r.stderr[-300:]}")
a2, c2 = gas_of([os.path.join(ref2, final)]), gas_of([os.path.join(cut2, final)])
differ = [k for k in a2 if not np.array_equal(a2[k], c2[k])]
with h5py.File(os.path.join(ref2, final), "r") as f:
    v_z = f["PartType0/Velocities"][:, 2]
# Measured |v_z| up to 0.100 (the wave's amplitude): the column is evolved.
check(not differ and np.abs(v_z).max() > 0.05,
      f"2D restart bit-identical (differ: {differ}), v_z up to {np.abs(v_z).max():.3f}")

write_params(ics)  # the 3D wave again
if shutil.which("mpirun"):
    two = os.path.join(work, "two")
    r = subprocess.run(["mpirun", "-np", "2", VIRIAL, "run", params, "--threads", "1", "--out",
                        two], capture_output=True, text=True, env=ENV)
    check(r.returncode == 0, "the MHD run on 2 processes succeeds: " + r.stderr[-300:])
    d = gas_of(sorted(glob.glob(os.path.join(two, "snapshot_0002.*.hdf5"))))
    differ = [k for k in a if k not in d or not np.array_equal(a[k], d[k])]
    check(not differ, f"2 processes: the gas bit-identical to one (differ: {differ})")

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all checks passed")
shutil.rmtree(work)
