"""Units of the arrays the package returns: unyt arrays when unyt (Debian's
python3-unyt) is importable, else numpy arrays that carry their unit as a
`units` string (CGS, e.g. "g*cm**-3")."""
from fractions import Fraction

import numpy as np

try:
    import unyt as _unyt
except ImportError:  # plain numpy arrays with a unit string
    _unyt = None

HAVE_UNYT = _unyt is not None


class ArrayWithUnits(np.ndarray):
    """A numpy array with a `units` string (what the package returns without
    unyt, and for code-unit values)."""

    def __new__(cls, values, units):
        obj = np.asarray(values).view(cls)
        obj.units = units
        return obj

    def __array_finalize__(self, obj):
        self.units = getattr(obj, "units", None)

    def __array_wrap__(self, obj, context=None):
        # Reductions (sum, max, ...) give plain numbers, as numpy's own arrays do.
        if obj.ndim == 0:
            return obj[()]
        return super().__array_wrap__(obj, context)


def _power(symbol, exponent):
    e = Fraction(exponent).limit_denominator(1000)
    if e == 0:
        return ""
    if e == 1:
        return symbol
    text = str(e.numerator) if e.denominator == 1 else f"({e.numerator}/{e.denominator})"
    return f"{symbol}**{text}"


def cgs_unit(length, mass, time):
    """The CGS unit string of L^length M^mass t^time ("dimensionless" for none)."""
    parts = [p for p in (_power("g", mass), _power("cm", length), _power("s", time)) if p]
    return "*".join(parts) if parts else "dimensionless"


def with_units(values, units):
    """`values` (already in the unit `units`) as a unyt array when unyt is
    present, else as an ArrayWithUnits."""
    if _unyt is not None:
        return _unyt.unyt_array(values, units)
    return ArrayWithUnits(values, units)


def code_values(values, description):
    """Stored (code-unit) values: always a plain array with a description of
    their unit (unyt cannot name code units of an arbitrary run)."""
    return ArrayWithUnits(values, description)
