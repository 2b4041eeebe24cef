"""MJCF text for the model generators (``model.py``, ``fidelity.py``): numbers written the same
way in both, so a regenerated model file changes only where the model does."""

from __future__ import annotations


def num(x: float) -> str:
    """A number in at most six decimals, no trailing zeros, no negative zero."""
    s = f"{float(x):.6f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def vec(*xs: float) -> str:
    return " ".join(num(x) for x in xs)


def box_inertial(mass: float, pos, half) -> str:
    """The ``<inertial>`` of a solid box of half-extents ``half`` centred at ``pos``."""
    hx, hy, hz = half
    ix = mass * ((2 * hy) ** 2 + (2 * hz) ** 2) / 12.0
    iy = mass * ((2 * hx) ** 2 + (2 * hz) ** 2) / 12.0
    iz = mass * ((2 * hx) ** 2 + (2 * hy) ** 2) / 12.0
    return f'<inertial pos="{vec(*pos)}" mass="{num(mass)}" diaginertia="{vec(ix, iy, iz)}"/>'
