#!/usr/bin/python3
"""Runs the code of docs/analysis.md: every ```python block, in order, in
one namespace, and every ```sh block (with build/virial replaced by the
binary under test), in a folder holding the runs the page names:
runs/boss-bodenheimer (a short run of examples/boss-bodenheimer with 3000
particles to t = 0.5, snapshots 0000-0002) and runs/cluster (a 2 x 8^3
cosmological box of examples/cluster to z = 1, snapshots 0000-0001).
```bash blocks (set-up and long runs) are not run. A snapshot name
`runs/X/snapshot_NNNN.h5` in a command stands for that snapshot under the
name the run gave it (`.h5` or `.hdf5`). The test fails when a block
raises or exits non-zero, or when a block that should print numbers prints
none.

~10 s wall. usage: test_analysis_docs.py VIRIAL_BINARY SOURCE_DIR
"""
import contextlib
import glob
import io
import os
import re
import shutil
import subprocess
import sys
import tempfile
import traceback

VIRIAL, SRC = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
ENV = dict(os.environ, OMP_NUM_THREADS="1", PYTHONPATH=os.path.join(SRC, "python"))
sys.path.insert(0, os.path.join(SRC, "python"))
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def sh(*args):
    r = subprocess.run([VIRIAL, *args], capture_output=True, text=True, env=ENV, cwd=work)
    if r.returncode != 0:
        print(r.stdout[-1500:], r.stderr[-1500:])
    return r.returncode == 0


def actual_snapshot(match):
    stem = os.path.join(work, match.group(1))
    found = [p for s in (".h5", ".hdf5", ".0.hdf5", ".0.h5") for p in glob.glob(stem + s)]
    return os.path.relpath(found[0], work) if found else match.group(0)


work = tempfile.mkdtemp(prefix="virial-analysis-docs-")
bb, cl = os.path.join(work, "runs", "boss-bodenheimer"), os.path.join(work, "runs", "cluster")
check(sh("ic", "boss-bodenheimer", "--n", "3000", "--seed", "1", "-o", "bb.h5"),
      "ic boss-bodenheimer")
check(sh("run", os.path.join(SRC, "examples", "boss-bodenheimer", "params.toml"), "--set",
         "ic.file=bb.h5", "--set", "time.t_end=0.5", "--set", "output.interval=0.25",
         "--threads", "1", "--out", bb), "a short Boss-Bodenheimer run")
check(sh("ic", "cosmo", "--grid", "8", "--box", "64", "--z-start", "49", "--omega-m", "1",
         "--omega-lambda", "0", "--omega-b", "0.1", "--h", "0.5", "--sigma8", "0.9", "--seed",
         "1", "-o", "cl.h5"), "ic cosmo")
check(sh("run", os.path.join(SRC, "examples", "cluster", "params.toml"), "--set", "ic.file=cl.h5",
         "--set", "time.z_end=1", "--set", "output.redshifts=[1.0]", "--threads", "1",
         "--out", cl), "a small cluster box to z = 1")

text = open(os.path.join(SRC, "docs", "analysis.md")).read()
blocks = re.findall(r"^```(python|sh|bash)\n(.*?)^```", text, flags=re.S | re.M)
check(sum(k == "python" for k, _ in blocks) >= 6 and sum(k == "sh" for k, _ in blocks) >= 2,
      f"docs/analysis.md has {len(blocks)} code blocks")
namespace = {"__name__": "__docs__"}
here = os.getcwd()
os.chdir(work)
for n, (kind, code) in enumerate(blocks):
    first = code.strip().splitlines()[0][:60]
    if kind == "bash":
        continue
    if kind == "sh":
        cmd = re.sub(r"(runs/[\w-]+/snapshot_\d{4})\.h5", actual_snapshot, code)
        cmd = re.sub(r"^build/virial", VIRIAL, cmd, flags=re.M)
        r = subprocess.run(["bash", "-euo", "pipefail", "-c", cmd], capture_output=True,
                           text=True, env=ENV)
        check(r.returncode == 0, f"sh block {n}: {first} {r.stderr.strip()[-300:]}")
        continue
    out = io.StringIO()
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(code, f"docs/analysis.md block {n}", "exec"), namespace)
        ok = True
    except Exception:
        ok = False
        print(traceback.format_exc())
    printed = out.getvalue()
    print("\n".join("     | " + line for line in printed.splitlines()[:6]))
    check(ok and ("print(" not in code or printed.strip()), f"python block {n}: {first}")
os.chdir(here)

# What the blocks computed, by their names on the page.
ns = namespace
check("g/cm" in str(getattr(ns.get("rho"), "units", "")).replace(" ", ""),
      f"rho is in g/cm^3 ({getattr(ns.get('rho'), 'units', None)})")
prof = ns.get("profile")
check(prof is not None and len(prof) == 8 and prof.max() > 1e-20,
      "the radial profile has 8 shells in g/cm^3")
for png in ("column.png", "column_from_python.png", "yt_projection.png"):
    check(os.path.isfile(os.path.join(bb, png)), f"runs/boss-bodenheimer/{png} written")
check(len(ns.get("groups", [])) > 0, "the cluster box has groups")
if failures:
    print(f"{len(failures)} check(s) failed; files in {work}")
    sys.exit(1)
shutil.rmtree(work)
print("all checks passed")
