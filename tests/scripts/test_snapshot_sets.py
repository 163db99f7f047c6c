#!/usr/bin/python3
"""Snapshot sets (GADGET's NumFilesPerSnapshot convention) through every
command, as a user who ran on several processes meets them:

1. `mpirun -np 2 virial run` to t_end = the ICs' time writes snapshot_0000
   (densities, forces) as snapshot_0000.0.hdf5 + .1.hdf5; the same run on
   one process writes snapshot_0000.h5. `virial info`, `render --map`, `fof`
   and `forces` give the same answers on the set (named by its stem or its
   first piece) as on the single file, and a one-process `virial run` from
   either ends with the same particles.
2. N-GenIC-style GADGET format-1 ICs in 2 files (ics.0, ics.1 with
   num_files = 2) give the same run as the same particles in one file.
   yt loads the set from its first piece. With output.single_file = true
   the 2-process run writes one snapshot_0000.h5 with the same particles.
3. A set with a piece missing is refused (exit 2) by every command, naming
   the piece.

Skipped (exit 0) when mpirun is missing. ~10 s wall.

usage: test_snapshot_sets.py VIRIAL_BINARY SOURCE_DIR
"""
import os
import shutil
import struct
import subprocess
import sys
import tempfile

import h5py
import numpy as np

VIRIAL, SRC = sys.argv[1], sys.argv[2]
PARAMS = os.path.join(SRC, "examples", "evrard", "params.toml")
MPIRUN = shutil.which("mpirun")
if MPIRUN is None:
    print("skip: no mpirun")
    sys.exit(0)
from script_support import ENV, check, failures  # noqa: E402


def run(np_, *args):
    cmd = [VIRIAL, *args] if np_ == 1 else [MPIRUN, "-np", str(np_), VIRIAL, *args]
    return subprocess.run(cmd, capture_output=True, text=True, env=ENV)


def particles(files, group="PartType0"):
    """Every field of one particle type of the given files, sorted by ID."""
    parts = {}
    for f in files:
        with h5py.File(f, "r") as h:
            for name in h[group]:
                parts.setdefault(name, []).append(h[group][name][:])
    data = {k: np.concatenate(v) for k, v in parts.items()}
    order = np.argsort(data["ParticleIDs"])
    return {k: v[order] for k, v in data.items()}


def info_lines(text):
    """`virial info` output without the file line (the name differs) and the
    line a set adds (`files:`)."""
    return [l for l in text.splitlines() if not l.startswith(("file:", "files:"))]


work = tempfile.mkdtemp(prefix="virial-sets-")
ics = os.path.join(work, "ics.h5")
r = run(1, "ic", "evrard", "--n", "1000", "--seed", "3", "-o", ics)
check(r.returncode == 0, "virial ic evrard writes ICs")
zero = ["--set", "time.t_end=0", "--threads", "1"]
one_dir, two_dir = os.path.join(work, "np1"), os.path.join(work, "np2")
r1 = run(1, "run", PARAMS, "--set", f"ic.file={ics}", *zero, "--out", one_dir)
r2 = run(2, "run", PARAMS, "--set", f"ic.file={ics}", *zero, "--out", two_dir)
check(r1.returncode == 0 and r2.returncode == 0,
      "runs to t = 0 on 1 and 2 processes: " + (r1.stderr + r2.stderr).strip()[-300:])
single = os.path.join(one_dir, "snapshot_0000.h5")
stem = os.path.join(two_dir, "snapshot_0000.h5")
pieces = [os.path.join(two_dir, f"snapshot_0000.{k}.hdf5") for k in (0, 1)]
check(os.path.exists(single) and all(os.path.exists(p) for p in pieces)
      and not os.path.exists(stem),
      "one process writes snapshot_0000.h5, two write snapshot_0000.0.hdf5 and .1.hdf5")
# The two snapshots hold the same state (test_mpi_runs.py: 2 processes are
# bit-identical to one), so each command must answer alike on both.
a, b = particles([single]), particles(pieces)
check(a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a),
      "the set and the single file hold the same particles bit for bit")

# output.single_file: 2 processes gather each snapshot into one file on
# process 0, the same particles as the one-process file.
gathered = os.path.join(work, "np2_single")
r = run(2, "run", PARAMS, "--set", f"ic.file={ics}", *zero, "--set", "output.single_file=true",
        "--out", gathered)
check(r.returncode == 0, "2 processes with output.single_file = true: " + r.stderr.strip()[-200:])
gfile = os.path.join(gathered, "snapshot_0000.h5")
check(os.path.exists(gfile) and not os.path.exists(os.path.join(gathered, "snapshot_0000.0.hdf5")),
      "output.single_file: one file snapshot_0000.h5, no pieces")
if os.path.exists(gfile):
    c = particles([gfile])
    with h5py.File(gfile, "r") as h:
        nf = int(h["Header"].attrs["NumFilesPerSnapshot"])
    check(nf == 1 and a.keys() == c.keys() and all(np.array_equal(a[k], c[k]) for k in a),
          "output.single_file: the one process's particles bit for bit, NumFilesPerSnapshot = 1")

# yt (python3-yt, a dependency of scripts/install-deps) finds the pieces by
# GADGET-4's and SWIFT's template NAME.%(num)i.hdf5 and sees every particle once.
try:
    import yt
    yt.set_log_level(50)
    ds = yt.load(pieces[0])
    n_yt = ds.all_data()["PartType0", "Masses"].size
    check(n_yt == len(a["Masses"]), f"yt.load of the first piece sees the set's {n_yt} gas particles")
except ImportError:
    check(False, "yt is importable (python3-yt)")

# info: the same counts, header, fields (rows summed over the pieces), sums.
ri, rs = run(1, "info", single), run(1, "info", stem)
rp = run(1, "info", pieces[0])
check(ri.returncode == 0 and rs.returncode == 0 and rp.returncode == 0,
      "virial info reads the set by its stem and by its first piece: " + rs.stderr[-200:])
li, ls = info_lines(ri.stdout), info_lines(rs.stdout)
# The format line names the pieces' NumFilesPerSnapshot nowhere; E_pot etc.
# are sums in another order: compare all lines but the energies exactly.
exact = [l for l in li if not l.startswith(("E_", "mass:"))]
check(exact == [l for l in ls if not l.startswith(("E_", "mass:"))],
      "virial info: counts, header and fields identical on the set")
check(info_lines(rp.stdout) == ls, "virial info: the set by its first piece as by its stem")
check("files:       2 (NumFilesPerSnapshot" in rs.stdout, "virial info says the set has 2 files")
check(any(f"PartType0/Coordinates  {len(a['Masses'])} x 3" in l for l in ls),
      "virial info: a dataset's rows summed over the pieces")


def energies(lines):
    return [float(l.split()[1]) for l in lines if l.startswith("E_")]


# Sums over the particles in the set's order (measured: equal to the
# digits printed); 1e-13 allows another summation order.
check(np.allclose(energies(li), energies(ls), rtol=1e-13),
      "virial info: energies as the single file's to round-off")

# render --map: the same map to round-off.
maps = {}
for name, path in (("single", single), ("set", stem)):
    mp = os.path.join(work, f"map_{name}.h5")
    r = run(1, "render", path, "-o", os.path.join(work, f"{name}.png"), "--pixels", "48",
            "--map", mp)
    check(r.returncode == 0, f"virial render of the {name}: " + r.stderr.strip()[-200:])
    with h5py.File(mp, "r") as h:
        maps[name] = h["Map"][:]
# Measured: the maps are equal (max relative difference 0); 1e-12 allows
# deposits summed in another particle order.
check(maps["single"].shape == maps["set"].shape
      and np.allclose(maps["single"], maps["set"], rtol=1e-12, atol=0)
      and maps["set"].max() > 0,
      "virial render --map: the set's map as the single file's to round-off")

# fof: the same groups (gas linked, open box: an absolute linking length
# that finds 7 groups of 3 or more).
groups = {}
for name, path in (("single", single), ("set", pieces[0])):
    out = os.path.join(work, f"fof_{name}.h5")
    r = run(1, "fof", path, "-o", out, "--types", "0", "--linking-length-abs", "0.09",
            "--min-members", "3")
    check(r.returncode == 0, f"virial fof of the {name}: " + r.stderr.strip()[-200:])
    with h5py.File(out, "r") as h:
        lens = h["Group/GroupLen"][:]
        offs = h["Group/GroupOffset"][:]
        ids = h["IDs/ID"][:]
        groups[name] = (lens, sorted(tuple(sorted(ids[o:o + n])) for o, n in zip(offs, lens)),
                        h["Group/GroupMass"][:])
gs, gt = groups["single"], groups["set"]
check(len(gs[0]) > 0 and np.array_equal(gs[0], gt[0]) and gs[1] == gt[1]
      and np.allclose(gs[2], gt[2], rtol=1e-13),
      f"virial fof: {len(gs[0])} groups, identical members and masses on the set")

# forces: the same accelerations and potentials to round-off.
forces = {}
for name, path in (("single", single), ("set", stem)):
    out = os.path.join(work, f"forces_{name}.h5")
    r = run(1, "forces", path, "-o", out, "--threads", "1")
    check(r.returncode == 0, f"virial forces of the {name}: " + r.stderr.strip()[-200:])
    forces[name] = particles([out])
fa, fb = forces["single"], forces["set"]
# Measured: equal (max difference 0); 1e-10 of the largest |a| allows a
# tree built from the particles in another order.
check(np.array_equal(fa["ParticleIDs"], fb["ParticleIDs"])
      and np.allclose(fa["Acceleration"], fb["Acceleration"], rtol=1e-10,
                      atol=1e-10 * np.abs(fa["Acceleration"]).max())
      and np.allclose(fa["Potential"], fb["Potential"], rtol=1e-10),
      "virial forces: accelerations and potentials as on the single file")

# run: one process from the set and from the single file, a few steps.
short = ["--set", "time.t_end=0.05", "--set", "output.interval=0.05", "--threads", "1"]
ends = {}
for name, path in (("single", single), ("set", stem)):
    out = os.path.join(work, f"run_{name}")
    r = run(1, "run", PARAMS, "--set", f"ic.file={path}", *short, "--out", out)
    check(r.returncode == 0, f"virial run from the {name}: " + r.stderr.strip()[-200:])
    ends[name] = particles([os.path.join(out, "snapshot_0001.h5")])
ea, eb = ends["single"], ends["set"]
check(ea.keys() == eb.keys() and all(np.array_equal(ea[k], eb[k]) for k in ea),
      "virial run from the set ends with the particles of the run from the single file, "
      "bit for bit")

# 2. N-GenIC-style GADGET format-1 binaries: the ICs' particles (all gas) in
# one file and in two (num_files = 2, npartTotal the sum), double precision.
with h5py.File(ics, "r") as h:
    g = {k: h["PartType0"][k][:] for k in ("Coordinates", "Velocities", "ParticleIDs",
                                           "Masses", "InternalEnergy")}
    t0 = float(h["Header"].attrs["Time"])


def gadget_file(path, rows, n_total, num_files):
    def block(data):
        return struct.pack("<I", len(data)) + data + struct.pack("<I", len(data))
    n = len(rows)
    head = struct.pack("<6i", n, 0, 0, 0, 0, 0) + struct.pack("<6d", *[0.0] * 6)
    head += struct.pack("<dd", t0, 0.0) + struct.pack("<2i", 0, 0)
    head += struct.pack("<6I", n_total, 0, 0, 0, 0, 0) + struct.pack("<2i", 0, num_files)
    head += struct.pack("<4d", 0.0, 0.0, 0.0, 1.0) + struct.pack("<2i", 0, 0)
    head += struct.pack("<6I", 0, 0, 0, 0, 0, 0) + struct.pack("<i", 0)
    head += b"\0" * (256 - len(head))
    with open(path, "wb") as f:
        f.write(block(head))
        f.write(block(g["Coordinates"][rows].astype("<f8").tobytes()))
        f.write(block(g["Velocities"][rows].astype("<f8").tobytes()))
        f.write(block(g["ParticleIDs"][rows].astype("<u8").tobytes()))
        f.write(block(g["Masses"][rows].astype("<f8").tobytes()))
        f.write(block(g["InternalEnergy"][rows].astype("<f8").tobytes()))


n = len(g["Masses"])
gadget_file(os.path.join(work, "ngenic"), np.arange(n), n, 1)
gadget_file(os.path.join(work, "ngenic2.0"), np.arange(0, 600), n, 2)
gadget_file(os.path.join(work, "ngenic2.1"), np.arange(600, n), n, 2)
runs = {}
for name, path in (("one file", "ngenic"), ("two files", "ngenic2")):
    out = os.path.join(work, f"gadget_{name.replace(' ', '_')}")
    r = run(1, "run", PARAMS, "--set", f"ic.file={os.path.join(work, path)}", *short, "--out", out)
    check(r.returncode == 0, f"virial run from GADGET ICs in {name}: " + r.stderr.strip()[-200:])
    runs[name] = particles([os.path.join(out, "snapshot_0001.h5")])
ra, rb = runs["one file"], runs["two files"]
check(ra.keys() == rb.keys() and all(np.array_equal(ra[k], rb[k]) for k in ra),
      "N-GenIC-style ICs in 2 files give the same run as in 1 file, bit for bit")
r = run(2, "run", PARAMS, "--set", f"ic.file={os.path.join(work, 'ngenic2.0')}", *short,
        "--out", os.path.join(work, "gadget_np2"))
check(r.returncode == 0, "mpirun -np 2 virial run reads the GADGET set: " + r.stderr[-200:])
if r.returncode == 0:
    p2 = particles([os.path.join(work, "gadget_np2", f"snapshot_0001.{k}.hdf5") for k in (0, 1)])
    check(np.array_equal(p2["ParticleIDs"], ra["ParticleIDs"])
          and np.array_equal(p2["Coordinates"], ra["Coordinates"]),
          "the 2-process run from the GADGET set ends as the 1-process run, bit for bit")

# 3. A piece missing: every command refuses, naming it.
os.remove(pieces[1])
for cmd in (["info", stem], ["render", stem, "-o", os.path.join(work, "x.png")],
            ["fof", pieces[0], "-o", os.path.join(work, "x.h5"), "--types", "0",
             "--linking-length-abs", "0.1"],
            ["forces", stem, "-o", os.path.join(work, "y.h5")],
            ["run", PARAMS, "--set", f"ic.file={stem}", *zero, "--out", os.path.join(work, "z")]):
    r = run(1, *cmd)
    check(r.returncode == 2 and "snapshot_0000.1.hdf5' is missing" in r.stderr,
          f"virial {cmd[0]} refuses the incomplete set naming the piece: " + r.stderr.strip()[-160:])
os.remove(os.path.join(work, "ngenic2.1"))
r = run(2, "run", PARAMS, "--set", f"ic.file={os.path.join(work, 'ngenic2')}", *zero,
        "--out", os.path.join(work, "gadget_bad"))
check(r.returncode == 2 and "ngenic2.1' is missing" in r.stderr,
      "mpirun -np 2 virial run refuses the incomplete GADGET set naming the piece")

shutil.rmtree(work, ignore_errors=True)
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all checks passed")
