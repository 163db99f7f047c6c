#!/usr/bin/python3
"""Compressed snapshots (output.compression = "gzip:N") as h5py sees them:

1. Two runs of zero steps from the same ICs, one with "none" and one with
   "gzip:4", write snapshots whose every dataset is equal bit for bit (same
   dtype, shape and values); the compressed one has gzip level 4 and the
   shuffle filter on every particle dataset and is chunked, the other is
   contiguous and unfiltered.
2. A value that is not none or gzip:1 .. gzip:9 exits 2 naming the key and
   the allowed values, before anything is written.

usage: test_compression.py VIRIAL_BINARY SOURCE_DIR
"""
import glob
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

VIRIAL, SRC = sys.argv[1], sys.argv[2]
PARAMS = os.path.join(SRC, "examples", "evrard", "params.toml")
from script_support import check, failures  # noqa: E402


def virial(*args):
    return subprocess.run([VIRIAL, *args], capture_output=True, text=True,
                          env={**os.environ, "OMP_NUM_THREADS": "1"})


def datasets(f):
    out = {}
    f.visititems(lambda name, obj: out.__setitem__(name, obj)
                 if isinstance(obj, h5py.Dataset) and name.startswith("PartType") else None)
    return out


def main():
    with tempfile.TemporaryDirectory() as d:
        ics = os.path.join(d, "ics.h5")
        r = virial("ic", "evrard", "--n", "2000", "--seed", "5", "-o", ics)
        check(r.returncode == 0, "virial ic evrard: " + r.stderr.strip())
        snaps = {}
        for mode in ("none", "gzip:4"):
            out = os.path.join(d, mode.replace(":", ""))
            r = virial("run", PARAMS, "--set", f"ic.file={ics}", "--set", "time.t_end=0",
                       "--set", f'output.compression="{mode}"', "--threads", "1", "--out", out)
            check(r.returncode == 0, f"run with output.compression = {mode}: "
                  + r.stderr.strip()[-300:])
            found = sorted(glob.glob(os.path.join(out, "snapshot_0000.*")))
            check(len(found) == 1, f"one snapshot 0000 with {mode} ({found})")
            snaps[mode] = found[0] if found else None
        if None in snaps.values():
            sys.exit(1)
        with h5py.File(snaps["none"], "r") as fa, h5py.File(snaps["gzip:4"], "r") as fb:
            a, b = datasets(fa), datasets(fb)
            check(sorted(a) == sorted(b) and len(a) >= 11, f"the same datasets ({sorted(b)})")
            for name in sorted(a):
                x, y = a[name], b[name]
                same = x.dtype == y.dtype and x.shape == y.shape and \
                    np.array_equal(x[()].view(np.uint8), y[()].view(np.uint8))
                check(same, f"{name}: bit-identical ({y.dtype}, {y.shape})")
                check(y.compression == "gzip" and y.compression_opts == 4 and y.shuffle
                      and y.chunks is not None,
                      f"{name}: gzip 4 + shuffle, chunks {y.chunks}")
                check(x.compression is None and not x.shuffle and x.chunks is None,
                      f"{name}: uncompressed without the option")
        for bad in ("gzip:0", "gzip:10", "zlib", "gzip"):
            out = os.path.join(d, "bad")
            r = virial("run", PARAMS, "--set", f"ic.file={ics}", "--set", "time.t_end=0",
                       "--set", f'output.compression="{bad}"', "--out", out)
            msg = r.stderr.strip()
            check(r.returncode == 2 and "output.compression" in msg and "gzip:9" in msg
                  and not os.path.exists(out), f"{bad!r} is refused with exit 2: {msg[:200]}")
    if failures:
        print(f"{len(failures)} failure(s)")
        sys.exit(1)
    print("all compression checks passed")


if __name__ == "__main__":
    main()
