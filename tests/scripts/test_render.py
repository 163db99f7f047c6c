#!/usr/bin/python3
"""`virial render` as a user drives it, checked with h5py:

1. A uniform periodic box renders to a PNG (a real PNG with the map, colour
   bar and labels around it) and a --map HDF5 file with dataset `Map`
   (pixels x pixels, first index along the first image axis) and attributes
   `Extent` and `Quantity`; its values are rho L.
2. Axis conventions: gas only at x < 0.5 shows up at small first index for
   --axis z and y, and along the second index for --axis x (which shows (y, z)).
3. Many snapshots with an output pattern write one numbered frame each; a
   fixed --range is used as given.
5. With physical /Units the map is labelled in g cm^-2 (19.89 g cm^-2 for
   rho L = 1 in units of 1e16 cm and 1 Msun), its Map stays in code units
   with Units, ToCGS and ExtentToCM; a sink is drawn as a ring centred on its
   pixel, and not with --no-sinks; without /Units the labels are code units.
4. Bad input exits 2 with a message naming the file, field or option: no
   Density, no SmoothingLength, an unknown field, a centre outside the box,
   column density with --slice, several snapshots without a pattern, a bad
   pattern, --log with a non-positive --range, a missing output folder; no
   output file and no temporary file is left behind.

usage: test_render.py VIRIAL_BINARY SOURCE_DIR
"""
import glob
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

VIRIAL = sys.argv[1]
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def virial(*args):
    return subprocess.run([VIRIAL, *args], capture_output=True, text=True,
                          env={**os.environ, "OMP_NUM_THREADS": "1"})


def main():
    with tempfile.TemporaryDirectory() as d:
        box = os.path.join(d, "box.h5")
        r = virial("ic", "uniform", "--n", "4096", "-o", box)
        check(r.returncode == 0, "virial ic uniform: " + r.stderr.strip())

        # 1. PNG and map of a uniform box.
        png, mp = os.path.join(d, "box.png"), os.path.join(d, "box_map.h5")
        r = virial("render", box, "-o", png, "--pixels", "64", "--map", mp)
        check(r.returncode == 0, "render uniform box: " + r.stderr.strip())
        with open(png, "rb") as f:
            head = f.read(24)
        check(head[:8] == b"\x89PNG\r\n\x1a\n", "the image is a PNG")
        width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
        check(width > 64 and height > 64, f"the PNG ({width} x {height}) has room for labels")
        with h5py.File(mp, "r") as f:
            m = f["Map"]
            check(m.shape == (64, 64), f"Map is pixels x pixels ({m.shape})")
            ext = m.attrs["Extent"]
            check(np.allclose(ext, [0, 1, 0, 1]), f"Extent is the box's outer edges ({ext})")
            q = m.attrs["Quantity"]
            q = q.decode() if isinstance(q, bytes) else q
            check(q == "column-density", f"Quantity names the --quantity ({q})")
            # Lattice of 16^3, rho = 1, L = 1: measured rms 1e-3; bound 3 %.
            rms = float(np.sqrt(np.mean((m[:] - 1.0) ** 2)))
            check(rms < 0.03, f"column density of the uniform box is rho L (rms {rms:.1e})")
        check(not glob.glob(os.path.join(d, "*.tmp")), "no temporary files left")

        # Slices and mass-weighted projections run (values checked in test_render).
        r = virial("render", box, "-o", png, "--pixels", "32", "--slice", "--quantity",
                   "density", "--center=0.5,0.5,0.25")
        check(r.returncode == 0, "slice of density: " + r.stderr.strip())
        r = virial("render", box, "-o", png, "--pixels", "32", "--quantity", "InternalEnergy",
                   "--log", "--cmap", "magma", "--axis", "x")
        check(r.returncode == 0, "mass-weighted InternalEnergy, log, magma: " + r.stderr.strip())

        # 2. Axis conventions: squeeze the gas into x < 0.5.
        half = os.path.join(d, "half.h5")
        with h5py.File(box, "r") as src, h5py.File(half, "w") as dst:
            for k in src:
                src.copy(k, dst)
            x = dst["PartType0/Coordinates"][:]
            x[:, 0] *= 0.5
            dst["PartType0/Coordinates"][...] = x
        for axis, index in (("z", 0), ("y", 0), ("x", 1)):
            r = virial("render", half, "-o", png, "--pixels", "20", "--axis", axis, "--map", mp)
            check(r.returncode == 0, f"render --axis {axis}: " + r.stderr.strip())
            with h5py.File(mp, "r") as f:
                m = f["Map"][:]
            if index == 1:
                m = m.T  # --axis x shows (y, z): x is the line of sight, so nothing to see
                check(np.allclose(m, m.mean(), rtol=0.05),
                      "--axis x: x is the line of sight, the map is uniform")
                continue
            lo, hi = m[2:8, :].mean(), m[12:18, :].mean()
            check(lo > 0.5 and hi < 1e-3 * lo,
                  f"--axis {axis}: the first index runs along x (left {lo:.2g}, right {hi:.2g})")

        # 3. Many snapshots, numbered frames, fixed range.
        frames = os.path.join(d, "frames")
        os.mkdir(frames)
        r = virial("render", box, half, "-o", os.path.join(frames, "%04d.png"), "--pixels", "16",
                   "--range", "0.5,1.5")
        check(r.returncode == 0, "two snapshots to frames/%04d.png: " + r.stderr.strip())
        got = sorted(os.listdir(frames))
        check(got == ["0000.png", "0001.png"], f"one frame per snapshot ({got})")
        check("0.5 .. 1.5" in r.stdout, "the fixed --range is used")

        # 5. Physical /Units (1e16 cm, 1 Msun, 1e11 s: the units of `virial ic
        # boss-bodenheimer`) and a sink. By hand rho L = 1 code unit is
        # 1.989e33 g / (1e16 cm)^2 = 19.89 g cm^-2; the Map stays in code units
        # (identical to the map without /Units) with Units, ToCGS, ExtentToCM.
        phys = os.path.join(d, "phys.h5")
        with h5py.File(box, "r") as src, h5py.File(phys, "w") as dst:
            for k in src:
                src.copy(k, dst)
            u = dst["Units"].attrs
            u.modify("Unit length in cgs (U_L)", 1e16)
            u.modify("Unit mass in cgs (U_M)", 1.989e33)
            u.modify("Unit time in cgs (U_t)", 1e11)
            s3 = dst.create_group("PartType3")
            s3["Coordinates"] = np.array([[0.25, 0.75, 0.5]])
            s3["AccretionRadius"] = np.array([0.05])
            s3["Masses"] = np.array([0.01])
            s3["Velocities"] = np.zeros((1, 3))
            s3["ParticleIDs"] = np.array([10 ** 6], dtype=np.uint64)
            for key in ("NumPart_ThisFile", "NumPart_Total"):
                n = dst["Header"].attrs[key].copy()
                n[3] = 1
                dst["Header"].attrs.modify(key, n)
        code_map, phys_map = os.path.join(d, "code_map.h5"), os.path.join(d, "phys_map.h5")
        marked, plain = os.path.join(d, "marked.png"), os.path.join(d, "plain.png")
        r = virial("render", box, "-o", plain, "--pixels", "64", "--map", code_map)
        check(r.returncode == 0, "render without /Units: " + r.stderr.strip())
        r = virial("render", phys, "-o", marked, "--pixels", "64", "--map", phys_map)
        check(r.returncode == 0 and "g cm^-2" in r.stdout and "1 sink/star marks" in r.stdout,
              "render with /Units and a sink: " + r.stdout.strip() + r.stderr.strip())
        with h5py.File(code_map, "r") as fc, h5py.File(phys_map, "r") as fp:
            mc, mp_ = fc["Map"], fp["Map"]
            text = lambda v: v.decode() if isinstance(v, bytes) else v
            check(text(mc.attrs["Units"]) == "code units" and "ToCGS" not in mc.attrs,
                  f"without /Units the map says code units ({dict(mc.attrs)})")
            check(text(mc.attrs["Label"]) == "column density [code units]",
                  f"without /Units the label is unchanged ({text(mc.attrs['Label'])})")
            check(np.array_equal(mc[:], mp_[:]), "Map is in code units with /Units too")
            check(text(mp_.attrs["Units"]) == "g cm^-2", f"Units ({text(mp_.attrs['Units'])})")
            to_cgs, ext_cm = float(mp_.attrs["ToCGS"]), float(mp_.attrs["ExtentToCM"])
            check(abs(to_cgs / 19.89 - 1) < 1e-12, f"ToCGS = M / L^2 = 19.89 ({to_cgs})")
            check(ext_cm == 1e16, f"ExtentToCM = 1e16 ({ext_cm})")
            # Measured mean 19.89 x (1 + 1e-4) (the lattice's ripple); bound 3 %.
            sigma = float(np.mean(mp_[:] * to_cgs))
            check(abs(sigma / 19.89 - 1) < 0.03, f"Sigma = 19.89 g cm^-2 ({sigma:.4g})")
        r = virial("render", phys, "-o", plain, "--pixels", "64", "--no-sinks")
        check(r.returncode == 0 and "marks" not in r.stdout, "--no-sinks: " + r.stdout.strip())
        try:
            from PIL import Image  # python3-pil, a dependency of python3-matplotlib
            a = np.asarray(Image.open(plain).convert("RGB"), dtype=int)
            b = np.asarray(Image.open(marked).convert("RGB"), dtype=int)
            rows, cols = np.nonzero(np.any(a != b, axis=2))
            # The sink at (0.25, 0.75) of a 64-pixel map: u = 16, v = 48; the map's
            # top-left corner is at (66, 31) (5.5 and 2.6 font sizes of 12 pixels).
            cx, cy = 66 + 16, 31 + 64 - 48
            ok = len(rows) > 50 and abs(cols.mean() + 0.5 - cx) < 1 and abs(rows.mean() + 0.5 - cy) < 1
            check(ok, f"the sink's ring is centred on its pixel ({len(rows)} pixels changed, "
                  f"centre {cols.mean() + 0.5 if len(rows) else -1:.1f}, "
                  f"{rows.mean() + 0.5 if len(rows) else -1:.1f}; expected {cx}, {cy})")
        except ImportError as e:
            check(False, f"PIL (python3-pil) is needed to read the PNG back: {e}")

        # 4. Bad input: exit 2, a message naming the culprit, nothing written.
        def strip(name, field):
            path = os.path.join(d, name)
            with h5py.File(box, "r") as src, h5py.File(path, "w") as dst:
                for k in src:
                    src.copy(k, dst)
                del dst["PartType0/" + field]
            return path

        no_rho = strip("no_rho.h5", "Density")
        no_h = strip("no_h.h5", "SmoothingLength")
        out = os.path.join(d, "bad.png")
        cases = [
            ((no_rho, "-o", out), ["no_rho.h5", "Density"]),
            ((no_h, "-o", out), ["no_h.h5", "SmoothingLength"]),
            ((box, "-o", out, "--quantity", "Metallicity"), ["Metallicity", "box.h5"]),
            ((box, "-o", out, "--center=1.5,0.5,0.5"), ["--center", "outside"]),
            ((box, "-o", out, "--center=0.5,-0.1,0.5"), ["--center"]),
            ((box, "-o", out, "--slice"), ["column-density", "--slice"]),
            ((box, half, "-o", out), ["pattern"]),
            ((box, "-o", os.path.join(d, "f%s.png")), ["%s"]),
            ((box, "-o", out, "--log", "--range", "0,1"), ["--range"]),
            ((box, "-o", out, "--range", "1,x"), ["--range"]),
            ((box, "-o", out, "--width", "-1"), ["--width"]),
            ((box, "-o", out, "--cmap", "jet"), ["jet"]),
            ((box, "-o", out, "--kernel", "gauss"), ["gauss", "--kernel"]),
            ((box, "-o", out, "--axis", "w"), ["axis"]),
            ((box, "-o", os.path.join(d, "nowhere", "x.png")), ["nowhere"]),
            ((os.path.join(d, "missing.h5"), "-o", out), ["missing.h5"]),
        ]
        for args, words in cases:
            r = virial("render", *args)
            msg = (r.stderr + r.stdout).strip().replace("\n", " ")
            check(r.returncode == 2 and all(w in msg for w in words),
                  f"exit 2 naming {words}: got {r.returncode}: {msg[:160]}")
        check(not os.path.exists(out), "no picture from bad input")
        check(not glob.glob(os.path.join(d, "*.tmp")), "no temporary files from bad input")

    if failures:
        print(f"{len(failures)} failure(s)")
        sys.exit(1)
    print("all render checks passed")


if __name__ == "__main__":
    main()
