#!/usr/bin/python3
"""Run-level guarantees of `virial run` / `virial restart` (issue: files users
can trust), checked the way a user would with h5py:

1. IC -> run 0 steps -> snapshot_0000: every field of the IC bit-identical.
2. A run stopped by SIGTERM mid-way and continued with `virial restart` ends
   bit-identical to an uninterrupted run (same thread count), statistics too;
   also after SIGKILL, and from checkpoint.prev.h5 (with a warning) when
   checkpoint.h5 is damaged.
3. A write that fails (file-size limit, as on a full disk) ends the run with
   exit status 1 and a message naming the file, and loses no earlier snapshot.
4. Bad parameters are rejected before the run with exit 2, naming the key;
   so is a parameter file without ic.file.
5. A new run into a folder that holds another run's outputs is refused
   (exit 2, naming the folder and --overwrite); with --overwrite the old
   run's files are deleted, and that run stopped and restarted continues
   the new run, not the old one.
6. A stop by SIGTERM exits with status 3; a second SIGINT during the step
   ends the run at once (status 130, no checkpoint); output.extra_times
   outside the run are named in a warning.

usage: test_runs.py VIRIAL_BINARY SOURCE_DIR
"""
import glob
import os
import resource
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
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def virial(*args, **kw):
    return subprocess.run([VIRIAL, *args], capture_output=True, text=True, **kw)


def by_id(group):
    ids = group["ParticleIDs"][:]
    order = np.argsort(ids)
    return {name: group[name][:][order] for name in group}


def same_snapshot(a, b):
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        if fa["Header"].attrs["Time"] != fb["Header"].attrs["Time"]:
            return False
        for g in ("PartType0", "PartType1"):
            if (g in fa) != (g in fb):
                return False
            if g not in fa:
                continue
            for name in fa[g]:
                if not np.array_equal(fa[g][name][:], fb[g][name][:]):
                    print(f"     {g}/{name} differs")
                    return False
    return True


def run_and_stop(args, out_dir, rows):
    """Starts `virial run ARGS --out OUT_DIR`, sends SIGTERM once its
    statistics.txt has more than `rows` lines (or it ended), and returns
    (returncode, stdout)."""
    proc = subprocess.Popen([VIRIAL, "run", *args, "--out", out_dir],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    stats_path = os.path.join(out_dir, "statistics.txt")
    deadline = time.time() + 300
    while time.time() < deadline and proc.poll() is None:
        if os.path.exists(stats_path) and sum(1 for ln in open(stats_path) if ln[:1] != "#") >= rows:
            break
        time.sleep(0.02)
    proc.send_signal(signal.SIGTERM)
    out, _ = proc.communicate(timeout=300)
    return proc.returncode, out


def statistics_rows(path):
    with open(path) as f:
        names = f.readline().lstrip("#").split()
    data = np.loadtxt(path, ndmin=2)
    keep = [k for k, name in enumerate(names) if name != "wall"]  # all but the wall clock
    return data[:, keep]


work = tempfile.mkdtemp(prefix="virial-runs-")
ics = os.path.join(work, "ics.h5")
r = virial("ic", "evrard", "--n", "3000", "--seed", "3", "-o", ics)
check(r.returncode == 0, "virial ic evrard writes ICs")
common = ["--set", f"ic.file={ics}", "--threads", "1"]

# 1. Zero steps: the initial snapshot carries the IC fields unchanged.
out0 = os.path.join(work, "zero")
r = virial("run", PARAMS, *common, "--set", "time.t_end=0", "--set", "output.extra_times=[0.0, 2.5]",
           "--out", out0)
check(r.returncode == 0, "run with t_end = 0 succeeds: " + r.stderr.strip()[-200:])
check("warning: output.extra_times: 0 is not after the start" in r.stdout
      and "2.5 is after time.t_end" in r.stdout,
      "extra times outside the run are named in warnings: " + r.stdout.strip()[:300])
with h5py.File(ics, "r") as fi, h5py.File(os.path.join(out0, "snapshot_0000.h5"), "r") as fs:
    a, b = by_id(fi["PartType0"]), by_id(fs["PartType0"])
    for name in ("Coordinates", "Velocities", "Masses", "ParticleIDs", "InternalEnergy"):
        check(np.array_equal(a[name], b[name]), f"IC -> 0 steps -> snapshot: {name} bit-identical")
    check(np.all(b["Density"] > 0) and np.all(np.isfinite(b["Acceleration"])),
          "snapshot_0000 has densities and accelerations")

# 1b. The snapshot's Entropy units are those of A = P / rho^gamma for the
# run's gamma: L^(3 gamma - 1) M^(1 - gamma) t^-2 (3D).
outg = os.path.join(work, "gamma")
r = virial("run", PARAMS, *common, "--set", "time.t_end=0", "--set", "hydro.gamma=1.4",
           "--out", outg)
check(r.returncode == 0, "run with hydro.gamma = 1.4 succeeds: " + r.stderr.strip()[-200:])
with h5py.File(os.path.join(outg, "snapshot_0000.h5"), "r") as fs:
    at = fs["PartType0/Entropy"].attrs
    got = [float(np.asarray(at[k]).squeeze()) for k in ("U_L exponent", "U_M exponent",
                                                         "U_t exponent")]
    check(np.allclose(got, [3 * 1.4 - 1, 1 - 1.4, -2], rtol=0, atol=1e-12),
          f"snapshot Entropy unit exponents {got} are those of gamma = 1.4")

# 2. SIGTERM and restart.
opts = common + ["--set", "time.t_end=0.6", "--set", "output.interval=0.2"]
ref = os.path.join(work, "ref")
r = virial("run", PARAMS, *opts, "--out", ref)
check(r.returncode == 0, "uninterrupted run succeeds")
cut = os.path.join(work, "cut")
status, out = run_and_stop([PARAMS, *opts], cut, 40)
stats = os.path.join(cut, "statistics.txt")
check(status == 3, f"SIGTERM: run exits with status 3, stopped with a checkpoint (status {status})")
check("checkpoint written" in out, "SIGTERM: says a checkpoint was written")
check(os.path.exists(os.path.join(cut, "restart", "checkpoint.h5")), "SIGTERM: checkpoint exists")
final = "snapshot_0003.h5"
check(not os.path.exists(os.path.join(cut, final)), "SIGTERM came before the end of the run")
r = virial("restart", cut, "--threads", "1")
check(r.returncode == 0, "virial restart continues the run: " + r.stderr.strip()[-200:])
check(os.path.exists(os.path.join(cut, final)), "restarted run reaches t_end")
for snap in sorted(glob.glob(os.path.join(ref, "snapshot_*.h5"))):
    name = os.path.basename(snap)
    check(same_snapshot(snap, os.path.join(cut, name)), f"restart: {name} bit-identical")
a, b = statistics_rows(os.path.join(ref, "statistics.txt")), statistics_rows(stats)
check(a.shape == b.shape and np.array_equal(a, b), "restart: statistics.txt rows identical")

# 2b. A hard kill (SIGKILL, no warning) after wall-clock checkpoints: the
# restart continues from the last complete checkpoint, drops the statistics
# rows logged after it, and still ends bit-identical.
hard = os.path.join(work, "hard")
proc = subprocess.Popen([VIRIAL, "run", PARAMS, *opts, "--set", "output.restart_interval=0.3",
                         "--out", hard], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
hard_stats = os.path.join(hard, "statistics.txt")
checkpoint = os.path.join(hard, "restart", "checkpoint.h5")
deadline = time.time() + 300
while time.time() < deadline and proc.poll() is None:
    if os.path.exists(checkpoint) and sum(1 for _ in open(hard_stats)) > 60:
        break
    time.sleep(0.02)
proc.kill()
proc.wait()
check(not os.path.exists(os.path.join(hard, final)), "SIGKILL came before the end of the run")
r = virial("restart", hard, "--threads", "1")
check(r.returncode == 0, "restart after SIGKILL: " + r.stderr.strip()[-200:])
check(same_snapshot(os.path.join(ref, final), os.path.join(hard, final)),
      "restart after SIGKILL: final snapshot bit-identical")
b = statistics_rows(hard_stats)
check(a.shape == b.shape and np.array_equal(a, b), "restart after SIGKILL: statistics rows identical")
# A damaged checkpoint.h5: the restart continues from checkpoint.prev.h5 and
# says so, naming both files (the last steps are run again, to the same end).
main_ck = os.path.join(hard, "restart", "checkpoint.h5")
with open(main_ck, "r+b") as f:
    f.truncate(os.path.getsize(main_ck) // 3)
r = virial("restart", hard, "--threads", "1")
check(r.returncode == 0 and "warning" in r.stderr and f"'{main_ck}'" in r.stderr
      and os.path.join(hard, "restart", "checkpoint.prev.h5") in r.stderr,
      "restart from a damaged checkpoint.h5 warns, naming both files: " + r.stderr.strip()[-300:])
check(same_snapshot(os.path.join(ref, final), os.path.join(hard, final)),
      "restart from checkpoint.prev.h5: final snapshot bit-identical")

# 2c. A periodic box with gas and dark matter (TreePM with its PM step on
# the time bins: mesh fields and the PM step's ticks live in the checkpoint):
# SIGTERM mid-way and restart end bit-identical too. The cosmological ICs
# are run as a Newtonian box here (no [cosmology]).
pics = os.path.join(work, "periodic.h5")
r = virial("ic", "cosmo", "--grid", "12", "--box", "20", "--omega-b", "0.04", "--seed", "2",
           "-o", pics)
check(r.returncode == 0, "virial ic cosmo writes periodic ICs")
pparams = os.path.join(work, "periodic.toml")
with open(pparams, "w") as f:
    f.write(f'[ic]\nfile = "{pics}"\n[time]\nt_end = 20.0\n[output]\ninterval = 5.0\n'
            "[gravity]\nsoftening = 50.0\n")
pref = os.path.join(work, "pref")
r = virial("run", pparams, "--threads", "1", "--out", pref)
check(r.returncode == 0, "periodic run succeeds: " + r.stderr.strip()[-200:])
pcut = os.path.join(work, "pcut")
run_and_stop([pparams, "--threads", "1"], pcut, 60)
pstats = os.path.join(pcut, "statistics.txt")
check(not os.path.exists(os.path.join(pcut, "snapshot_0004.h5")), "periodic: SIGTERM before the end")
r = virial("restart", pcut, "--threads", "1")
check(r.returncode == 0, "periodic: restart continues: " + r.stderr.strip()[-200:])
for snap in sorted(glob.glob(os.path.join(pref, "snapshot_*.h5"))):
    name = os.path.basename(snap)
    check(same_snapshot(snap, os.path.join(pcut, name)), f"periodic restart: {name} bit-identical")
a2, b2 = statistics_rows(os.path.join(pref, "statistics.txt")), statistics_rows(pstats)
check(a2.shape == b2.shape and np.array_equal(a2, b2), "periodic restart: statistics rows identical")

# 2d. Sink counts across a restart: a cold turbulent sphere (isothermal,
# sinks above 4x its density) forms its first sink at step 64 and 25 by
# t = 1 (1.6 s). Stopped at step ~120 and restarted, the run must end with
# the uninterrupted run's counts (the checkpoint keeps them; before, the
# restarted run counted only its own part).
tics = os.path.join(work, "turbulent.h5")
r = virial("ic", "turbulent-sphere", "--n", "2000", "--seed", "2", "--u", "0.001",
           "--virial-ratio", "0.5", "--mode", "compressive", "-o", tics)
check(r.returncode == 0, "virial ic turbulent-sphere writes ICs")
tparams = os.path.join(work, "sinks.toml")
with open(tparams, "w") as f:
    f.write(f'[ic]\nfile = "{tics}"\n[time]\nt_end = 1.0\nblock_steps = true\n'
            '[output]\ninterval = 0.25\n[hydro]\nenabled = true\neos = "isothermal"\n'
            'sound_speed = 0.02\n[gravity]\nenabled = true\nsoftening = 0.01\n'
            '[sinks]\nenabled = true\ndensity_threshold = 1.0\naccretion_radius = 0.1\n')


def sink_counts(text):
    lines = [ln for ln in text.splitlines() if "sinks formed" in ln]
    return lines[-1] if lines else "(no sink counts)"


sref = os.path.join(work, "sref")
r = virial("run", tparams, "--threads", "1", "--out", sref)
check(r.returncode == 0, "sink run succeeds: " + r.stderr.strip()[-200:])
want = sink_counts(r.stdout)
check("sinks formed" in want, f"sink run forms sinks ({want})")
scut = os.path.join(work, "scut")
run_and_stop([tparams, "--threads", "1"], scut, 120)
check(not os.path.exists(os.path.join(scut, "snapshot_0004.h5")), "sink run: SIGTERM before the end")
r = virial("restart", scut, "--threads", "1")
check(r.returncode == 0, "sink run: restart continues: " + r.stderr.strip()[-200:])
got = sink_counts(r.stdout)
check(got == want, f"sink counts after a restart are the whole run's ({got} vs {want})")
# sinks.txt: the restart cuts the rows after its checkpoint and continues,
# so the file is the uninterrupted run's, row for row.
with open(os.path.join(sref, "sinks.txt")) as f:
    sinks_ref = f.read()
with open(os.path.join(scut, "sinks.txt")) as f:
    sinks_cut = f.read()
check(sinks_ref.count("\n") > 3, "sink run: sinks.txt has rows")
check(sinks_cut == sinks_ref, "sink run: sinks.txt after a restart is the uninterrupted run's")

# 3. A failing write (file-size limit between a snapshot and a checkpoint).
full = os.path.join(work, "full")
snap_size = os.path.getsize(os.path.join(ref, "snapshot_0000.h5"))
limit = int(snap_size * 1.3)


def small_files():
    resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))


r = virial("run", PARAMS, *opts, "--out", full, preexec_fn=small_files)
check(r.returncode == 1, f"failing write: exit status 1 (got {r.returncode})")
check("checkpoint" in r.stderr and full in r.stderr,
      "failing write: message names the file: " + r.stderr.strip()[-300:])
snaps = sorted(glob.glob(os.path.join(full, "snapshot_*.h5")))
check(len(snaps) == 4, f"failing write: all four snapshots before it are kept ({len(snaps)})")
for s in snaps:
    check(same_snapshot(s, os.path.join(ref, os.path.basename(s))), f"failing write: {os.path.basename(s)} intact")
check(not glob.glob(os.path.join(full, "**", "*.tmp"), recursive=True), "failing write: no .tmp left")

# 4. Bad parameters: exit 2 before anything is written.
bad = os.path.join(work, "bad")
for setting, word in (("hydro.gama=1.4", "gama"), ("hydro.n_ngb=abc", "n_ngb"),
                      ("hydro.courant=-1", "courant")):
    r = virial("run", PARAMS, *common, "--set", setting, "--out", bad)
    check(r.returncode == 2 and word in r.stderr, f"bad parameter {setting}: exit 2 naming it")
check(not os.path.exists(os.path.join(bad, "snapshot_0000.h5")), "bad parameters: no output")
no_ic = os.path.join(work, "no_ic.toml")
with open(no_ic, "w") as f:
    f.write("[time]\nt_end = 0.0\n")
r = virial("run", no_ic, "--out", bad)
check(r.returncode == 2 and "ic.file" in r.stderr, "no ic.file: exit 2 naming it: " + r.stderr.strip())

def logged_steps(text, first=None):
    """The data rows of a statistics.txt text (the # header lines skipped):
    their number, or with `first` the first rows themselves."""
    rows = [line for line in text.splitlines() if line and not line.startswith("#")]
    return rows[:first] if first is not None else len(rows)


# 5. A new run into another run's folder. Run A (other ICs) to its end, then
# B (the ICs of `ref`) into the same folder: refused; with --overwrite,
# stopped by SIGTERM and restarted, it ends as `ref` does. Without the
# clearing, A's snapshot_0003 and checkpoint would stay, and a restart before
# B's first checkpoint would continue A.
other = os.path.join(work, "other.h5")
r = virial("ic", "evrard", "--n", "2000", "--seed", "4", "-o", other)
check(r.returncode == 0, "virial ic evrard writes other ICs")
shared = os.path.join(work, "shared")
r = virial("run", PARAMS, "--set", f"ic.file={other}", "--threads", "1", "--set", "time.t_end=0.6",
           "--set", "output.interval=0.2", "--out", shared)
check(r.returncode == 0, "run A succeeds: " + r.stderr.strip()[-200:])
with open(os.path.join(shared, "notes.txt"), "w") as f:
    f.write("not a run's file\n")
r = virial("run", PARAMS, *opts, "--out", shared)
check(r.returncode == 2 and shared in r.stderr and "--overwrite" in r.stderr,
      "run B into A's folder: exit 2 naming the folder and --overwrite: " + r.stderr.strip())
check(os.path.exists(os.path.join(shared, "snapshot_0003.h5")), "refused run B deletes nothing")
with open(os.path.join(shared, "statistics.txt")) as f:
    a_rows = f.read()
proc = subprocess.Popen([VIRIAL, "run", PARAMS, *opts, "--overwrite", "--out", shared],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
shared_stats = os.path.join(shared, "statistics.txt")
deadline = time.time() + 120
while time.time() < deadline and proc.poll() is None:  # until B has logged two steps
    if os.path.exists(shared_stats):
        rows = open(shared_stats).read()
        if logged_steps(rows) > 2 and logged_steps(rows, 3) != logged_steps(a_rows, 3):
            break
    time.sleep(0.01)
proc.send_signal(signal.SIGTERM)
proc.communicate(timeout=120)
check(proc.returncode == 3, f"run B with --overwrite stopped by SIGTERM (status {proc.returncode})")
check(not os.path.exists(os.path.join(shared, "snapshot_0003.h5")),
      "--overwrite: run A's later snapshots are gone")
check(os.path.exists(os.path.join(shared, "notes.txt")), "--overwrite keeps files that are not a run's")
r = virial("restart", shared, "--threads", "1")
check(r.returncode == 0, "restart of run B: " + r.stderr.strip()[-200:])
check(same_snapshot(os.path.join(ref, final), os.path.join(shared, final)),
      "restart of run B continues B (final snapshot bit-identical to B's uninterrupted run)")
b = statistics_rows(os.path.join(shared, "statistics.txt"))
check(a.shape == b.shape and np.array_equal(a, b), "restart of run B: statistics are B's alone")
# Run C (A's ICs) over B's finished run with --overwrite, killed (SIGKILL)
# before its first checkpoint: B's checkpoint is gone with its other files,
# so a restart is refused instead of continuing B.
with open(shared_stats) as f:
    b_rows = f.read()
proc = subprocess.Popen([VIRIAL, "run", PARAMS, "--set", f"ic.file={other}", "--threads", "1",
                         "--set", "time.t_end=0.6", "--overwrite", "--out", shared],
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
deadline = time.time() + 120
while time.time() < deadline and proc.poll() is None:  # until C has logged two steps
    if os.path.exists(shared_stats):
        rows = open(shared_stats).read()
        if logged_steps(rows) > 2 and logged_steps(rows, 3) != logged_steps(b_rows, 3):
            break
    time.sleep(0.01)
proc.kill()
proc.wait()
r = virial("restart", shared, "--threads", "1")
check(r.returncode == 2 and "no readable checkpoint" in r.stderr,
      "run C killed before its first checkpoint: restart refused, not continuing B: "
      + r.stderr.strip()[-200:])

# 6. A second SIGINT while the step runs: the run ends at once, without a
# checkpoint. A global step of 20000 particles takes ~0.3 s on one thread
# (measured), the two signals are 50 ms apart (closer ones may merge into
# one pending signal).
big = os.path.join(work, "big.h5")
r = virial("ic", "evrard", "--n", "20000", "--seed", "1", "-o", big)
check(r.returncode == 0, "virial ic evrard writes 20000 particles")
twice = os.path.join(work, "twice")
proc = subprocess.Popen([VIRIAL, "run", PARAMS, "--set", f"ic.file={big}", "--threads", "1",
                         "--set", "time.block_steps=false", "--out", twice], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
twice_stats = os.path.join(twice, "statistics.txt")
deadline = time.time() + 120
while time.time() < deadline and proc.poll() is None:
    if os.path.exists(twice_stats) and sum(1 for _ in open(twice_stats)) > 2:
        break
    time.sleep(0.01)
proc.send_signal(signal.SIGINT)
time.sleep(0.05)
t0 = time.time()
proc.send_signal(signal.SIGINT)
out, err = proc.communicate(timeout=120)
check(proc.returncode == 130, f"second SIGINT: exit status 130 (got {proc.returncode})")
check("no checkpoint" in err, "second SIGINT: says no checkpoint was written: " + err.strip()[-200:])
check(not os.path.exists(os.path.join(twice, "restart", "checkpoint.h5")),
      "second SIGINT: no checkpoint written")
check(time.time() - t0 < 0.2, f"second SIGINT: ended at once ({time.time() - t0:.2f} s)")

shutil.rmtree(work, ignore_errors=True)
print(f"{len(failures)} failed" if failures else "all run checks passed")
sys.exit(1 if failures else 0)
