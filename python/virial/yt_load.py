"""virial.yt_load: a snapshot or set as a yt dataset (yt's GadgetHDF5
frontend) in the snapshot's units.

yt's GADGET frontend takes its units only from `unit_base` (its default is
kpc, 1e10 Msun, km/s), so the /Units factors are passed: in yt's
cosmological mode (OmegaLambda != 0) it applies the comoving and per-h
factors itself (cmcm/h, g/h, sqrt(a) velocities), which is virial's
convention; for other cosmological files (Omega0 > 0, OmegaLambda = 0, which
yt treats as not cosmological) the a- and h-factors are folded into the units.
Open boxes (BoxSize = 0) get a bounding box around every particle. yt finds
the pieces of a set by the template NAME.%(num)s.hdf5 of the first piece's
name up to its first dot; sets named otherwise (NAME.0.h5, or a NAME with a
dot) are loaded through a temporary folder of NAME.I.hdf5 links, kept as
long as the dataset (ds.virial_links)."""
import math
import os
import tempfile

import h5py
import numpy as np

from . import files
from .snapshot import Snapshot


def unit_base(snap):
    """yt's unit_base for the snapshot `snap` (a virial.read result)."""
    u, hd = snap.units, snap.header
    length, mass, vel = u["length_in_cm"], u["mass_in_g"], u["velocity_in_cm_per_s"]
    if hd.cosmological and hd.omega_lambda == 0:
        a, h = hd.scale_factor, hd.hubble_param
        return {"length": (length * a / h, "cm"), "mass": (mass / h, "g"),
                "velocity": (vel * math.sqrt(a), "cm/s"), "specific_energy": (vel**2, "cm**2/s**2")}
    return {"UnitLength_in_cm": length, "UnitMass_in_g": mass, "UnitVelocity_in_cm_per_s": vel,
            "UnitEnergy_in_cgs": mass * vel**2}


def bounding_box(snap, margin=0.01):
    """[[xmin, xmax], ...] in code units around every particle, widened by
    `margin` of the largest extent on each side (at least 1 where all
    coordinates are equal, e.g. the unused axes of 1D and 2D files)."""
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for p in snap.files:
        with h5py.File(p, "r") as f:
            for g in f:
                if g.startswith("PartType") and "Coordinates" in f[g]:
                    d = f[g]["Coordinates"]
                    for start in range(0, d.shape[0], 1 << 20):  # 24 MB at a time
                        x = d[start:start + (1 << 20)]
                        lo[: x.shape[1]] = np.minimum(lo[: x.shape[1]], x.min(axis=0))
                        hi[: x.shape[1]] = np.maximum(hi[: x.shape[1]], x.max(axis=0))
    lo, hi = np.where(np.isfinite(lo), lo, 0.0), np.where(np.isfinite(hi), hi, 0.0)
    pad = margin * float(np.max(hi - lo)) or 1.0
    return np.stack([lo - pad, hi + pad], axis=1)


def _yt_name(pieces):
    """A path yt finds the set from (see the module's note) and the
    temporary folder holding links, or None."""
    first = pieces[0]
    if len(pieces) == 1:
        return first, None
    base = os.path.basename(first)
    if base.endswith(".0.hdf5") and base.count(".") == 2:
        return first, None
    links = tempfile.TemporaryDirectory(prefix="virial-yt-")
    for i, p in enumerate(pieces):
        os.symlink(os.path.abspath(p), os.path.join(links.name, f"snapshot.{i}.hdf5"))
    return os.path.join(links.name, "snapshot.0.hdf5"), links


def yt_load(path, **kwargs):
    """yt.load of the snapshot `path` (a file, any piece of a set, or its
    stem) with unit_base from /Units and, for open boxes, a bounding box.
    Other keyword arguments go to yt.load."""
    import yt  # python3-yt; only this function needs it

    snap = Snapshot(path)
    kwargs.setdefault("unit_base", unit_base(snap))
    if not snap.header.periodic:
        kwargs.setdefault("bounding_box", bounding_box(snap))
    name, links = _yt_name(files.snapshot_files(path))
    ds = yt.load(name, **kwargs)
    ds.virial_links = links
    return ds
