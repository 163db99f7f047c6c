"""Gas temperature from the specific internal energy of an ideal gas,
T = (gamma - 1) mu m_p u / k_B (docs/physics.md §21), with the same
defaults as `virial render --quantity temperature`: gamma from the
snapshot's /Parameters hydro:gamma (else 5/3) and the mean molecular weight
of fully ionised primordial gas, mu = 4 / (3 + 5 X) = 0.588 for X = 0.76."""
import numpy as np

from .units import with_units

BOLTZMANN_CGS = 1.380649e-16  # erg/K, exact since the 2019 SI
PROTON_MASS_CGS = 1.67262192e-24  # g, CODATA 2018
HYDROGEN_MASS_FRACTION = 0.76  # primordial X, as GADGET and SWIFT
MU_IONISED = 4.0 / (3.0 + 5.0 * HYDROGEN_MASS_FRACTION)  # 0.5882
MU_NEUTRAL = 4.0 / (1.0 + 3.0 * HYDROGEN_MASS_FRACTION)  # 1.2195


def gamma_of(snapshot):
    try:
        g = float(snapshot.parameters.get("hydro:gamma", ""))
        return g if g > 1 else 5.0 / 3.0
    except ValueError:
        return 5.0 / 3.0


def temperatures(snapshot, gas, mu=MU_IONISED):
    """Temperatures [K] of the gas of `snapshot`; needs physical /Units."""
    if all(snapshot.units[k] == 1.0 for k in ("length_in_cm", "mass_in_g", "time_in_s")):
        raise ValueError(
            f"{snapshot.files[0]}: temperatures in K need physical units, but /Units are all 1 "
            f"(a run in code units); use (gamma - 1) * internal_energies in code units, or run "
            f"with a [units] section")
    if not snapshot.physical:
        raise ValueError("temperatures are given in K only: read the snapshot with physical=True")
    u = gas.internal_energies  # cm^2/s^2
    return with_units(
        (gamma_of(snapshot) - 1.0) * mu * PROTON_MASS_CGS * _plain(u) / BOLTZMANN_CGS, "K")


def _plain(a):
    return np.asarray(getattr(a, "v", a))  # unyt arrays: their values in their unit
