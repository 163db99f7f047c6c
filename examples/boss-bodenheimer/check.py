#!/usr/bin/python3
"""Checks a finished Boss-Bodenheimer run against the required figures (docs/validation.md,
"Collapse and sinks"); run by `scripts/validate-long boss-bodenheimer`.

  - exactly two sinks at the end, mass ratio above 0.5;
  - both formed between 1.25 and 1.40 t_ff (the sink-free run's fragments
    pass 1e-13 g/cm^3 at 1.29 t_ff and merge into one pair by 1.34);
  - the two most massive formed from the outer fragments: the gas particles
    they formed from (a sink keeps its seed's ID) lie more than 1.5e15 cm from
    the centre, on opposite sides, at 1.28 t_ff (the fragments' gas is at
    2-2.6e15 cm, the central bar's within 0.5e15 cm);
  - total mass (gas + sinks) conserved to 1e-10, total L_z (spins included)
    to 2 %.

usage: check.py RUN_DIR    (exit status 0: all pass, 1: a check failed)
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import virial  # noqa: E402

T_FF = 10.77  # code units (docs/physics.md §23.2)
L_UNIT = 1e16  # cm


def main(run_dir):
    s = virial.read_statistics(os.path.join(run_dir, "statistics.txt"))
    t = s["time"] / T_FF
    n = s["n_sinks"].astype(int)
    results = []

    def check(name, ok, value):
        results.append(ok)
        print(f"{'PASS' if ok else 'FAIL'}  {name}: {value}")

    born = [t[np.argmax(n >= k)] if (n >= k).any() else np.nan for k in (1, 2)]  # first two
    check("two sinks at the end", n[-1] == 2, f"{n[-1]} sinks at {t[-1]:.3f} t_ff")
    check("formed in 1.25-1.40 t_ff", all(1.25 <= b <= 1.40 for b in born),
          f"first at {born[0]:.4f}, second at {born[1]:.4f} t_ff")
    mass = s["mass"]
    dm = abs(mass[-1] / mass[0] - 1)
    check("mass conserved to 1e-10", dm < 1e-10, f"{dm:.2e}")
    dl = abs(s["L_z"][-1] / s["L_z"][0] - 1)
    check("L_z conserved to 2 %", dl < 0.02, f"{dl:.2e}")

    snaps = virial.list_snapshots(run_dir)
    last = virial.read(snaps[-1], physical=False)  # code units: 1e16 cm, 1 Msun
    sinks = last.sinks
    m = np.asarray(sinks.masses) if sinks.count else np.array([])
    ids = sinks.particle_ids if sinks.count else np.array([])
    x = np.asarray(sinks.coordinates) if sinks.count else np.zeros((0, 3))
    t_last = last.header.time / T_FF
    if len(m) < 2:
        check("mass ratio > 0.5", False, f"{len(m)} sinks at the end")
        check("the two most massive from the outer fragments", False, f"{len(m)} sinks")
        return 1
    o = np.argsort(m)[::-1][:2]
    sep = np.linalg.norm(x[o[0]] - x[o[1]]) * L_UNIT
    check("mass ratio > 0.5", m[o[1]] / m[o[0]] > 0.5,
          f"{m[o[1]] / m[o[0]]:.3f} ({m[o[0]]:.4f}, {m[o[1]]:.4f} Msun, {sep:.3e} cm apart "
          f"at {t_last:.3f} t_ff)")
    # Where the two most massive sinks came from: a sink keeps the ID of the gas
    # particle it formed from; at 1.28 t_ff (before any sink) the outer
    # fragments' densest gas lies 2-2.6e15 cm from the centre on opposite
    # sides, the central bar's within 0.5e15 cm (docs/validation.md).
    times = []
    for p in snaps:
        times.append(virial.read(p).header.time / T_FF)
    k = int(np.argmin(np.abs(np.array(times) - 1.28)))
    gas = virial.read(snaps[k], physical=False).gas
    gid, gx, gm = gas.particle_ids, np.asarray(gas.coordinates), np.asarray(gas.masses)
    centre = (gm[:, None] * gx).sum(axis=0) / gm.sum()
    seeds = []
    for j in o:
        w = np.where(gid == ids[j])[0]
        seeds.append(gx[w[0]] - centre if len(w) else None)
    if any(sd is None for sd in seeds):
        check("the two most massive from the outer fragments", False,
              f"their seed particles are not gas at {times[k]:.3f} t_ff")
    else:
        r = [np.hypot(sd[0], sd[1]) * L_UNIT for sd in seeds]
        opposite = seeds[0][:2] @ seeds[1][:2] < 0
        check("the two most massive from the outer fragments (seeds > 1.5e15 cm from the "
              "centre, on opposite sides, at 1.28 t_ff)", min(r) > 1.5e15 and opposite,
              f"seeds {r[0]:.2e} and {r[1]:.2e} cm from the centre at {times[k]:.3f} t_ff, "
              f"{'opposite' if opposite else 'same'} sides")
    return 0 if all(results) else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
