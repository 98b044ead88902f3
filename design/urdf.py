"""Serial chains from URDF files, parsed by Pinocchio (PyPI `pin`).

Pinocchio reads the joint origins (xyz, rpy), axes, inertial frames and limits, and merges fixed
joints into their parents. This module chooses the serial chain an arm file asks for (`base_link`
to `tip_link`, with `locked_joints` held at given values), checks that hinfgen can express every
joint of it, and hands design/ plain numbers: per joint its placement in the parent joint's frame,
its axis, its joint type, its body's inertia and its limits.

Constant rotation entries within `SNAP` of 0 or ±1 are set to exactly that value. A URDF's
rpy of 1.5707963267948966 gives entries like 6e-17 or 2.2e-16 instead of 0; snapping them lets
CasADi drop the products they multiply. `SNAP` is a few units in the last place of 1, so only
such round-off is snapped, never an angle a URDF writes with fewer digits: the UR5's 1.570796325
leaves 1.8e-9 and the Kinova's 3.14159265359 leaves 2e-13, and snapping those would move the
dynamics by about as much (1e-12 relative for the Kinova, above the cross-check's tolerance).
"""

from __future__ import annotations

import hashlib
import math
from pathlib import Path

import numpy as np

from . import bounds
from .spatial.chain import Chain, Joint, inertia_entries
from .spatial.joints import JOINT_TYPES, by_pinocchio_model

__all__ = ["SNAP", "Chain", "Joint", "UrdfError", "load"]

SNAP = 1e-15

# Pinocchio joint models hinfgen does not express, as messages name them (the ones it does
# express are their joint types' `pinocchio_models`, design/spatial/joints.py).
_DESCRIBED = {
    "JointModelFreeFlyer": "floating",
    "JointModelPlanar": "planar",
    "JointModelSpherical": "spherical (ball)",
    "JointModelSphericalZYX": "spherical (ball)",
    "JointModelTranslation": "translation",
    "JointModelMimic": "mimic",
}


class UrdfError(ValueError):
    """A URDF or chain selection hinfgen cannot use; the message names the file and the joint or link."""


def _snap(x: float) -> float:
    for v in (0.0, 1.0, -1.0):
        if abs(x - v) <= SNAP:
            return v
    return float(x)


def _limit(x: float) -> float | None:
    return float(x) if math.isfinite(x) and abs(x) < 1e300 else None


def load(
    path: Path,
    source: str,
    base_link: str | None,
    tip_link: str | None,
    locked: dict[str, float],
    lock_off_chain: bool = False,
) -> Chain:
    """The serial chain `base_link` .. `tip_link` of the URDF at `path` (`source` in messages).
    With `lock_off_chain`, every joint off the root-to-tip path is locked at the neutral
    configuration (0) unless `locked` gives it a value."""
    import pinocchio as pin  # heavy; only URDF arms need it

    if not path.is_file():
        raise UrdfError(f"{source}: no such URDF file")
    try:
        data = path.read_bytes()
        text = data.decode("utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise UrdfError(f"{source}: cannot read the URDF: {err}") from None
    try:
        model = pin.buildModelFromXML(text)
    except (RuntimeError, ValueError) as err:
        first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise UrdfError(f"{source}: not a URDF robot (is it XML with a <robot> element?): {first}") from None

    for j in range(1, model.njoints):
        short = model.joints[j].shortname()
        if by_pinocchio_model(short) is None:
            what = _DESCRIBED.get(short, short)
            kinds = ", ".join(t.urdf_type for t in JOINT_TYPES)
            raise UrdfError(f"{source}: joint {model.names[j]!r} is {what}; hinfgen expresses {kinds} and fixed joints")

    for name, value in sorted(locked.items()):
        if not model.existJointName(name):
            known = ", ".join(model.names[j] for j in range(1, model.njoints))
            raise UrdfError(f"{source}: locked_joints.{name}: no such moving joint; the URDF's are {known}")
        _check_in_range(model, source, f"locked_joints.{name}", model.getJointId(name), value)

    # lock_off_chain: the joints that move no link of the root-to-tip path, at 0 unless given.
    off_chain: list[str] = []
    if lock_off_chain:
        if tip_link is None:
            raise UrdfError(f"{source}: lock_off_chain: needs tip_link, the end of the chain to keep")
        if not model.existBodyName(tip_link):
            raise UrdfError(f"{source}: tip_link: no link {tip_link!r} in the URDF")
        path_joints = set()
        j = int(model.frames[model.getBodyId(tip_link)].parentJoint)
        while j != 0:
            path_joints.add(j)
            j = int(model.parents[j])
        for j in range(1, model.njoints):
            name = str(model.names[j])
            if j not in path_joints and name not in locked:
                _check_in_range(model, source, f"lock_off_chain: joint {name!r} locked at 0", j, 0.0)
                off_chain.append(name)
        locked = {**locked, **{name: 0.0 for name in off_chain}}

    # Locked joints: held at their given values and merged into the bodies around them.
    if locked:
        q_lock = pin.neutral(model)
        ids = []
        for name, value in sorted(locked.items()):
            j = model.getJointId(name)
            found = by_pinocchio_model(model.joints[j].shortname())
            assert found is not None  # every joint was checked above
            entries = found[0].pinocchio_q(value)
            q_lock[model.joints[j].idx_q : model.joints[j].idx_q + len(entries)] = entries
            ids.append(j)
        model = pin.buildReducedModel(model, ids, q_lock)

    def link_frame(name: str, field: str) -> int:
        if not model.existBodyName(name):
            raise UrdfError(f"{source}: {field}: no link {name!r} in the URDF")
        return int(model.getBodyId(name))

    root = next(f.name for f in model.frames if str(f.type) == "BODY")
    base = base_link or root
    if model.frames[link_frame(base, "base_link")].parentJoint != 0:
        moving = model.names[model.frames[link_frame(base, "base_link")].parentJoint]
        raise UrdfError(
            f"{source}: base_link: link {base!r} moves with joint {moving!r}; choose a link fixed to the URDF's root"
        )

    # The chain: the tip link's joint and its ancestors. Without tip_link the tree must be a chain.
    children: dict[int, list[int]] = {}
    for j in range(1, model.njoints):
        children.setdefault(int(model.parents[j]), []).append(j)
    if tip_link is None:
        for _, kids in sorted(children.items()):
            if len(kids) > 1:
                link = _parent_link(model, kids[0])
                names = ", ".join(repr(model.names[k]) for k in kids)
                raise UrdfError(
                    f"{source}: link {link!r} branches into joints {names}; set tip_link to choose the chain "
                    "or lock the other branch's joints (locked_joints)"
                )
        tip_joint = model.njoints - 1
        tip = _body_name(model, tip_joint) if tip_joint else root
    else:
        tip = tip_link
        tip_joint = int(model.frames[link_frame(tip_link, "tip_link")].parentJoint)
        if tip_joint == 0:
            raise UrdfError(f"{source}: tip_link: link {tip_link!r} is fixed to the root; no joint moves it")
    chain = []
    j = tip_joint
    while j != 0:
        chain.append(j)
        j = int(model.parents[j])
    chain.reverse()
    off = sorted(set(range(1, model.njoints)) - set(chain))
    if off:
        names = ", ".join(repr(model.names[k]) for k in off)
        raise UrdfError(
            f"{source}: joints {names} branch off the chain {base!r} .. {tip!r}; lock them (locked_joints) "
            "or choose another tip_link"
        )

    snapped = 0
    joints = []
    for j in chain:
        found = by_pinocchio_model(model.joints[j].shortname())
        assert found is not None  # every joint was checked above
        jtype, k = found
        axis = np.eye(3)[k] if k is not None else np.asarray(model.joints[j].extract().axis, dtype=float)
        axis = axis / np.linalg.norm(axis)
        placement = model.jointPlacements[j]
        rot = np.asarray(placement.rotation, dtype=float)
        snapped_rot = np.vectorize(_snap)(rot)
        snapped += int(np.count_nonzero(snapped_rot != rot))
        body = model.inertias[j]
        link = _body_name(model, j)
        mass = float(body.mass)
        inertia = np.asarray(body.inertia, dtype=float)
        where = f"{source}: link {link!r} (moved by joint {model.names[j]!r})"
        if not mass > 0.0:
            raise UrdfError(f"{where} has no mass: a missing <inertial>?")
        bad = bounds.problem(mass, "mass")
        if bad is not None:
            raise UrdfError(f"{where}: <inertial><mass>: {bad}")
        lams = np.linalg.eigvalsh(0.5 * (inertia + inertia.T))
        lam = float(lams.min())
        if lam <= 0.0:
            raise UrdfError(
                f"{where}: its inertia about the centre of "
                f"mass is not positive definite (smallest eigenvalue {lam:.3g} kg m^2)"
            )
        bad = bounds.problem(float(lams.max()), "inertia")
        if bad is not None:
            raise UrdfError(f"{where}: <inertial><inertia>: its eigenvalues {bad}")
        for what, vec in (
            ("<inertial><origin> xyz", np.asarray(body.lever, dtype=float)),
            (f"joint {model.names[j]!r}'s <origin> xyz", np.asarray(placement.translation, dtype=float)),
        ):
            bad = bounds.problem(float(np.max(np.abs(vec))), "offset")
            if bad is not None:
                raise UrdfError(f"{where}: {what}: each component {bad}")
        iq = model.joints[j].idx_q
        iv = model.joints[j].idx_v
        lo, hi = float(model.lowerPositionLimit[iq]), float(model.upperPositionLimit[iq])
        if not jtype.bounded or not lo < hi:
            lo_l, hi_l = None, None
        else:
            lo_l, hi_l = _limit(lo), _limit(hi)
        vel, eff = float(model.velocityLimit[iv]), float(model.effortLimit[iv])
        joints.append(
            Joint(
                name=str(model.names[j]),
                link=link,
                type=jtype,
                axis=_triple(np.vectorize(_snap)(axis)),
                rotation=tuple(_triple(row) for row in snapped_rot),
                translation=_triple(np.asarray(placement.translation, dtype=float)),
                mass=mass,
                com=_triple(np.asarray(body.lever, dtype=float)),
                inertia=inertia_entries(inertia.tolist()),
                lower=lo_l,
                upper=hi_l,
                velocity=_limit(vel) if vel > 0.0 else None,
                effort=_limit(eff) if eff > 0.0 else None,
                damping=float(model.damping[iv]),
                friction=float(model.friction[iv]),
            )
        )
    return Chain(
        source=source,
        base_link=base,
        tip_link=tip,
        joints=tuple(joints),
        locked=tuple(sorted((k, float(v)) for k, v in locked.items())),
        off_chain=tuple(sorted(off_chain)),
        snapped=snapped,
        sha256=hashlib.sha256(data).hexdigest(),
    )


def _check_in_range(model: object, source: str, field: str, joint: int, value: float) -> None:
    """A locked value must lie in the joint's URDF range (when it declares a non-empty one)."""
    found = by_pinocchio_model(model.joints[joint].shortname())  # type: ignore[attr-defined]
    assert found is not None  # every joint was checked before
    jtype = found[0]
    if not jtype.bounded:
        return
    iq = model.joints[joint].idx_q  # type: ignore[attr-defined]
    lo, hi = float(model.lowerPositionLimit[iq]), float(model.upperPositionLimit[iq])  # type: ignore[attr-defined]
    lo_l, hi_l = _limit(lo), _limit(hi)
    if lo < hi and (lo_l is not None and value < lo_l or hi_l is not None and value > hi_l):
        name = model.names[joint]  # type: ignore[attr-defined]
        shown = f"[{lo_l if lo_l is not None else '-inf'}, {hi_l if hi_l is not None else 'inf'}]"
        raise UrdfError(
            f"{source}: {field}: {value!r} {jtype.unit} is outside joint {name!r}'s range {shown} {jtype.unit}"
        )


def _triple(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]) + 0.0, float(v[1]) + 0.0, float(v[2]) + 0.0)


def _parent_link(model: object, joint: int) -> str:
    """The URDF link a joint hangs from (a fixed child link merged into a body keeps its name here)."""
    frames = model.frames  # type: ignore[attr-defined]
    frame = frames[model.getFrameId(model.names[joint])]  # type: ignore[attr-defined]
    return str(frames[frame.parentFrame].name)


def _body_name(model: object, joint: int) -> str:
    """The URDF link a joint moves: the first body frame attached to it."""
    for f in model.frames:  # type: ignore[attr-defined]
        if f.parentJoint == joint and str(f.type) == "BODY":
            return str(f.name)
    return f"<body of joint {joint}>"
