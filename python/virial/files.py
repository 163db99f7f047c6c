"""Which files make up a snapshot: one file, or a set NAME.0.hdf5 ...
NAME.(P-1).hdf5 (also NAME.0.h5 ...) named by any piece or by its stem
NAME, each piece with NumFilesPerSnapshot = P (GADGET's convention)."""
import glob
import os
import re

import h5py
import numpy as np

SUFFIXES = (".hdf5", ".h5")
_PIECE = re.compile(r"^(?P<stem>.*)\.(?P<index>\d+)(?P<suffix>\.hdf5|\.h5)$")


def header_int(attrs, name, default):
    if name not in attrs:
        return default
    return int(np.asarray(attrs[name]).reshape(-1)[0])


def _counts(attrs):
    """NumPart_ThisFile of a piece as 6 Python ints."""
    n = np.zeros(6, dtype=np.int64)
    if "NumPart_ThisFile" in attrs:
        v = np.asarray(attrs["NumPart_ThisFile"], dtype=np.int64).reshape(-1)
        n[: len(v)] = v[:6]
    return n


def total_counts(attrs):
    """NumPart_Total with its high words (GADGET's 64-bit counts)."""
    n = np.zeros(6, dtype=np.int64)
    if "NumPart_Total" in attrs:
        v = np.asarray(attrs["NumPart_Total"], dtype=np.int64).reshape(-1)
        n[: len(v)] = v[:6]
    if "NumPart_Total_HighWord" in attrs:
        hi = np.asarray(attrs["NumPart_Total_HighWord"], dtype=np.int64).reshape(-1)
        n[: len(hi)] += hi[:6] << 32
    return n


def _first_existing(candidates):
    for c in candidates:
        if os.path.isfile(c):
            return c
    return None


def _set_of(stem, suffix, num_files):
    pieces = [f"{stem}.{i}{suffix}" for i in range(num_files)]
    for p in pieces:
        if not os.path.isfile(p):
            raise FileNotFoundError(
                f"{p}: piece of the {num_files}-file snapshot set {stem}{suffix} is missing "
                f"(NumFilesPerSnapshot = {num_files}); copy every piece next to the others")
    return pieces


def snapshot_files(path):
    """The files of the snapshot named by `path` (a file, any piece of a set,
    or a set's stem), in piece order. Raises FileNotFoundError or ValueError
    naming the file when the set is incomplete or its counts do not add up."""
    path = os.fspath(path)
    if os.path.isfile(path):
        with h5py.File(path, "r") as f:
            num_files = header_int(f["Header"].attrs, "NumFilesPerSnapshot", 1) \
                if "Header" in f else 1
        if num_files <= 1:
            return [path]
        m = _PIECE.match(path)
        if not m:
            raise ValueError(
                f"{path}: NumFilesPerSnapshot = {num_files} but the name is not a piece's "
                f"(NAME.I.hdf5 or NAME.I.h5); name the pieces NAME.0.hdf5 ... "
                f"NAME.{num_files - 1}.hdf5")
        pieces = _set_of(m.group("stem"), m.group("suffix"), num_files)
    else:
        stem = path
        for s in SUFFIXES:
            if stem.endswith(s):
                stem = stem[: -len(s)]
        first = _first_existing([f"{stem}.0{s}" for s in SUFFIXES])
        if first is None:
            single = _first_existing([stem + s for s in SUFFIXES])
            if single is not None:
                return snapshot_files(single)
            tried = ", ".join([path] + [f"{stem}.0{s}" for s in SUFFIXES])
            raise FileNotFoundError(f"{path}: no snapshot file or set (tried {tried})")
        return snapshot_files(first)
    _check_counts(pieces)
    return pieces


def _check_counts(pieces):
    with h5py.File(pieces[0], "r") as f:
        total = total_counts(f["Header"].attrs)
    got = np.zeros(6, dtype=np.int64)
    for p in pieces:
        with h5py.File(p, "r") as f:
            got += _counts(f["Header"].attrs)
    if not np.array_equal(got, total):
        raise ValueError(
            f"{pieces[0]}: the {len(pieces)} pieces hold {got.tolist()} particles per type, "
            f"NumPart_Total says {total.tolist()}; a piece is from another snapshot or damaged")


def snapshot_number(path):
    m = re.search(r"_(\d+)(?:\.\d+)?(?:\.hdf5|\.h5)?$", os.path.basename(path))
    return int(m.group(1)) if m else -1


def list_snapshots(run_dir, prefix="snapshot_"):
    """The snapshots of a run folder in order of their number: single files
    as their path, sets as the path of their first piece."""
    found = {}
    for s in SUFFIXES:
        for p in glob.glob(os.path.join(run_dir, f"{prefix}*{s}")):
            m = _PIECE.match(p)
            if m and m.group("index") != "0":
                continue
            key = m.group("stem") if m else p[: -len(s)]
            found.setdefault(key, p)
    return [found[k] for k in sorted(found, key=lambda k: (snapshot_number(k), k))]
