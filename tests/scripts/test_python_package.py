#!/usr/bin/python3
"""The Python package python/virial against the files virial writes:

1. virial.read of a one-process run and of the same run on 2 processes (a
   set NAME.0.h5, NAME.1.h5; by its stem, a piece, and renamed NAME.I.hdf5)
   gives the same particles by ID; each field is the stored numbers times
   the /Units factors (and the file's own "Conversion factor to physical
   CGS"); fields are read on first use only; a missing piece or counts that
   do not add up are errors naming the piece; without unyt the arrays carry
   a `units` string.
2. A cosmological run stopped at z = 1 (a = 0.5, h = 0.7): every field
   against the comoving-to-physical factors of docs/interface.md §5 written
   out by hand.
3. virial.yt_load (Debian's python3-yt; this part FAILS when yt is missing):
   gas mass and largest density in g and g/cm^3 equal the file's values
   times the units to 1e-6 for one file, a set and the cosmological file;
   yt sees every particle of a set once.
4. read_groups against `virial fof`'s printed largest group and against the
   member particles' masses in the snapshot; read_statistics against the
   file's header lines; read_map against the map file.

~5 s wall. usage: test_python_package.py VIRIAL_BINARY SOURCE_DIR
"""
import glob
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

VIRIAL, SRC = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
sys.path.insert(0, os.path.join(SRC, "python"))
import virial  # noqa: E402

from script_support import ENV, check, failures  # noqa: E402


def run(*args, np_=1):
    cmd = [VIRIAL, *args] if np_ == 1 else ["mpirun", "-np", str(np_), VIRIAL, *args]
    r = subprocess.run(cmd, capture_output=True, text=True, env=ENV, cwd=work)
    if r.returncode != 0:
        print(r.stdout[-2000:], r.stderr[-2000:])
    return r


def rel(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def written(pattern):
    """The files the run wrote for `pattern` (NAME.h5 or NAME.hdf5 alike)."""
    return sorted(glob.glob(pattern + ".h5") + glob.glob(pattern + ".hdf5"))


def values(q):
    return np.asarray(getattr(q, "v", q))


work = tempfile.mkdtemp(prefix="virial-python-")
# An Evrard cloud in physical units (1e16 cm, 1 Msun, 1 km/s), 2000 particles.
with open(os.path.join(work, "cloud.toml"), "w") as f:
    f.write("""[ic]
file = "ev.h5"
[time]
t_end = 0.05
[output]
interval = 0.05
[units]
length_in_cm = 1e16
mass_in_g = 1.989e33
velocity_in_cm_per_s = 1.0e5
[hydro]
enabled = true
gamma = 1.6666667
n_ngb = 50
[gravity]
enabled = true
softening = 0.04
[tree]
rebuild_fraction = 1e-12
""")
check(run("ic", "evrard", "--n", "2000", "--seed", "5", "-o", "ev.h5").returncode == 0,
      "virial ic evrard")
check(run("run", "cloud.toml", "--threads", "1", "--out", "one").returncode == 0,
      "one-process run")
check(run("run", "cloud.toml", "--threads", "1", "--out", "two", np_=2).returncode == 0,
      "two-process run (mpirun -np 2)")
one_path = written(os.path.join(work, "one", "snapshot_0001"))[0]
two_stem = os.path.join(work, "two", "snapshot_0001")
two_pieces = written(two_stem + ".[01]")
suffix = os.path.splitext(two_pieces[0])[1]  # .h5 or .hdf5, as the writer names pieces
check(len(two_pieces) == 2, f"the 2-process run wrote a set of 2 pieces ({two_pieces})")

# 1. One file against the set.
one = virial.read(one_path)
gas_fields = ["coordinates", "velocities", "masses", "densities", "smoothing_lengths",
              "internal_energies", "entropies", "pressures", "potentials", "accelerations"]
check(one.gas.count == 2008 and len(one.gas.particle_ids) == 2008, "one file: 2008 gas particles")
for name in (two_stem, two_pieces[1], two_stem + suffix):
    s = virial.read(name)
    check(s.files == two_pieces, f"read({os.path.basename(name)}) finds both pieces")
two = virial.read(two_stem)
o1, o2 = np.argsort(one.gas.particle_ids), np.argsort(two.gas.particle_ids)
check(np.array_equal(one.gas.particle_ids[o1], two.gas.particle_ids[o2]),
      "the set holds the one file's particle IDs")
# The two runs are bit-identical (tree rebuilt every step; test_mpi_runs.py).
same = [n for n in gas_fields if np.array_equal(values(getattr(one.gas, n))[o1],
                                                values(getattr(two.gas, n))[o2])]
check(same == gas_fields, f"the set's fields equal the one file's by ID ({len(same)} of "
      f"{len(gas_fields)} identical)")

# The same set named NAME.I.hdf5 (GADGET-4's and SWIFT's suffix).
hdf5_dir = os.path.join(work, "hdf5")
os.mkdir(hdf5_dir)
for i, p in enumerate(two_pieces):
    shutil.copy(p, os.path.join(hdf5_dir, f"snapshot_0001.{i}.hdf5"))
h = virial.read(os.path.join(hdf5_dir, "snapshot_0001"))
check(len(h.files) == 2 and np.array_equal(h.gas.particle_ids, two.gas.particle_ids),
      "a set named NAME.I.hdf5 reads by its stem")
check(virial.list_snapshots(os.path.join(work, "two"))
      == [os.path.join(work, "two", f"snapshot_000{k}.0{suffix}") for k in (0, 1)],
      "list_snapshots gives each set once, by its first piece")

# Fields in CGS = stored numbers x /Units, independently of the package.
# Measured: 0 to 2e-16 (one multiplication); tolerance 1e-15, a few ulps.
with h5py.File(one_path, "r") as f:
    U = f["Units"].attrs
    L, M, T = (float(U[f"Unit {q} in cgs (U_{s})"]) for q, s in
               (("length", "L"), ("mass", "M"), ("time", "t")))
    raw = {k: f["PartType0"][k][...] for k in ("Masses", "Density", "Coordinates", "Velocities")}
    physical_factor = float(f["PartType0/Density"].attrs[
        "Conversion factor to physical CGS (including cosmological corrections)"])
check(rel(one.gas.masses, raw["Masses"] * M) < 1e-15, "masses = Masses x U_M [g]")
check(rel(one.gas.densities, raw["Density"] * M / L**3) < 1e-15,
      "densities = Density x U_M / U_L^3 [g/cm^3]")
check(rel(one.gas.densities, raw["Density"] * physical_factor) < 1e-15,
      "densities = Density x the file's physical CGS factor")
check(rel(one.gas.coordinates, raw["Coordinates"] * L) < 1e-15, "coordinates = x U_L [cm]")
check(rel(one.gas.velocities, raw["Velocities"] * L / T) < 1e-15, "velocities = v U_L / U_t")
check(str(one.gas.densities.units).replace(" ", "") in ("g/cm**3", "g*cm**-3"),
      f"densities are in g/cm^3 ({one.gas.densities.units})")
code = virial.read(one_path, physical=False)
check(np.array_equal(code.gas.densities, raw["Density"]), "physical=False: the stored numbers")

# Temperature with render's default mu (fully ionised, X = 0.76): by hand.
u_cgs = values(one.gas.internal_energies)
t_hand = (5 / 3 - 1) * 4 / (3 + 5 * 0.76) * 1.67262192e-24 * u_cgs / 1.380649e-16
# Measured 0 (same constants); tolerance 1e-6: mu = 1.22 (neutral) is off by 2.
check(rel(one.gas.temperatures, t_hand) < 1e-6, "temperatures = (gamma-1) mu m_p u / k_B")

# Lazy: a field is read when first used, and only that one.
lazy = virial.read(two_stem)
_ = lazy.gas.masses
check(list(lazy.gas._cache) == ["masses"], "only the field asked for is read")

# Incomplete sets are errors naming the piece.
broken = os.path.join(work, "broken")
os.mkdir(broken)
shutil.copy(two_pieces[0], os.path.join(broken, "snapshot_0001.0.h5"))
try:
    virial.read(os.path.join(broken, "snapshot_0001.0.h5"))
    check(False, "a set without its piece 1 is refused")
except FileNotFoundError as e:
    check("snapshot_0001.1.h5" in str(e), f"a missing piece is named: {e}")
shutil.copy(one_path, os.path.join(broken, "snapshot_0001.1.h5"))
with h5py.File(os.path.join(broken, "snapshot_0001.1.h5"), "r+") as f:
    f["Header"].attrs["NumFilesPerSnapshot"] = 2
try:
    virial.read(os.path.join(broken, "snapshot_0001"))
    check(False, "a set whose counts do not add up is refused")
except ValueError as e:
    check("NumPart_Total" in str(e), f"counts that do not add up: {e}")

# Without unyt: numpy arrays with a `units` string.
no_unyt = subprocess.run(
    [sys.executable, "-c", "import sys; sys.modules['unyt'] = None; import virial, numpy; "
     f"s = virial.read({two_stem!r}); d = s.gas.densities; "
     "print(type(d).__name__, d.units, repr(float(numpy.asarray(d).max())))"],
    capture_output=True, text=True, env=dict(ENV, PYTHONPATH=os.path.join(SRC, "python")))
want = repr(float(values(two.gas.densities).max()))
check(no_unyt.stdout.split() == ["ArrayWithUnits", "g*cm**-3", want],
      f"without unyt: {no_unyt.stdout.strip()} {no_unyt.stderr.strip()[-300:]}")

# 2. A cosmological box at z = 1 (a = 0.5), h = 0.7, GADGET units.
check(run("ic", "cosmo", "--grid", "8", "--box", "8", "--z-start", "1.1", "--omega-m", "0.3",
          "--omega-lambda", "0.7", "--omega-b", "0.05", "--h", "0.7", "-o", "cosmo.h5")
      .returncode == 0, "virial ic cosmo at z = 1.1")
check(run("run", os.path.join(SRC, "examples", "cluster", "params.toml"), "--set",
          "ic.file=cosmo.h5", "--set", "time.z_end=1.0", "--set", "output.redshifts=[1.0]",
          "--set", "cosmology.omega_m=0.3", "--set", "cosmology.omega_lambda=0.7",
          "--set", "cosmology.omega_b=0.05", "--set", "cosmology.h=0.7", "--threads", "1",
          "--out", "cosmo").returncode == 0, "cosmological run to z = 1")
cosmo_path = written(os.path.join(work, "cosmo", "snapshot_0001"))[0]
c = virial.read(cosmo_path)
check(abs(c.header.scale_factor - 0.5) < 1e-12 and abs(c.header.redshift - 1) < 1e-12,
      f"header: a = {c.header.scale_factor}, z = {c.header.redshift}")
a, hub = 0.5, 0.7
gam = 1.6666667  # examples/cluster's hydro.gamma
kpc, msun10, kms = 3.085678e21, 1.989e43, 1e5
with h5py.File(cosmo_path, "r") as f:
    for group, ptype in (("PartType0", c.gas), ("PartType1", c.dark_matter)):
        g = f[group]
        # (field, stored dataset, physical = stored x this): docs/interface.md §5.
        by_hand = [("coordinates", "Coordinates", a / hub * kpc),
                   ("velocities", "Velocities", np.sqrt(a) * kms),
                   ("masses", "Masses", msun10 / hub),
                   ("potentials", "Potential", kms**2 / a)]
        if group == "PartType0":
            by_hand += [("smoothing_lengths", "SmoothingLength", a / hub * kpc),
                        ("densities", "Density", a**-3 * hub**2 * msun10 / kpc**3),
                        ("internal_energies", "InternalEnergy", kms**2),
                        ("pressures", "Pressure",  # a^(-3 gamma)
                         a**(-3 * gam) * hub**2 * msun10 / kpc**3 * kms**2),
                        ("entropies", "Entropy",  # adiabatic: physical A; h^(2 - 2 gamma)
                         hub**(2 - 2 * gam) * msun10**(1 - gam) * kpc**(3 * gam - 1)
                         * (kpc / kms)**-2)]
        # Measured 0 to 3e-16 (the package multiplies the powers in another
        # order); tolerance 1e-13. An exponent off by 1/2 (sqrt a) moves 29 %.
        for field, dataset, factor in by_hand:
            err = rel(getattr(ptype, field), g[dataset][...] * factor)
            check(err < 1e-13, f"z = 1 {group} {field} = {dataset} x {factor:.6g} "
                  f"(rel. error {err:.1e})")

# 3. yt (python3-yt): units, sets.
try:
    import yt  # noqa: F401
    have_yt = True
except ImportError:
    have_yt = False
check(have_yt, "yt is importable (python3-yt; scripts/install-deps installs it)")
if have_yt:
    yt.set_log_level(40)
    for path, snap in ((one_path, one), (two_stem, two), (cosmo_path, c)):
        ds = virial.yt_load(path)
        ad = ds.all_data()
        name = os.path.relpath(path, work)
        mass = float(ad["PartType0", "Masses"].sum().to("g"))
        rho = float(ad["PartType0", "Density"].max().to("g/cm**3"))
        with h5py.File(snap.files[0], "r") as f:
            cosmo_f = (a**-3 * hub**2) if snap.header.cosmological else 1.0
            mass_f = 1 / hub if snap.header.cosmological else 1.0
        raw_m = sum(h5py.File(p, "r")["PartType0/Masses"][...].sum() for p in snap.files)
        raw_rho = max(h5py.File(p, "r")["PartType0/Density"][...].max() for p in snap.files)
        um, ul = snap.units["mass_in_g"], snap.units["length_in_cm"]
        # Measured: 4e-16 (mass), 0 to 4e-16 (density); tolerance 1e-6 (the
        # issue's). GADGET's default units (1e10 Msun, kpc) are off by 1e10.
        check(abs(mass / (raw_m * um * mass_f) - 1) < 1e-6,
              f"yt {name}: gas mass {mass:.6e} g = file x units")
        check(abs(rho / (raw_rho * um / ul**3 * cosmo_f) - 1) < 1e-6,
              f"yt {name}: largest density {rho:.6e} g/cm^3 = file x units")
        ids = ad["all", "ParticleIDs"]
        n = int(snap.header.num_part_total.sum())
        check(ids.size == n and np.unique(ids).size == n,
              f"yt {name}: {ids.size} particles, {np.unique(ids).size} distinct, of {n}")
    ds = virial.yt_load(os.path.join(hdf5_dir, "snapshot_0001.1.hdf5"))
    check(ds.all_data()["all", "ParticleIDs"].size == 2008, "yt: a NAME.I.hdf5 set by a piece")

# 4. Groups, statistics, maps.
r = run("fof", cosmo_path, "-o", "groups.h5", "--linking-length", "0.2", "--min-members", "2",
        "--types", "0,1")
check(r.returncode == 0, "virial fof on the cosmological box")
largest = r.stdout.split("largest:")[1].split()  # "8 particles, mass 33.2945 at ..."
groups = virial.read_groups(os.path.join(work, "groups.h5"))
code_groups = virial.read_groups(os.path.join(work, "groups.h5"), physical=False)
check(len(groups) > 0 and int(groups.lengths[0]) == int(largest[0]) and
      abs(float(code_groups.masses[0]) / float(largest[3]) - 1) < 1e-5,
      f"read_groups: largest group {groups.lengths[0]} particles, mass "
      f"{float(code_groups.masses[0]):.6g} (fof printed {largest[0]}, {largest[3]})")
all_ids = np.concatenate([c.gas.particle_ids, c.dark_matter.particle_ids])
all_m = np.concatenate([values(c.gas.masses), values(c.dark_matter.masses)])
worst = 0.0
for i in range(len(groups)):
    member = np.isin(all_ids, groups.members(i))
    worst = max(worst, abs(all_m[member].sum() / float(values(groups.masses)[i]) - 1))
# Measured 2e-16 (sum order); tolerance 1e-12. A group without the h factor: 43 %.
check(worst < 1e-12, f"read_groups: every group's mass [g] = its members' in the snapshot "
      f"(worst {worst:.1e})")
with h5py.File(os.path.join(work, "groups.h5"), "r") as f:
    check(rel(groups.positions, f["Group/GroupPos"][...] * a / hub * kpc) < 1e-15 and
          rel(groups.r_crit200, f["Group/Group_R_Crit200"][...] * a / hub * kpc) < 1e-15,
          "read_groups: positions and R200 in physical cm")

stats = virial.read_statistics(os.path.join(work, "one", "statistics.txt"))
with open(os.path.join(work, "one", "statistics.txt")) as f:
    names = f.readline()[1:].split()
    letters = f.readline()[len("# units:"):].split(";")[0].split()
table = np.loadtxt(os.path.join(work, "one", "statistics.txt"))
check(list(stats) == names and all(np.array_equal(stats[n], table[:, k])
                                   for k, n in enumerate(names)),
      f"read_statistics: {len(names)} columns by name, {len(table)} rows")
check(stats.units.get("E_tot") == "E" and [stats.units[n] for n in names] == letters,
      f"read_statistics: units {stats.units.get('E_tot')} for E_tot, note '{stats.unit_note[:40]}'")

check(run("render", one_path, "-o", "map.png", "--map", "map.h5", "--pixels", "32")
      .returncode == 0, "virial render --map")
m = virial.read_map(os.path.join(work, "map.h5"))
with h5py.File(os.path.join(work, "map.h5"), "r") as f:
    check(np.array_equal(m.map, f["Map"][...]) and m.map.shape == (32, 32) and
          np.array_equal(m.extent, f["Map"].attrs["Extent"]) and m.quantity == "column-density",
          f"read_map: {m.map.shape} map, extent {m.extent}, quantity {m.quantity}")

if failures:
    print(f"{len(failures)} check(s) failed; files in {work}")
    sys.exit(1)
shutil.rmtree(work)
print("all checks passed")
