#!/usr/bin/python3
"""Checks a finished Evrard run (the README example, N = 2e4, to t = 3) against
the published behaviour and the energy goal of the time bins (docs/validation.md,
"Evrard collapse"); run by `scripts/validate-long evrard`.

  - max |E_tot - E_tot(0)| / |E_tot(0)| over [0, 3], every row: < 2e-3
    (the goal for the time bins; the global step gives 1.1e-3);
  - peak E_kin at t = 0.82-0.92 and minimum E_pot at t = 1.03-1.12 (Evrard
    1988, Springel 2005: ~0.9 and 1.05-1.1; measured 0.867 and 1.067);
  - profiles at t = 0.778 against the 1D PPM solution of Steinmetz & Mueller
    (1993), 0.05 < r < 0.8: L1(log10 rho) < 0.10 and L1(v_r) < 0.17 (global
    steps at this N: 0.085 and 0.148; a run with the wrong shock position or
    density peak is far above: 5 040 particles give 0.137 and 0.205).

usage: check.py RUN_DIR    (exit status 0: all pass, 1: a check failed)
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import evrard_reference as ref  # noqa: E402
from plot import snapshot_at, virial  # noqa: E402


def main(run_dir):
    s = virial.read_statistics(os.path.join(run_dir, "statistics.txt"))
    t = s["time"]
    results = []

    def check(name, ok, value):
        results.append(ok)
        print(f"{'PASS' if ok else 'FAIL'}  {name}: {value}")

    check("run reached t = 3", t[-1] >= 3.0 - 1e-9, f"t = {t[-1]:.4f}")
    e0 = s["E_tot"][0]
    err = np.abs(s["E_tot"] - e0) / abs(e0)
    i = int(np.argmax(err))
    check("max |dE/E| < 2e-3", err[i] < 2e-3, f"{err[i]:.3e} at t = {t[i]:.3f}")
    t_kin = t[int(np.argmax(s["E_kin"]))]
    t_pot = t[int(np.argmin(s["E_pot"]))]
    check("peak E_kin at t = 0.82-0.92", 0.82 <= t_kin <= 0.92, f"t = {t_kin:.3f}")
    check("minimum E_pot at t = 1.03-1.12", 1.03 <= t_pot <= 1.12, f"t = {t_pot:.3f}")

    snap = snapshot_at(run_dir, ref.T_REF)
    sn = virial.read(snap, physical=False)  # code units: G = M = R = 1
    time, g = sn.header.time, sn.gas
    pos, vel = np.asarray(g.coordinates), np.asarray(g.velocities)
    rho, A, m = np.asarray(g.densities), np.asarray(g.entropies), np.asarray(g.masses)
    check("a snapshot at t = 0.778", abs(time - ref.T_REF) < 1e-6, f"t = {time:.4f}")
    com = np.average(pos, axis=0, weights=m)
    centres, prof = ref.radial_profiles(pos - com, vel, rho, A, m, np.logspace(-2.3, 0.3, 40))
    l1 = ref.l1_errors(centres, prof, ref.load_ppm())
    check("L1(log10 rho) < 0.10 at t = 0.778", l1["logrho"] < 0.10, f"{l1['logrho']:.4f}")
    check("L1(v_r) < 0.17 at t = 0.778", l1["vr"] < 0.17, f"{l1['vr']:.4f}")
    return 0 if all(results) else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
