"""Readers for the other files of virial: group catalogues of `virial fof`
(docs/interface.md §8), maps of `virial render --map` and statistics.txt
(docs/interface.md §4)."""
import os

import h5py
import numpy as np

from .snapshot import Header, _read_units, _text
from .units import cgs_unit, code_values, with_units

# Group dataset -> (attribute, (U_L, U_M, U_t), a-scale, h-scale). Positions
# and R200 are comoving per h, masses per h; GroupVel is already the peculiar
# velocity (docs/interface.md §8), so it has no a-factor.
_GROUP_FIELDS = {
    "GroupLen": ("lengths", None, 0, 0), "GroupOffset": ("offsets", None, 0, 0),
    "GroupMass": ("masses", (0, 1, 0), 0, -1),
    "GroupPos": ("positions", (1, 0, 0), 1, -1),
    "GroupCentre": ("centres", (1, 0, 0), 1, -1),
    "GroupVel": ("velocities", (1, 0, -1), 0, 0),
    "Group_M_Crit200": ("m_crit200", (0, 1, 0), 0, -1),
    "Group_R_Crit200": ("r_crit200", (1, 0, 0), 1, -1),
}


class Groups:
    """A `virial fof` catalogue: `header` (a snapshot Header of the
    catalogue's /Header, plus `ngroups` and `linking_length` as stored),
    `units`, per group `lengths`, `offsets`, `masses`, `positions`,
    `centres`, `velocities` (and `m_crit200`, `r_crit200` with cosmology) in
    physical CGS (physical=False: as stored), `ids` (every member's particle
    ID, group by group) and `members(i)` (the IDs of group i)."""

    def __init__(self, path, physical=True):
        self.path = os.fspath(path)
        with h5py.File(self.path, "r") as f:
            if "Group" not in f or "Header" not in f:
                raise ValueError(f"{self.path}: no /Group or /Header; not a virial fof catalogue")
            self.header = Header(f["Header"].attrs, 1)
            self.header.ngroups = int(np.asarray(f["Header"].attrs["Ngroups"]).reshape(-1)[0])
            self.header.linking_length = float(f["Header"].attrs.get("LinkingLength", 0.0))
            self.units = _read_units(f)
            self.datasets = list(f["Group"])
            for name in self.datasets:
                attr, dims, a_exp, h_exp = _GROUP_FIELDS.get(name, (name.lower(), None, 0, 0))
                setattr(self, attr, self._convert(f["Group"][name][...], dims, a_exp, h_exp,
                                                  physical))
            self.ids = f["IDs/ID"][...] if "IDs" in f else np.zeros(0, dtype=np.uint64)

    def __len__(self):
        return self.header.ngroups

    def members(self, i):
        start = int(self.offsets[i])
        return self.ids[start:start + int(self.lengths[i])]

    def _convert(self, values, dims, a_exp, h_exp, physical):
        if dims is None:
            return values
        if not physical:
            return code_values(values, f"code units: L^{dims[0]} M^{dims[1]} t^{dims[2]}")
        u, hd = self.units, self.header
        factor = u["length_in_cm"] ** dims[0] * u["mass_in_g"] ** dims[1] * \
            u["time_in_s"] ** dims[2]
        if hd.cosmological:
            factor *= hd.scale_factor ** a_exp * hd.hubble_param ** h_exp
        return with_units(values * factor, cgs_unit(*dims))


def read_groups(path, physical=True):
    """The group catalogue GROUPS.h5 written by `virial fof`."""
    return Groups(path, physical=physical)


class Map:
    """A `virial render --map` file: `map` (pixels x pixels, first index
    along the first image axis; transpose it for imshow with origin="lower"),
    `extent` (xmin, xmax, ymin, ymax, the outer pixel edges), `quantity`,
    `units` (the map's unit: "code units" without physical /Units),
    `to_cgs` (Map x to_cgs is the map in cgs, None in code units),
    `extent_cm` (the extent in cm, None in code units) and `attrs` (every
    attribute of the dataset, e.g. Axes, Label, Kind, Time)."""

    def __init__(self, path):
        self.path = os.fspath(path)
        with h5py.File(self.path, "r") as f:
            if "Map" not in f:
                raise ValueError(f"{self.path}: no dataset Map; not a `virial render --map` file")
            d = f["Map"]
            self.map = d[...]
            self.attrs = {k: _text(v) for k, v in d.attrs.items()}
        self.extent = np.asarray(self.attrs.get("Extent", [0, 1, 0, 1]), dtype=float)
        self.quantity = self.attrs.get("Quantity", "")
        self.units = self.attrs.get("Units", None)
        to_cgs = self.attrs.get("ToCGS", None)
        self.to_cgs = float(np.asarray(to_cgs)) if to_cgs is not None else None
        to_cm = self.attrs.get("ExtentToCM", None)  # the factor of the extent's lengths
        self.extent_cm = self.extent * float(np.asarray(to_cm)) if to_cm is not None else None


def read_map(path):
    """The map file MAP.h5 written by `virial render --map MAP.h5`."""
    return Map(path)


def read_statistics(path):
    """statistics.txt as a dict of numpy arrays, one per column, by the
    names of its first '#' line. The unit letters of the '# units:' line,
    when present, are in the result's `units` (a dict column -> letter) and
    its code-unit description (after ';') in `unit_note`."""
    names, letters, note = None, None, ""
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            body = line[1:].strip()
            if body.startswith("units:"):
                text = body[len("units:"):]
                text, _, note = text.partition(";")
                letters = text.split()
            elif names is None:
                names = body.split()
    if names is None:
        raise ValueError(f"{path}: no '#' header line naming the columns")
    data = np.loadtxt(path, ndmin=2)
    if data.size and data.shape[1] != len(names):
        raise ValueError(f"{path}: {data.shape[1]} columns but the header names {len(names)}")
    table = Statistics({n: (data[:, k] if data.size else np.zeros(0))
                        for k, n in enumerate(names)})
    table.units = dict(zip(names, letters)) if letters and len(letters) == len(names) else {}
    table.unit_note = note.strip()
    return table


class Statistics(dict):
    """Columns of statistics.txt by name, with `units` and `unit_note`."""
