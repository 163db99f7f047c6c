"""Reading the files of virial runs in Python (docs/analysis.md).

    import virial
    snap = virial.read("runs/evrard/snapshot_0010.hdf5")  # a file, a set's piece or stem
    rho = snap.gas.densities                              # g/cm^3, read on first use

numpy and h5py are required; unyt (python3-unyt) gives unyt arrays, else
numpy arrays with a `units` string; yt (python3-yt) is needed only by
yt_load."""
from .catalogues import read_groups, read_map, read_statistics
from .files import list_snapshots, snapshot_files
from .gas_physics import MU_IONISED, MU_NEUTRAL
from .snapshot import read
from .units import HAVE_UNYT
from .yt_load import yt_load

__all__ = ["read", "yt_load", "read_groups", "read_map", "read_statistics", "list_snapshots",
           "snapshot_files", "MU_IONISED", "MU_NEUTRAL", "HAVE_UNYT"]
