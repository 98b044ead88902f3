"""Re-framing a chain in the modified Denavit–Hartenberg convention of Khalil and Kleinfinger (1986).

The joint-space dynamics τ(q, q̇, q̈), M(q), q̈ = FD(q, q̇, τ) do not depend on the frames the
links are described in, only on the joint coordinates q. A URDF's frames may be turned by any
angle, and each dense constant rotation costs up to fifteen operations per 3-vector that
crosses it. `reframe` describes the same arm in new frames N_i, one fixed to each body (N_0 to
the base), chosen so that each joint moves about or along its frame's z axis and the constant
placement of N_i in N_{i−1} is

    C_i = Rot_x(α_i) · Trans(a_i, b_i, 0) · Rot_z(θ_i) · Trans_z(d_i)

(b_i = 0 but for nearly parallel axes, below). Its rotation Rot_x(α_i) Rot_z(θ_i) is folded by
`placement_angle` into Rot_x(α_i) and the joint angle q_i + θ_i for a revolute joint, and
Rot_x(α_i) mixes only the y and z components of a vector (CasADi drops the products by exact 0
and 1): six operations per vector where a dense rotation takes fifteen.

The frames. Body i's URDF joint frame F_i moves by Rot(a_i, q_i) or Trans(a_i q_i) after its
placement (E_i, t_i) in F_{i−1}; its new frame is N_i = F_i X_i for a constant X_i = (R_i, p_i)
with R_i e_z = a_i (z_i along the URDF axis, sign included, so q keeps the URDF's sign and zero)
and, for a revolute joint, p_i on the joint's axis (p_i = o_i a_i). Then Rot(a_i, q) X_i =
X_i Rot_z(q) and Trans(a_i q) X_i = X_i Trans_z(q), so

    N_{i−1}⁻¹ N_i = X_{i−1}⁻¹ (E_i, t_i) X_i · Rot_z(q_i)  (or · Trans_z(q_i)),  C_i = X_{i−1}⁻¹ (E_i, t_i) X_i.

A prismatic joint's axis line may be moved freely; it is kept through F_i's origin. N_i's x
axis x_i and origin O_i follow from axis i and the next axis i + 1 (both fixed in body i):

- skew axes: x_i along their common normal, from axis i towards axis i + 1, and O_i its foot
  on axis i (a_{i+1} > 0 is the distance between the axes, b_{i+1} = 0);
- intersecting axes: x_i = z_i × z_{i+1} normalised, O_i the intersection (a_{i+1} = 0);
- parallel axes (|z_i × z_{i+1}| < `PARALLEL`): O_i where x_{i−1} meets axis i (for the
  first joint, its URDF frame's origin), so that d_i = 0, and x_i along the perpendicular from
  O_i to axis i + 1; when the axes coincide, x_i = x_{i−1} (θ_{i+1} = 0). Nearly parallel axes
  (`SNAP` < |z_i × z_{i+1}| < `PARALLEL`) would put the common normal's foot far away, and
  their d's would cancel in floating point: x_i is then their normal direction z_i × z_{i+1}
  but O_{i+1} the point of axis i + 1 nearest O_i, which leaves a component b_{i+1} along
  Rot_x(α_{i+1}) e_y;
- the last joint: O_n where x_{n−1} meets axis n (d_n = 0) and x_n along the last link's centre
  of mass perpendicular to the axis (as `turn_tip`, its other in-plane component is an exact 0);
- the base: z_0 = z_1, O_0 = O_1, and x_0 along the component of gravity perpendicular to z_1
  (gravity in N_0 then has no y component), or x_0 = x_1 when gravity is along the axis (to
  `COINCIDE`) or the first joint is prismatic (whose θ_1 cannot fold).

Each link's parameters move to its new frame exactly: mass m unchanged, centre of mass
c' = R_iᵀ (c − p_i), inertia about the centre of mass I' = R_iᵀ I R_i; gravity g' = R_0ᵀ g.
Angles whose sine and cosine lie within `SNAP` of 0 and ±1 are snapped to that multiple of π/2,
lengths within `SNAP` of 0 to 0, and axes whose cross product is below `SNAP` taken as exactly
parallel: the round-off of composing the URDF's rotations (the SO-101's parallel wrist axes come
out 4e-15 apart), which moves the dynamics by about as much. Each placement is then rebuilt from
the table (`placement`), so the table is the chain.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .algebra import Vec
from .chain import Chain, LinkParams, inertia_entries
from .fold import placement_angle
from .joints import JointType

SNAP = 1e-14  # sines and cosines this close to 0 or ±1 are snapped, and lengths [m] this close to 0
PARALLEL = 1e-3  # |z_i × z_{i+1}| below which two axes are taken as parallel
# [m] distances below which two lines meet, and the relative size of a perpendicular component
# below which it sets no direction (a direction from a smaller one would be mostly round-off)
COINCIDE = 1e-9
RESIDUAL = 1e-12  # the largest entry of a placement left outside the MDH form (rounding) [1 or m]


@dataclass(frozen=True)
class MdhRow:
    """One joint's modified Denavit–Hartenberg parameters: its placement in the previous joint's
    frame is Rot_x(α) · Trans(a, b, 0) · Rot_z(θ) · Trans_z(d), then the joint moves about or
    along z by q (θ and d are the constant offsets; q is the URDF's coordinate)."""

    joint: str
    type: JointType
    alpha: float  # [rad]
    a: float  # [m]
    theta: float  # [rad]
    d: float  # [m]
    b: float = 0.0  # [m]: 0 but between nearly parallel axes


def cos_sin(angle: float) -> tuple[float, float]:
    """cos and sin, exact for multiples of π/2 (snapped angles)."""
    quarter = angle / (0.5 * math.pi)
    k = round(quarter)
    if quarter == k:
        return ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[k % 4]
    return math.cos(angle), math.sin(angle)


def _angle(s: float, c: float) -> float:
    """atan2(s, c), snapped to the multiple of π/2 within `SNAP` in sine or cosine."""
    r = math.hypot(s, c)
    s, c = s / r, c / r
    for k, (ck, sk) in enumerate(((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))):
        if abs(c - ck) <= SNAP and abs(s - sk) <= SNAP:
            return (k if k < 3 else -1) * 0.5 * math.pi
    return math.atan2(s, c)


Triple = tuple[float, float, float]


def placement(row: MdhRow) -> tuple[tuple[Triple, Triple, Triple], Triple]:
    """The placement (rotation E by rows, translation t) of a table row: E = Rot_x(α) Rot_z(θ),
    t = Rot_x(α) (a, b, 0) + E (0, 0, d) = (a, b cα − d sα, b sα + d cα). E's columns are built
    as `placement_angle` checks them, (c, s cα, s sα), (−s, c cα, c sα), (0, −sα, cα), so that
    it folds θ into the joint angle exactly."""
    ca_, sa = cos_sin(row.alpha)
    c, s = cos_sin(row.theta)
    e = (
        (c + 0.0, -s + 0.0, 0.0),
        (s * ca_ + 0.0, c * ca_ + 0.0, -sa + 0.0),
        (s * sa + 0.0, c * sa + 0.0, ca_ + 0.0),
    )
    t = (row.a + 0.0, row.b * ca_ - row.d * sa + 0.0, row.b * sa + row.d * ca_ + 0.0)
    return e, t


def _unit(v: np.ndarray) -> np.ndarray:
    out: np.ndarray = v / np.linalg.norm(v)
    return out


def _perpendicular(v: np.ndarray, z: np.ndarray) -> np.ndarray:
    """v's component perpendicular to the unit z (exactly so in z's axis for an axis-aligned z)."""
    w = v - float(v @ z) * z
    k = [x for x in range(3) if abs(float(z[x])) == 1.0 and float(np.sum(np.abs(z))) == 1.0]
    if k:
        w = v.copy()
        w[k[0]] = 0.0
    return w


def _any_perpendicular(z: np.ndarray) -> np.ndarray:
    e = np.eye(3)[int(np.argmin(np.abs(z)))]
    return _unit(_perpendicular(e, z))


def _frame(x: np.ndarray, z: np.ndarray) -> np.ndarray:
    """The rotation with columns x, z × x, z (x ⟂ z, both unit)."""
    return np.column_stack([x, np.cross(z, x), z])


def _rotation(e: Sequence[Sequence[float]]) -> np.ndarray:
    return np.array(e, dtype=float)


def reframe(
    chain: Chain, params: Sequence[LinkParams], gravity: Vec
) -> tuple[Chain, list[LinkParams], Vec, tuple[MdhRow, ...]]:
    """The same arm in the modified Denavit–Hartenberg frames of the module's docstring: the
    re-framed chain (every axis (0, 0, 1), each placement `placement` of its table row), its
    links' numeric parameters in the new frames, gravity in the new base frame [m/s²], and the
    table. The joint coordinates, their signs and zeros are the URDF's: τ(q, q̇, q̈), M(q) and
    every joint-space function are unchanged."""
    n = len(chain.joints)
    tip_turned = False
    axes = [_unit(np.array(j.axis, dtype=float)) for j in chain.joints]
    rots = [_rotation(j.rotation) for j in chain.joints]
    trans = [np.array(j.translation, dtype=float) for j in chain.joints]
    g = np.array([float(x) for x in gravity])

    # the base's x candidate: along gravity's component perpendicular to joint 1's axis (F_0 coordinates)
    z1_base = rots[0] @ axes[0]
    g_perp = _perpendicular(g, z1_base)
    x0: np.ndarray | None = None
    if chain.joints[0].type.folds_turns_about_axis and np.linalg.norm(g_perp) > COINCIDE * np.linalg.norm(g):
        x0 = _unit(g_perp)

    origins: list[float] = []  # o_i: O_i = o_i a_i in F_i coordinates
    xs: list[np.ndarray] = []  # x_i in F_i coordinates
    entry = 0.0  # where x_{i−1} meets axis i, along a_i (F_i's origin for the first joint)
    x_prev = None if x0 is None else rots[0].T @ x0
    for i in range(n):
        z = axes[i]
        if x_prev is not None:
            x_prev = _unit(_perpendicular(x_prev, z))
        if i == n - 1:
            c = np.array([float(v) for v in params[i].com]) - entry * z
            c_perp = _perpendicular(c, z)
            tip_turned = chain.joints[i].type.folds_turns_about_axis and float(np.linalg.norm(c_perp)) > COINCIDE
            if tip_turned:
                x = _unit(c_perp)
            else:
                x = x_prev if x_prev is not None else _any_perpendicular(z)
            origins.append(entry)
            xs.append(x)
            break
        p, u = trans[i + 1], rots[i + 1] @ axes[i + 1]  # axis i + 1: through p along u
        normal = np.cross(z, u)
        if np.linalg.norm(normal) >= PARALLEL:  # skew or intersecting: the common normal
            b_ = float(z @ u)
            d1, d2 = float(z @ p), float(u @ p)
            den = 1.0 - b_ * b_
            s, r = (d1 - b_ * d2) / den, (b_ * d1 - d2) / den
            o, foot = s, p + r * u
            gap = foot - s * z
            x = _unit(normal)
            if np.linalg.norm(gap) > COINCIDE and float(gap @ x) < 0.0:
                x = -x
        else:  # parallel: O_i at the entry, x_i towards axis i + 1
            o = entry
            r = float((o * z - p) @ u)
            foot = p + r * u
            gap = _perpendicular(foot - o * z, z)
            if np.linalg.norm(normal) > SNAP:
                x = _unit(normal)
                if float(gap @ x) < 0.0:
                    x = -x
            elif np.linalg.norm(gap) > COINCIDE:
                x = _unit(gap)
            else:
                x = x_prev if x_prev is not None else _any_perpendicular(z)
        origins.append(o)
        xs.append(x)
        # the entry point of axis i + 1 and x_i, in F_{i+1} coordinates
        entry = float((foot - p) @ u)
        x_prev = rots[i + 1].T @ x
    frames = [_frame(xs[i], axes[i]) for i in range(n)]
    points = [origins[i] * axes[i] for i in range(n)]
    z0 = z1_base
    if x0 is None:
        x0 = rots[0] @ xs[0]
    base = _frame(_unit(_perpendicular(x0, z0)), z0)
    base_point = trans[0] + rots[0] @ points[0]

    rows: list[MdhRow] = []
    joints = []
    new_params: list[LinkParams] = []
    for i, jt in enumerate(chain.joints):
        r_prev, p_prev = (base, base_point) if i == 0 else (frames[i - 1], points[i - 1])
        rot = r_prev.T @ rots[i] @ frames[i]
        t = r_prev.T @ (trans[i] + rots[i] @ points[i] - p_prev)
        alpha = _angle(-float(rot[1, 2]), float(rot[2, 2]))
        theta = _angle(-float(rot[0, 1]), float(rot[0, 0]))
        ca_, sa = cos_sin(alpha)
        b = float(t[1]) * ca_ + float(t[2]) * sa
        d = -float(t[1]) * sa + float(t[2]) * ca_
        a, b, d = (0.0 if abs(x) <= SNAP else x for x in (float(t[0]), b, d))
        row = MdhRow(jt.name, jt.type, alpha, a, theta, d, b)
        e, tt = placement(row)
        err = max(float(np.max(np.abs(np.array(e) - rot))), float(np.max(np.abs(np.array(tt) - t))))
        if err > RESIDUAL * max(1.0, float(np.max(np.abs(t)))):
            raise ValueError(f"{chain.source}: joint {jt.name!r}: no MDH placement (residual {err:.3g})")
        rows.append(row)
        joints.append(dataclasses.replace(jt, axis=(0.0, 0.0, 1.0), rotation=e, translation=tt))
        lp = params[i]
        rr = frames[i]
        com = rr.T @ (np.array([float(v) for v in lp.com]) - points[i])
        xx, yy, zz, xy, xz, yz = (float(v) for v in lp.inertia)
        tensor = rr.T @ np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]) @ rr
        new_params.append(
            LinkParams(
                float(lp.mass),
                (float(com[0]), float(com[1]), float(com[2])),
                inertia_entries(tensor.tolist()),
            )
        )
    # the last link's com has no y component by the choice of x_n: make it an exact 0
    last = new_params[-1]
    if tip_turned and abs(float(last.com[1])) <= COINCIDE:
        new_params[-1] = LinkParams(last.mass, (last.com[0], 0.0, last.com[2]), last.inertia)
    gb = base.T @ g
    g_new = tuple(0.0 if abs(float(v)) <= SNAP * float(np.linalg.norm(g)) else float(v) for v in gb)
    out = dataclasses.replace(chain, joints=tuple(joints))
    return out, new_params, g_new, tuple(rows)  # type: ignore[return-value]


def folds(chain: Chain) -> list[bool]:
    """Per joint, whether its placement's turn θ folds into its angle (`placement_angle`)."""
    return [placement_angle(j.axis, j.rotation) is not None for j in chain.joints]
