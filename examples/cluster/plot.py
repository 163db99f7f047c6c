#!/usr/bin/python3
"""Finds the most massive halo of a cluster run at z = 0 (`virial fof`) and
plots its gas density, temperature and entropy profiles and the enclosed
baryon fraction relative to the cosmic value, with the range non-radiative
codes give within R200 (0.85-1.0 of the cosmic value; Frenk et al. 1999,
the Santa Barbara comparison). Prints the baryon fraction within R200.

usage: plot.py RUN_DIR   (writes RUN_DIR/groups.h5 and RUN_DIR/cluster_profiles.png)
"""
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

K_B = 1.380649e-16  # erg/K
M_P = 1.67262192e-24  # g
MU = 0.59  # fully ionised primordial gas
KPC = 3.085678e21  # cm
MSUN = 1.989e33  # g

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import virial  # noqa: E402  (python/virial, docs/analysis.md)


def main(run_dir):
    snap = virial.list_snapshots(run_dir)[-1]
    here = os.path.dirname(os.path.abspath(__file__))
    virial_bin = os.path.join(here, "..", "..", "build", "virial")
    groups = os.path.join(run_dir, "groups.h5")
    subprocess.run([virial_bin, "fof", snap, "-o", groups, "--types", "1"], check=True)
    # Code units as stored (comoving kpc/h, 1e10 Msun/h, km/s); the physical
    # units are applied below by hand (virial.read without physical=False
    # would give them in CGS).
    g = virial.read_groups(groups, physical=False)
    centre, r200, m200 = np.asarray(g.centres[0]), g.r_crit200[0], g.m_crit200[0]
    s = virial.read(snap, physical=False)
    a, box, h = s.header.time, s.header.box_size, s.header.hubble_param
    om, ob = s.header.omega0, float(s.parameters["cosmology:omega_b"])
    xg, mg = np.asarray(s.gas.coordinates), np.asarray(s.gas.masses)
    rho, u = np.asarray(s.gas.densities), np.asarray(s.gas.internal_energies)
    xd, md = np.asarray(s.dark_matter.coordinates), np.asarray(s.dark_matter.masses)

    def radius(x):
        d = x - centre
        d -= box * np.round(d / box)
        return np.sqrt((d * d).sum(axis=1))

    rg, rd = radius(xg), radius(xd)
    f_cosmic = ob / om
    r = np.concatenate([rg, rd])
    m = np.concatenate([mg, md])
    is_gas = np.concatenate([np.ones_like(rg), np.zeros_like(rd)])
    order = np.argsort(r)
    mcum = np.cumsum(m[order])
    gcum = np.cumsum((m * is_gas)[order])
    inside = r[order] <= r200
    fb = gcum[inside][-1] / mcum[inside][-1] / f_cosmic if inside.any() else np.nan
    print(f"most massive halo: M200 = {m200 * 1e10:.3e} Msun/h, R200 = {r200 * a:.1f} kpc/h "
          f"(physical) at z = {1 / a - 1:.2f}")
    print(f"baryon fraction within R200 relative to the cosmic value ({f_cosmic:.3f}): {fb:.3f} "
          "(non-radiative codes: about 0.9, Frenk et al. 1999)")

    # Gas profiles in physical units (h = HubbleParam).
    rho_cgs = rho / a**3 * 1e10 * MSUN * h**2 / KPC**3  # g/cm^3
    temp = (2.0 / 3.0) * u * 1e10 * MU * M_P / K_B  # K (gamma = 5/3)
    n_e = rho_cgs / (1.14 * M_P)  # electrons per cm^3, primordial ionised gas
    entropy = K_B * temp / 1.602e-9 / n_e ** (2.0 / 3.0)  # keV cm^2
    edges = np.logspace(np.log10(0.02 * r200), np.log10(2 * r200), 21)
    mid = np.sqrt(edges[1:] * edges[:-1])
    which = np.digitize(rg, edges) - 1
    prof = {k: np.full(len(mid), np.nan) for k in ("rho", "T", "S")}
    for b in range(len(mid)):
        sel = which == b
        if sel.sum() < 3:
            continue
        shell = 4 / 3 * np.pi * (edges[b + 1] ** 3 - edges[b] ** 3) * a**3 / h**3 * KPC**3
        prof["rho"][b] = mg[sel].sum() * 1e10 * MSUN / h / shell
        prof["T"][b] = np.average(temp[sel], weights=mg[sel])
        prof["S"][b] = np.average(entropy[sel], weights=mg[sel])
    rr = mid / r200
    rin = r[order] / r200
    fenc = gcum / mcum / f_cosmic
    fig, ax = plt.subplots(2, 2, figsize=(10, 8))
    ax[0, 0].loglog(rr, prof["rho"], "o-")
    ax[0, 0].set_ylabel("gas density [g cm$^{-3}$]")
    ax[0, 1].loglog(rr, prof["T"], "o-")
    ax[0, 1].set_ylabel("mass-weighted temperature [K]")
    ax[1, 0].loglog(rr, prof["S"], "o-")
    ax[1, 0].set_ylabel("entropy $kT / n_e^{2/3}$ [keV cm$^2$]")
    ax[1, 1].semilogx(rin[rin > 0.02], fenc[rin > 0.02])
    ax[1, 1].axhspan(0.85, 1.0, color="0.85", label="non-radiative codes at R200 (Frenk et al. 1999)")
    ax[1, 1].axvline(1.0, color="k", lw=0.5)
    ax[1, 1].set_ylim(0, 1.5)
    ax[1, 1].set_ylabel("enclosed baryon fraction / cosmic")
    ax[1, 1].legend(loc="lower right", fontsize=8)
    for x in ax.flat:
        x.set_xlabel("r / R200")
        x.set_xlim(0.02, 3 if x is not ax[1, 1] else 10)
    fig.suptitle(f"most massive halo at z = {1 / a - 1:.2f}: M200 = {m200 * 1e10:.2e} Msun/h, "
                 f"f_b(<R200) / cosmic = {fb:.3f}")
    fig.tight_layout()
    out = os.path.join(run_dir, "cluster_profiles.png")
    fig.savefig(out, dpi=100)
    print("wrote", out)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "runs/cluster")
