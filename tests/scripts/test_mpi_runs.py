#!/usr/bin/python3
"""`mpirun -np P virial run` as a user runs it, checked with h5py:

1. An Evrard sphere (gas + tree gravity, time bins) on 2 and 3 processes
   writes snapshot sets (NAME.0.hdf5 ...) whose particles are bit-identical to
   the one-process run's (tree rebuilt at every step on both sides), and the
   same statistics.txt apart from the wall clock and round-off of the sums.
2. A 2-process run stopped by SIGTERM to one of its processes, continued with
   `mpirun -np 2 virial restart` ends bit-identical to the uninterrupted
   2-process run, statistics too; restarting it with 3 processes, or with one
   (no mpirun), is refused, naming the count.
3. A periodic 3D Sod tube (SPH) on 2 processes is bit-identical to one, a
   periodic gas box with TreePM gravity (time bins) gives the same
   statistics, a cosmological box (gas + dark matter, comoving) the same gas
   and statistics to round-off; a cold sphere forms a sink that accretes, on
   2 processes as on one, and that run stopped after the sink formed and
   restarted on 2 processes ends bit-identical to the uninterrupted one.

4. An error raised on one process only (the h iteration of rank 1's
   particles) ends every process within seconds, even under a launcher that
   does not end the others itself, and the message is printed once.
5. A restart whose process-1 checkpoint.h5 is damaged continues every
   process from its checkpoint.prev.h5 (pieces of one step), with one
   warning, and ends bit-identical to the uninterrupted run.

Skipped (exit 0) when mpirun is missing. ~17-20 s wall, ~10 s of CPU time.

usage: test_mpi_runs.py VIRIAL_BINARY SOURCE_DIR
"""
import glob
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

VIRIAL, SRC = sys.argv[1], sys.argv[2]
PARAMS = os.path.join(SRC, "examples", "evrard", "params.toml")
MPIRUN = shutil.which("mpirun")
if MPIRUN is None:
    print("skip: no mpirun")
    sys.exit(0)
from script_support import ENV, check, failures  # noqa: E402


def launch(np_, *args):
    cmd = [VIRIAL, *args] if np_ == 1 else [MPIRUN, "-np", str(np_), VIRIAL, *args]
    return cmd


def run(np_, *args):
    return subprocess.run(launch(np_, *args), capture_output=True, text=True, env=ENV)


def particles(path_or_set, group="PartType0"):
    """Every field of one particle type (gas by default) of a snapshot (one
    file or a set), sorted by ID."""
    files = sorted(glob.glob(path_or_set.replace(".h5", ".*.hdf5"))) or [path_or_set]
    parts = {}
    for f in files:
        with h5py.File(f, "r") as h:
            if group not in h:
                continue
            for name in h[group]:
                parts.setdefault(name, []).append(h[group][name][:])
    if not parts:
        return {}
    data = {k: np.concatenate(v) for k, v in parts.items()}
    order = np.argsort(data["ParticleIDs"])
    return {k: v[order] for k, v in data.items()}


def same_particles(a, b):
    pa, pb = particles(a), particles(b)
    if pa.keys() != pb.keys():
        return False
    for name in pa:
        if not np.array_equal(pa[name], pb[name]):
            print(f"     {name} differs")
            return False
    return True


def stats(path):
    with open(path) as f:
        names = f.readline().lstrip("#").split()
    data = np.loadtxt(path, ndmin=2)
    return data[:, [k for k, n in enumerate(names) if n != "wall"]]


def run_stopped(out_dir, opts, ready):
    """A 2-process run stopped by SIGTERM once ready(rows of its
    statistics.txt, the last complete one last) holds; returns (ready held
    and the run exited with status 3 (stopped with a checkpoint), its output)."""
    proc = subprocess.Popen(launch(2, "run", PARAMS, *opts, "--out", out_dir),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
    path = os.path.join(out_dir, "statistics.txt")
    deadline = time.time() + 120
    held = False
    while time.time() < deadline and proc.poll() is None and not held:
        if os.path.exists(path):
            rows = [l.split() for l in open(path) if l[:1].isdigit()][:-1]
            held = ready(rows)
        time.sleep(0.01)
    # The signal to one virial process only (mpirun's children): the stop is
    # collective, so all stop at the same step (and mpirun, which would pass
    # a signal on with some delay, is not involved).
    kids = subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True,
                          text=True).stdout.split()
    if kids:
        os.kill(int(kids[-1]), signal.SIGTERM)
    else:
        proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=120)
    if proc.returncode != 3:
        print(f"     exit status {proc.returncode}, not 3")
    return held and proc.returncode == 3, out + err


work = tempfile.mkdtemp(prefix="virial-mpi-runs-")
ics = os.path.join(work, "ics.h5")
r = run(1, "ic", "evrard", "--n", "2000", "--seed", "5", "-o", ics)
check(r.returncode == 0, "virial ic evrard writes ICs")
common = ["--set", f"ic.file={ics}", "--set", "time.t_end=0.3", "--set", "output.interval=0.3",
          "--set", "tree.rebuild_fraction=1e-12", "--threads", "1"]

# 1. One process against 2 and 3.
outs = {}
for np_ in (1, 2, 3):
    outs[np_] = os.path.join(work, f"np{np_}")
    r = run(np_, "run", PARAMS, *common, "--out", outs[np_])
    check(r.returncode == 0, f"run on {np_} process(es) succeeds: " + r.stderr.strip()[-300:])
for np_ in (2, 3):
    final = os.path.join(outs[np_], "snapshot_0001.h5")
    pieces = sorted(glob.glob(os.path.join(outs[np_], "snapshot_0001.*.hdf5")))
    check(len(pieces) == np_, f"{np_} processes write a set of {np_} files")
    with h5py.File(pieces[0], "r") as h:
        check(h["Header"].attrs["NumFilesPerSnapshot"] == np_, "NumFilesPerSnapshot")
    check(same_particles(os.path.join(outs[1], "snapshot_0001.h5"), final),
          f"{np_} processes: every particle field bit-identical to one process")
    a, b = stats(os.path.join(outs[1], "statistics.txt")), stats(
        os.path.join(outs[np_], "statistics.txt"))
    # Energies and momenta are sums over processes: round-off (measured
    # ~1e-15 relative to the energies; the momenta's columns hold ~1e-6 and
    # differ by ~1e-16 absolute).
    check(a.shape == b.shape and np.allclose(a, b, rtol=1e-12, atol=1e-13),
          f"{np_} processes: statistics.txt as one process's to round-off")

# 2. Stop and restart on 2 processes, against the same run uninterrupted.
longer = common + ["--set", "time.t_end=0.6", "--set", "output.interval=0.6", "--set",
                   "tree.rebuild_fraction=0.1"]  # refits between rebuilds, as by default
whole = whole_longer = os.path.join(work, "whole")
r = run(2, "run", PARAMS, *longer, "--out", whole)
check(r.returncode == 0, "the uninterrupted 2-process run succeeds: " + r.stderr.strip()[-300:])
stopped = os.path.join(work, "stopped")
held, out = run_stopped(stopped, longer, lambda rows: len(rows) > 2)
stats_path = os.path.join(stopped, "statistics.txt")
check(held and "stopped by signal" in out, "SIGTERM stops the 2-process run with a checkpoint")
check(os.path.isdir(os.path.join(stopped, "restart", "process-1-of-2")),
      "each process wrote its checkpoint piece")
r = run(3, "restart", stopped)
check(r.returncode == 2 and "restart with as many processes" in r.stderr,
      "restart with 3 processes of a 2-process run is refused: " + r.stderr.strip()[-200:])
r = run(1, "restart", stopped)
check(r.returncode == 2 and "mpirun -np 2" in r.stderr,
      "restart without mpirun of a 2-process run names the count: " + r.stderr.strip()[-200:])
r = run(2, "restart", stopped)
check(r.returncode == 0, "mpirun -np 2 virial restart succeeds: " + r.stderr.strip()[-300:])
check(same_particles(os.path.join(whole, "snapshot_0001.h5"),
                     os.path.join(stopped, "snapshot_0001.h5")),
      "stopped + restarted on 2 processes ends bit-identical to the uninterrupted run")
check(np.array_equal(stats(os.path.join(whole, "statistics.txt")), stats(stats_path)),
      "statistics.txt bit-identical too (apart from the wall clock)")

# 3. Refusals.
# 3. Periodic boxes: SPH (a 3D Sod tube) on 2 processes bit-identical to one;
# gas + TreePM as one process to round-off; sinks as on one process.
sod = os.path.join(work, "sod.h5")
r = run(1, "ic", "sod", "--dim", "3", "--n", "3000", "-o", sod)
check(r.returncode == 0, "virial ic sod --dim 3 writes a periodic tube")
sod_params = os.path.join(SRC, "examples", "sod", "params.toml")
sod_opts = ["--set", f"ic.file={sod}", "--set", "time.t_end=0.05", "--set",
            "output.interval=0.05", "--set", "tree.rebuild_fraction=1e-12", "--threads", "1"]
for np_ in (1, 2):
    r = run(np_, "run", sod_params, *sod_opts, "--out", os.path.join(work, f"sod{np_}"))
    check(r.returncode == 0, f"periodic Sod on {np_} process(es): " + r.stderr.strip()[-200:])
check(same_particles(os.path.join(work, "sod1", "snapshot_0001.h5"),
                     os.path.join(work, "sod2", "snapshot_0001.h5")),
      "periodic Sod on 2 processes: every particle field bit-identical to one process")
box = os.path.join(work, "box.h5")
r = run(1, "ic", "uniform", "--n", "512", "--dim", "3", "-o", box)
check(r.returncode == 0, "virial ic uniform writes a periodic box")
box_opts = ["--set", f"ic.file={box}", "--set", "time.t_end=0.02", "--set",
            "output.interval=0.02", "--set", "tree.rebuild_fraction=1e-12", "--threads", "1"]
for np_ in (1, 2):
    r = run(np_, "run", PARAMS, *box_opts, "--out", os.path.join(work, f"box{np_}"))
    check(r.returncode == 0, f"periodic gas + TreePM (time bins) on {np_} process(es): "
          + r.stderr.strip()[-200:])
a, b = stats(os.path.join(work, "box1", "statistics.txt")), stats(
    os.path.join(work, "box2", "statistics.txt"))
check(a.shape == b.shape and np.allclose(a, b, rtol=1e-12, atol=1e-13),
      "periodic gas + TreePM on 2 processes: statistics as one process's to round-off")
# A cosmological box (examples/cluster's parameters: gas + dark matter,
# TreePM on the slabs, time bins in ln a) on 2 processes: the snapshot set's
# gas and statistics.txt as one process's to round-off (the FFTs' and the
# sums' order: not bit for bit).
cosmo = os.path.join(work, "cosmo.h5")
r = run(1, "ic", "cosmo", "--grid", "8", "--box", "8", "--z-start", "49", "--omega-m", "1",
        "--omega-lambda", "0", "--omega-b", "0.1", "--h", "0.5", "--sigma8", "0.9", "-o", cosmo)
check(r.returncode == 0, "virial ic cosmo writes a cosmological box")
cluster = os.path.join(SRC, "examples", "cluster", "params.toml")
cosmo_opts = ["--set", f"ic.file={cosmo}", "--set", "time.z_end=40", "--set",
              "output.redshifts=[45.0]", "--threads", "1"]
for np_ in (1, 2):
    r = run(np_, "run", cluster, *cosmo_opts, "--out", os.path.join(work, f"cosmo{np_}"))
    check(r.returncode == 0, f"cosmological box on {np_} process(es): " + r.stderr.strip()[-200:])
pa = particles(os.path.join(work, "cosmo1", "snapshot_0002.h5"))
pb = particles(os.path.join(work, "cosmo2", "snapshot_0002.h5"))
worst = max(np.abs(pa[k] - pb[k]).max() / max(np.abs(pa[k]).max(), 1e-300) for k in pa)
check(pa.keys() == pb.keys() and worst < 1e-12,
      f"cosmological box on 2 processes: the gas at z = 40 as one process's (worst {worst:.1e} "
      "of each field's largest value)")
a, b = stats(os.path.join(work, "cosmo1", "statistics.txt")), stats(
    os.path.join(work, "cosmo2", "statistics.txt"))
# Energies (columns 3-6) to round-off of their scale; momenta and angular
# momenta (~0: sums that cancel) to round-off of sum m |v| <= sqrt(2 M E_kin)
# (measured: energies 8e-15, p 2e-16 of those scales; step, a, z equal).
with h5py.File(cosmo, "r") as h:
    M = sum(h[t]["Masses"][:].sum() for t in ("PartType0", "PartType1"))
energies = np.abs(a[:, 3:7]).max()
mv = np.sqrt(2 * M * np.abs(a[:, 3]).max())
check(a.shape == b.shape and np.allclose(a[:, :7], b[:, :7], rtol=0, atol=1e-12 * energies)
      and np.allclose(a[:, 7:13], b[:, 7:13], rtol=0, atol=1e-12 * mv)
      and np.array_equal(a[:, 13:], b[:, 13:]),
      "cosmological box on 2 processes: statistics as one process's to round-off")
# Sinks: a cold isothermal Evrard sphere (u = 0.001) forms a sink at t = 0.36
# that accretes 9 particles by t = 0.4 (trees refitted between rebuilds, as
# by default): on 2 processes the same sink (ID, mass, position, velocity,
# spin) and statistics as on one, to round-off (measured: mass and
# acceleration equal, position 1e-19, spin 3e-21; ~2.5 s wall on 2 processes).
# The cubic spline with 50 neighbours: the default quintic spline with 110
# smooths the 2000-particle sphere's centre below the threshold by t = 0.4.
cold = os.path.join(work, "cold.h5")
r = run(1, "ic", "evrard", "--n", "2000", "--seed", "5", "--u", "0.001", "-o", cold)
check(r.returncode == 0, "virial ic evrard --u 0.001 writes a cold sphere")
sink_opts = ["--set", f"ic.file={cold}", "--set", "time.t_end=0.4", "--set",
             "output.interval=0.4", "--set", "hydro.eos=isothermal", "--set",
             "hydro.sound_speed=0.03", "--set", "sinks.enabled=true", "--set",
             "sinks.density_threshold=30", "--set", "sinks.accretion_radius=0.05",
             "--set", "hydro.kernel=cubic", "--set", "hydro.viscosity=balsara",
             "--threads", "1"]
for np_ in (1, 2):
    r = run(np_, "run", PARAMS, *sink_opts, "--out", os.path.join(work, f"sinks{np_}"))
    check(r.returncode == 0 and "1 sinks formed" in r.stdout + r.stderr,
          f"a sink forms on {np_} process(es): " + (r.stdout + r.stderr).strip()[-200:])
sa = particles(os.path.join(work, "sinks1", "snapshot_0001.h5"), "PartType3")
sb = particles(os.path.join(work, "sinks2", "snapshot_0001.h5"), "PartType3")
ga = particles(os.path.join(work, "sinks1", "snapshot_0001.h5"))
gb = particles(os.path.join(work, "sinks2", "snapshot_0001.h5"))
check(sa.keys() == sb.keys() and len(sa) > 0
      and np.array_equal(sa["ParticleIDs"], sb["ParticleIDs"])
      and np.array_equal(ga["ParticleIDs"], gb["ParticleIDs"])
      and all(np.allclose(sa[k], sb[k], rtol=1e-12, atol=1e-15) for k in sa),
      "sinks on 2 processes: the same sink and gas particles, the sink as one process's to "
      "round-off")
a, b = stats(os.path.join(work, "sinks1", "statistics.txt")), stats(
    os.path.join(work, "sinks2", "statistics.txt"))
check(a.shape == b.shape and np.allclose(a, b, rtol=1e-12, atol=1e-13),
      "sinks on 2 processes: statistics.txt (mass, n_sinks too) as one process's to round-off")
# The 2-process set's sink is marked on its picture whichever name the set is
# given by (the stem, or a piece that does not hold the sink).
for name in ("snapshot_0001", "snapshot_0001.0.hdf5", "snapshot_0001.1.hdf5"):
    r = run(1, "render", os.path.join(work, "sinks2", name), "-o",
            os.path.join(work, "sinks2.png"), "--width", "0.5")
    check(r.returncode == 0 and "1 sink/star marks" in r.stdout,
          f"render of the 2-process sink set by {name} marks its sink: " + r.stdout.strip()[-120:])
# A 2-process sink run stopped (SIGTERM) after the sink formed and restarted
# on 2 processes ends bit-identical to the uninterrupted one: the sinks and
# their accretion history are in the checkpoint pieces. To t = 0.6 the run
# takes ~1.5 s of wall time, the sink forms after ~0.15 s.
sink_long = [o if o != "time.t_end=0.4" else "time.t_end=0.6" for o in sink_opts]
sink_long = [o if o != "output.interval=0.4" else "output.interval=0.6" for o in sink_long]
whole = os.path.join(work, "sinks_whole")
r = run(2, "run", PARAMS, *sink_long, "--out", whole)
check(r.returncode == 0, "the uninterrupted 2-process sink run succeeds: " + r.stderr.strip()[-200:])
stopped = os.path.join(work, "sinks_stopped")
# n_sinks is column 16 of statistics.txt.
held, out = run_stopped(stopped, sink_long, lambda rows: len(rows) > 0 and int(rows[-1][16]) > 0)
stats_path = os.path.join(stopped, "statistics.txt")
check(held and "stopped by signal" in out,
      "SIGTERM stops the 2-process sink run after the sink formed, with a checkpoint")
r = run(2, "restart", stopped)
check(r.returncode == 0, "mpirun -np 2 virial restart of the sink run succeeds: "
      + r.stderr.strip()[-300:])
for kind in ("PartType0", "PartType3"):
    pa = particles(os.path.join(whole, "snapshot_0001.h5"), kind)
    pb = particles(os.path.join(stopped, "snapshot_0001.h5"), kind)
    check(len(pa) > 0 and pa.keys() == pb.keys()
          and all(np.array_equal(pa[k], pb[k]) for k in pa),
          f"sink run stopped + restarted on 2 processes: {kind} bit-identical to the "
          "uninterrupted run")
check(np.array_equal(stats(os.path.join(whole, "statistics.txt")), stats(stats_path)),
      "sink run stopped + restarted: statistics.txt bit-identical (apart from the wall clock)")
r = run(2, "info", ics)
check(r.returncode == 2 and "only `virial run`" in r.stderr, "other commands refuse mpirun")

# 4. An error on rank 1 only: ICs whose smoothing lengths are converged
# (snapshot_0000 of a 2-process run) except on rank 1's particles (3 times
# too large), with hydro.h_max_iterations = 2: rank 0's particles converge
# in one iteration, rank 1's do not (rank 1 alone throws in its density
# pass; rank 0 waits in the next reduction). The launcher is told not to end
# the job when one process exits non-zero (as srun does by default): the
# failing process itself must end the others (MPI_Abort). Measured: exit 1
# after 4.7 s (start-up, the 3 s wait for the others to fail too, the
# abort); with every process only exiting on its own error, rank 0 waits
# forever (the 30 s timeout). The bound of 10 s leaves 5 s for a loaded machine.
z0 = os.path.join(work, "converged")
r = run(2, "run", PARAMS, "--set", f"ic.file={ics}", "--set", "time.t_end=0", "--threads", "1",
        "--out", z0)
check(r.returncode == 0, "2-process run to t = 0 writes converged smoothing lengths")
fields = {}
for k in (0, 1):
    with h5py.File(os.path.join(z0, f"snapshot_0000.{k}.hdf5"), "r") as h:
        header = dict(h["Header"].attrs)
        for name in ("Coordinates", "Velocities", "Masses", "ParticleIDs", "InternalEnergy",
                     "SmoothingLength"):
            fields.setdefault(name, []).append(h["PartType0"][name][:])
on_rank1 = np.concatenate([np.zeros(len(fields["Masses"][0]), bool),
                           np.ones(len(fields["Masses"][1]), bool)])
data = {k: np.concatenate(v) for k, v in fields.items()}
data["SmoothingLength"][on_rank1] *= 3
bad_h = os.path.join(work, "bad_h.h5")
with h5py.File(bad_h, "w") as f:
    h = f.create_group("Header")
    for k, v in header.items():
        h.attrs[k] = v
    n = len(data["Masses"])
    h.attrs["NumPart_ThisFile"] = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint32)
    h.attrs["NumPart_Total"] = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint32)
    h.attrs["NumFilesPerSnapshot"] = 1
    for k, v in data.items():
        f.create_dataset(f"PartType0/{k}", data=v)
t0 = time.time()
# A session of its own, so that a hang can be ended with every process of it.
proc = subprocess.Popen([MPIRUN, "--mca", "orte_abort_on_non_zero_status", "0", "-np", "2", VIRIAL,
                         "run", PARAMS, "--set", f"ic.file={bad_h}", "--set", "time.t_end=0.1",
                         "--set", "hydro.h_max_iterations=2", "--threads", "1", "--out",
                         os.path.join(work, "one_fails")],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV,
                        start_new_session=True)
try:
    out, err = proc.communicate(timeout=30)
    code, text = proc.returncode, out + err
except subprocess.TimeoutExpired:
    os.killpg(proc.pid, signal.SIGKILL)
    proc.communicate()
    code, text = None, "(timed out)"
elapsed = time.time() - t0
check(code is not None and code != 0 and elapsed < 10,
      f"an error on rank 1 only ends both processes, exit {code} in {elapsed:.1f} s")
check(text.count("did not converge") == 1,
      "the failing process's message is printed once: " + text.strip()[:300])

# 5. Process 1's checkpoint.h5 damaged: both processes continue from their
# checkpoint.prev.h5 (a checkpoint at every step, so prev is one step back).
fallback = os.path.join(work, "fallback")
held, out = run_stopped(fallback, longer + ["--set", "output.restart_interval=1e-9"],
                        lambda rows: len(rows) > 3)
check(held, "2-process run with a checkpoint at every step stopped by SIGTERM")
piece1 = os.path.join(fallback, "restart", "process-1-of-2", "restart", "checkpoint.h5")
with open(piece1, "r+b") as f:
    f.truncate(os.path.getsize(piece1) // 3)
r = run(2, "restart", fallback)
check(r.returncode == 0, "restart with process 1's checkpoint.h5 damaged succeeds: "
      + r.stderr.strip()[-300:])
check(r.stderr.count("virial: warning") == 1 and "process 1: checkpoint" in r.stderr
      and "checkpoint.prev.h5 in" in r.stderr,
      "one warning names the fallback: " + r.stderr.strip()[:400])
check(same_particles(os.path.join(whole_longer, "snapshot_0001.h5"),
                     os.path.join(fallback, "snapshot_0001.h5")),
      "restarted from the previous checkpoints: bit-identical to the uninterrupted run")

shutil.rmtree(work, ignore_errors=True)
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all checks passed")
