"""The working range of every number in an arm description.

The derivation runs in double precision: it inverts M(q), solves the Lyapunov equation for P,
maximises β(q) and samples the closed loop. Far outside the ranges below those steps overflow,
underflow or meet a matrix that is singular to working precision, and the error would name a
group of fields instead of the one at fault. So each value is checked against its range when the
file is read, and the message names the field, its value and the range.

The ranges span every robot arm we know of with orders of magnitude to spare, from a gram-scale
micro-manipulator (1e-6 kg, 0.1 mm) to a crane (1e6 kg, 1 km).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Bound:
    lo: float  # smallest allowed value
    hi: float  # largest allowed value
    unit: str  # as the messages print it
    zero: bool = False  # 0 is allowed as well (an absent term), below lo

    def describe(self) -> str:
        span = f"[{self.lo:g}, {self.hi:g}] {self.unit}"
        return f"0 or in {span}" if self.zero else f"in {span}"

    def holds(self, x: float) -> bool:
        return (self.zero and x == 0.0) or self.lo <= x <= self.hi


BOUNDS = {
    "mass": Bound(1e-6, 1e6, "[kg]"),
    "length": Bound(1e-4, 1e3, "[m]"),
    "com": Bound(1e-4, 1e3, "[m]", zero=True),
    "inertia": Bound(1e-15, 1e6, "[kg m^2]", zero=True),
    "armature": Bound(0.0, 1e6, "[kg m^2]"),  # a joint's reflected rotor inertia (kg for a prismatic joint)
    "offset": Bound(0.0, 1e3, "[m]"),  # |component| of a URDF joint's or centre of mass's position
    "effort": Bound(1e-6, 1e9, "[N m or N]"),
    "gravity": Bound(0.0, 1e3, "[m/s^2]"),
    "kp": Bound(1e-6, 1e12, "[1/s^2]"),  # eigenvalues of K_p
    "kv": Bound(1e-6, 1e6, "[1/s]"),  # eigenvalues of K_v
    "q": Bound(1e-9, 1e12, "[-]"),  # eigenvalues of Q
    "w": Bound(0.0, 1e6, "[-]"),  # |entry| of W
    "r": Bound(1e-12, 1e12, "[-]"),
    "gamma": Bound(1e-9, 1e9, "[rad, rad/s per N m]"),  # a target γ
    "q_scale": Bound(1e-9, 1e9, "[-]"),
    "period": Bound(1e-9, 1e3, "[s]"),  # a control period
}


def problem(x: float, key: str) -> str | None:
    """None if `x` lies in the range of `key`; else the clause of an error message."""
    rng = BOUNDS[key]
    if rng.holds(x):
        return None
    return f"must be {rng.describe()}, got {x!r}"
