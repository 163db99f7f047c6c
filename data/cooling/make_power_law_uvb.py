#!/usr/bin/env python3
"""Writes uv_background.txt: the photo-ionisation and photo-heating rates of
HI, HeI and HeII in a power-law ionising background, in the seven columns of
the TREECOOL tables GADGET reads (docs/notes/cooling_rates.md).

Model (docs/physics.md §26.3):
  J_nu(z) = J_21 1e-21 F(z) (nu / nu_HI)^-alpha   [erg s^-1 cm^-2 Hz^-1 sr^-1]
  alpha = 1, the redshift shape of Katz, Weinberg & Hernquist (1996):
  F = ((1+z)/3)^3 (z < 2), 1 (2 <= z < 3), 4 / (1+z) (3 <= z <= 6), 0 above z = 6,
  J_21 chosen so that Gamma_HI = 1.0e-12 s^-1 at 2 <= z < 3, the measured
  value of Becker & Bolton (2013, MNRAS 436, 1023: 1.04e-12 at z = 2.4,
  0.79e-12 at z = 3.2).
  Gamma_X = 4 pi int J_nu sigma_X / (h nu) dnu,
  heat_X  = 4 pi int J_nu sigma_X (h nu - h nu_X) / (h nu) dnu,
  with the exact hydrogenic cross-section for HI and HeII and the fit of
  Osterbrock (1989, Table 2.1) for HeI.

Usage: python3 data/cooling/make_power_law_uvb.py > data/cooling/uv_background.txt
"""
import math

H_PLANCK = 6.62607015e-27  # erg s
EV = 1.602176634e-12  # erg
ALPHA = 1.0
GAMMA_HI_TARGET = 1.0e-12  # s^-1 at 2 <= z < 3
Z_START = 6.0

THRESHOLD_EV = {"HI": 13.598434, "HeI": 24.587389, "HeII": 54.417765}


def sigma_hydrogenic(x, charge):
    """Exact hydrogenic ground-state cross-section at nu = x nu_threshold [cm^2]."""
    if x <= 1.0:
        return 6.304e-18 / charge**2 if x == 1.0 else 0.0
    eps = math.sqrt(x - 1.0)
    return (6.304e-18 / charge**2 * x**-4 * math.exp(4.0 - 4.0 * math.atan(eps) / eps)
            / (1.0 - math.exp(-2.0 * math.pi / eps)))


def sigma_HeI(x):
    """Osterbrock's fit a_T [beta x^-s + (1 - beta) x^(-s-1)] [cm^2]."""
    a_t, beta, s = 7.42e-18, 1.66, 2.05
    return a_t * (beta * x**-s + (1.0 - beta) * x**(-s - 1.0)) if x >= 1.0 else 0.0


SIGMA = {"HI": lambda x: sigma_hydrogenic(x, 1.0), "HeI": sigma_HeI,
         "HeII": lambda x: sigma_hydrogenic(x, 2.0)}


def rates_for_unit_J21(species):
    """(Gamma [s^-1], heat [erg s^-1]) for J_21 = 1, F = 1 (Simpson in ln nu)."""
    nu_x = THRESHOLD_EV[species] * EV / H_PLANCK
    nu_hi = THRESHOLD_EV["HI"] * EV / H_PLANCK
    n, ln_max = 4000, math.log(1e4)  # up to 1e4 nu_X: the integrands fall as nu^-(alpha+3)
    gamma = heat = 0.0
    for i in range(n + 1):
        t = ln_max * i / n
        x = math.exp(t)
        nu = x * nu_x
        weight = (1 if i in (0, n) else (4 if i % 2 else 2)) * ln_max / (3 * n)
        j_nu = 1e-21 * (nu / nu_hi) ** -ALPHA
        # dnu = nu dln nu; photons per unit nu: J / (h nu)
        photons = 4.0 * math.pi * j_nu * SIGMA[species](x) / (H_PLANCK * nu) * nu * weight
        gamma += photons
        heat += photons * H_PLANCK * (nu - nu_x)
    return gamma, heat


def shape(z):
    if z < 2.0:
        return ((1.0 + z) / 3.0) ** 3
    if z < 3.0:
        return 1.0
    return 4.0 / (1.0 + z)


def main():
    unit = {s: rates_for_unit_J21(s) for s in ("HI", "HeI", "HeII")}
    j21 = GAMMA_HI_TARGET / unit["HI"][0]
    print("# Power-law UV background (alpha = 1, J_21 = %.4f, KWH96 redshift shape F(z))," % j21)
    print("# written by data/cooling/make_power_law_uvb.py (model: its docstring, docs/physics.md")
    print("# section 26.4). A stand-in, not a published synthesis table. Sources: spectral index")
    print("# and F(z) of Katz, Weinberg & Hernquist 1996 (ApJS 105, 19); Gamma_HI normalised to")
    print("# Becker & Bolton 2013 (MNRAS 436, 1023); cross-sections hydrogenic (HI, HeII) and")
    print("# Osterbrock 1989 Table 2.1 (HeI). Zero above z = %.1f (the last row)." % Z_START)
    print("# Columns (TREECOOL layout): log10(1+z), Gamma_HI, Gamma_HeI, Gamma_HeII [s^-1],")
    print("#   heat_HI, heat_HeI, heat_HeII [erg s^-1] (per atom of the species).")
    step = 0.01
    rows = int(round(math.log10(1.0 + Z_START) / step))
    log_zp1 = [i * step for i in range(rows)] + [math.log10(1.0 + Z_START)]
    for lz in log_zp1:
        f = shape(10.0**lz - 1.0) * j21
        vals = [unit[s][0] * f for s in ("HI", "HeI", "HeII")] + \
               [unit[s][1] * f for s in ("HI", "HeI", "HeII")]
        print("%.4f " % lz + " ".join("%.6e" % v for v in vals))


if __name__ == "__main__":
    main()
