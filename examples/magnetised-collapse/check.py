#!/usr/bin/python3
"""Compares the magnetised-collapse series (examples/magnetised-collapse/
variants.txt: the same cloud in the same warm medium without a field and
with mass-to-flux ratios mu = 20, 10, 5, the field along the rotation axis)
to 1.40 t_ff. Run by `scripts/validate-long magnetised-collapse`; the
figures are in docs/validation.md, "Magnetised collapse".

Checks:
  - every run reached 1.40 t_ff with its mass conserved to 1e-10;
  - magnetic braking: between 0.2 and 0.5 t_ff the field's torque on the
    cloud (the loss of the cloud gas's L_z beyond the run without a field)
    for mu = 5 is within 25 % of the torque of torsional Alfven waves
    carried off into the medium by an aligned rotator, tau = pi B0 Omega
    R^4 sqrt(rho_medium / mu_0) (docs/physics.md §30.6; the aligned rotator
    of Mouschovias & Paleologou 1979, ApJ 230, 204; measured 1.05 x), and
    the torque falls with the field (mu = 5 > 10 > 20 > 0). For mu = 10 and
    20 the wave reaches v_A,medium x 0.3 t_ff = 2.2 and 1.1e16 cm into the
    medium, no more than its particles' support radius (2.4e16 cm), and the
    measured torque is 0.58 and 0.25 of the analytic one: reported, not
    checked;
  - fragmentation: every run forms a binary or more (Price & Bate 2007,
    MNRAS 377, 77: strongly perturbed cores fragment into wide binaries
    even with quite strong fields), and the separation of the first two
    sinks when the second forms falls as the field grows (mu = 5 < 10 < 20
    < no field; Wurster, Price & Bate 2017, arXiv:1612.02016: in
    super-critical ideal MHD a stronger field gives a smaller initial binary
    separation; measured 7.08, 7.50, 7.86 and 7.97e15 cm);
  - the divergence error: the mass-weighted mean of h |div B| / |B| (h the
    support radius) over gas above 1e-15 g/cm^3 at 1.40 t_ff is below 0.3
    (measured 0.193-0.232: a bound against regressions; the cleaning itself
    is proven in validation.divergence_cleaning).
Prints the first sink's time and the sinks at 1.40 t_ff of each run, and
writes SERIES_DIR/comparison.png: the four column densities side by side.

usage: check.py SERIES_DIR   (runs/magnetised-collapse; exit status 0: all pass)
"""
import functools
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from plot import T_FF, VIRIAL, WIDTH, virial  # noqa: E402

RUNS = [("hydro", "no field"), ("mu20", "mu = 20"), ("mu10", "mu = 10"), ("mu5", "mu = 5")]
RHO_CGS = 1.989e33 / 1e48  # the density unit: 1 Msun / (1e16 cm)^3 in g/cm^3
T_END = 1.40               # t / t_ff of the series' end (params.toml)
RADIUS = 5.0               # the cloud's R = 5e16 cm
OMEGA = 7.2e-13 * 1e11     # its rotation in code units
CONTRAST = 30.0            # variants.txt: --medium 30
MU0 = 4 * np.pi            # physical units: B in Gauss-based code units


@functools.lru_cache(maxsize=None)  # each run's headers are read once, not per check
def snapshots_to_end(run):
    """The snapshots up to T_END and their times / t_ff."""
    snaps = [p for p in virial.list_snapshots(run)
             if virial.read(p).header.time / T_FF <= T_END + 1e-6]
    return snaps, np.array([virial.read(p).header.time / T_FF for p in snaps])


def cloud_lz(snapshot, cloud_ids):
    """L_z about the box centre of the gas that started in the cloud."""
    s = virial.read(snapshot, physical=False)
    gas = s.gas
    sel = np.isin(np.asarray(gas.particle_ids), cloud_ids)
    x = np.asarray(gas.coordinates)[sel] - 0.5 * float(s.header.box_size)
    v, m = np.asarray(gas.velocities)[sel], np.asarray(gas.masses)[sel]
    return float((m * (x[:, 0] * v[:, 1] - x[:, 1] * v[:, 0])).sum())


def cloud_ids_of(snapshot):
    """The IDs of the gas inside R of the box centre in the first snapshot."""
    s = virial.read(snapshot, physical=False)
    x = np.asarray(s.gas.coordinates) - 0.5 * float(s.header.box_size)
    return np.asarray(s.gas.particle_ids)[np.linalg.norm(x, axis=1) < RADIUS]


def braking_torque(series_dir, label, t0=0.2, t1=0.5):
    """The field's mean torque on the cloud between t0 and t1 (t_ff), beyond the
    no-field run's, and the aligned rotator's tau = pi B0 Omega R^4 sqrt(rho_m / mu_0)."""
    loss = {}
    for run_label in ("hydro", label):
        snaps, times = snapshots_to_end(os.path.join(series_dir, run_label))
        ids = cloud_ids_of(snaps[0])
        k0, k1 = (int(np.argmin(np.abs(times - t))) for t in (t0, t1))
        loss[run_label] = (cloud_lz(snaps[k0], ids) - cloud_lz(snaps[k1], ids)) / \
            ((times[k1] - times[k0]) * T_FF)
    first = virial.read(virial.list_snapshots(os.path.join(series_dir, label))[0], physical=False)
    b0 = float(np.median(np.asarray(first.gas.magnetic_flux_densities)[:, 2]))
    rho_medium = 1.0 / (4.0 / 3.0 * np.pi * RADIUS**3) / CONTRAST
    expected = np.pi * b0 * OMEGA * RADIUS**4 * np.sqrt(rho_medium / MU0)
    return loss[label] - loss["hydro"], expected


def first_pair_separation(run):
    """The distance [cm] between the first two sinks in the row of sinks.txt
    where the second one appears (inf: fewer than two)."""
    rows = np.loadtxt(os.path.join(run, "sinks.txt"), comments="#", ndmin=2)
    ids = list(dict.fromkeys(rows[:, 2].astype(int)))  # IDs in order of appearance
    if len(ids) < 2:
        return np.inf
    second = rows[rows[:, 2] == ids[1]][0]
    at = rows[(rows[:, 0] == second[0]) & (rows[:, 2] == ids[0])]
    if not len(at):
        return np.inf
    return float(np.linalg.norm(at[0, 4:7] - second[4:7])) * 1e16


def divergence_error(snapshot):
    """Mass-weighted <h |div B| / |B|> over gas denser than 1e-15 g/cm^3."""
    gas = virial.read(snapshot, physical=False).gas
    rho = np.asarray(gas.densities) * RHO_CGS
    b = np.linalg.norm(np.asarray(gas.magnetic_flux_densities), axis=1)
    err = np.asarray(gas.smoothing_lengths) * np.abs(np.asarray(gas.magnetic_divergences))
    sel = (rho > 1e-15) & (b > 0)
    m = np.asarray(gas.masses)[sel]
    return float((m * err[sel] / b[sel]).sum() / m.sum())


def comparison(series_dir, t_show):
    """The column densities of the four runs at t_show / t_ff, one colour scale,
    the sinks as white circles (in AU from the box centre)."""
    maps, sink_xy = [], []
    for label, _ in RUNS:
        run = os.path.join(series_dir, label)
        snaps, times = snapshots_to_end(run)
        snap = snaps[int(np.argmin(np.abs(times - t_show)))]
        c = 0.5 * float(virial.read(snap, physical=False).header.box_size)
        out = os.path.join(run, "column_density_map.h5")
        subprocess.run([VIRIAL, "render", snap, "-o", os.path.join(run, "column_density.png"),
                        "--map", out, "--width", str(WIDTH), f"--center={c},{c},{c}", "--log"],
                       check=True, stdout=subprocess.DEVNULL)
        maps.append(virial.read_map(out))
        sinks = virial.read(snap, physical=False).sinks
        sink_xy.append((np.asarray(sinks.coordinates)[:, :2] - c) * 1e16 / 1.496e13
                       if sinks.count else np.zeros((0, 2)))
    hi = max(np.log10(m.map * m.to_cgs).max() for m in maps)
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.4), constrained_layout=True)
    for ax, m, xy, (_, name) in zip(axes, maps, sink_xy, RUNS):
        e = (m.extent_cm - np.repeat(m.extent_cm.reshape(2, 2).mean(axis=1), 2)) / 1.496e13
        im = ax.imshow(np.log10(m.map * m.to_cgs).T, origin="lower", extent=e, vmin=hi - 2.5,
                       vmax=hi, cmap="viridis")
        ax.plot(xy[:, 0], xy[:, 1], "o", mfc="none", mec="white", ms=8)  # the sinks
        ax.set_title(f"{name}, t = {t_show:.2f} t_ff")
        ax.set_xlabel("x [AU]")
    axes[0].set_ylabel("y [AU]")
    fig.colorbar(im, ax=axes, label="log10 column density [g cm^-2]")
    png = os.path.join(series_dir, "comparison.png")
    fig.savefig(png, dpi=100)
    return png


def main(series_dir):
    results = []

    def check(name, ok, value):
        results.append(bool(ok))
        print(f"{'PASS' if ok else 'FAIL'}  {name}: {value}")

    born, n_end = {}, {}
    for label, name in RUNS:
        run = os.path.join(series_dir, label)
        s = virial.read_statistics(os.path.join(run, "statistics.txt"))
        keep = s["time"] / T_FF <= T_END + 1e-6
        t = s["time"][keep] / T_FF
        n = s["n_sinks"][keep].astype(int)
        dm = abs(s["mass"][keep][-1] / s["mass"][0] - 1)
        check(f"{name}: reached {T_END} t_ff, mass to 1e-10", t[-1] > T_END - 1e-4 and dm < 1e-10,
              f"t = {t[-1]:.4f} t_ff, mass {dm:.1e}")
        born[label] = t[np.argmax(n >= 1)] if (n >= 1).any() else np.inf
        n_end[label] = int(n[-1])
        snaps, _ = snapshots_to_end(run)
        last = virial.read(snaps[-1], physical=False)
        masses = np.sort(np.asarray(last.sinks.masses))[::-1] if last.sinks.count else []
        print(f"      {name}: first sink at {born[label]:.4f} t_ff; at {T_END} t_ff {n_end[label]} "
              f"sinks of {np.round(masses, 4).tolist()} Msun")
    torques = {}
    for label, name in RUNS[1:]:
        torques[label], expected = braking_torque(series_dir, label)
        ratio = torques[label] / expected
        line = f"{torques[label]:.3e} against {expected:.3e}: {ratio:.3f} x"
        if label == "mu5":
            check(f"{name}: braking torque of the aligned rotator within 25 %",
                  abs(ratio - 1) < 0.25, line)
        else:
            print(f"      {name}: braking torque {line}")
    check("the braking torque falls with the field (mu = 5 > 10 > 20 > 0)",
          torques["mu5"] > torques["mu10"] > torques["mu20"] > 0,
          ", ".join(f"{torques[k]:.3e}" for k in ("mu5", "mu10", "mu20")))
    check("every run: a binary or more", min(n_end.values()) >= 2,
          ", ".join(f"{n_end[k]}" for k, _ in RUNS))
    separation = {label: first_pair_separation(os.path.join(series_dir, label))
                  for label, _ in RUNS}
    check("the first pair's separation falls with the field (mu = 5 < 10 < 20 < no field)",
          separation["mu5"] < separation["mu10"] < separation["mu20"] < separation["hydro"]
          < np.inf, ", ".join(f"{separation[k]:.3e} cm" for k in ("mu5", "mu10", "mu20", "hydro")))
    for label, name in RUNS[1:]:
        snaps, _ = snapshots_to_end(os.path.join(series_dir, label))
        err = divergence_error(snaps[-1])
        check(f"{name}: <h |div B| / |B|> below 0.3 in gas above 1e-15 g/cm^3", err < 0.3,
              f"{err:.3f}")
    if os.path.exists(VIRIAL):
        print("comparison:", comparison(series_dir, T_END))
    return 0 if all(results) else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
