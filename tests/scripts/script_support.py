"""What the script tests share: the checks they print and count, and the
environment of the runs they start (one OpenMP thread; Open MPI allowed to
oversubscribe the cores and to run as root, as in CI containers). Not a
test itself (CTest runs tests/scripts/test_*.py)."""
import os

ENV = dict(os.environ, OMP_NUM_THREADS="1", OMPI_MCA_rmaps_base_oversubscribe="1",
           OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
failures = []


def check(cond, what):
    """Prints `ok` or `FAIL` and what was checked; a failure is kept in `failures`."""
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def gas_of(paths):
    """PartType0 of the files of one snapshot (a set's pieces), in ID order."""
    import h5py  # here, so that the scripts that read no snapshot need no h5py
    import numpy as np

    fields = {}
    for path in paths:
        with h5py.File(path, "r") as f:
            for name, d in f["PartType0"].items():
                fields.setdefault(name, []).append(d[:])
    fields = {k: np.concatenate(v) for k, v in fields.items()}
    order = np.argsort(fields["ParticleIDs"])
    return {k: v[order] for k, v in fields.items()}
