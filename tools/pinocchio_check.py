"""The Pinocchio cross-check: every dynamics function design/ derives for a URDF arm, and the
derivatives of the dynamics, against Pinocchio's own algorithms on the same URDF
(computeRNEADerivatives, computeABADerivatives, computeMinverse for the derivatives), at seeded
states within the joint limits; and the recursive derivative algorithm itself against
computeRNEADerivatives.

    python -m tools.pinocchio_check            # the table of worst errors, into docs/pinocchio-check.md

`design/tests/test_pinocchio.py` runs the same comparison with the tolerances in `TOLERANCE`.
Errors are ‖ours − pinocchio‖∞ / (1 + ‖pinocchio‖∞) over all states.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np

from design import config, functions, hinf, spatial
from design.ir import casadi_version
from design.spatial.joints import JointType, by_pinocchio_model

from . import records

URDF_DIR = Path(__file__).resolve().parent.parent / "design" / "arms" / "urdf"
# example-robot-data's robots, as the `pin` wheel's cmeel prefix installs them
ERD = Path(sys.prefix) / "lib" / f"python{sys.version_info[0]}.{sys.version_info[1]}"
ERD = ERD / "site-packages" / "cmeel.prefix" / "share" / "example-robot-data" / "robots"


@dataclass(frozen=True)
class Robot:
    """A test robot: a URDF, joints locked at given values and, for a chain cut from a larger
    robot, the tip link: the chain runs from the URDF's root to `tip`, every joint off that path
    locked (at its `locked` value, else at the middle of its range if the range excludes 0, else
    at 0)."""

    urdf: Path
    locked: dict[str, float] = field(default_factory=dict)
    tip: str | None = None


# Eight test robots of revolute joints (the SO-101 with its gripper joint as the sixth), two more
# for the joint types those lack (the Kinova's continuous joints, and the Panda with one finger
# left free: a prismatic joint in the chain), and serial chains of 6 to 10 joints cut from other
# robots of example-robot-data: humanoid arms with their waist or torso joints, mobile
# manipulators' arms with a prismatic torso, an arm on a quadruped.
ROBOTS: dict[str, Robot] = {
    "ur5": Robot(URDF_DIR / "ur5_robot.urdf"),
    "ur10": Robot(URDF_DIR / "ur10_robot.urdf"),
    "panda": Robot(URDF_DIR / "panda.urdf", {"panda_finger_joint1": 0.02, "panda_finger_joint2": 0.02}),
    "xarm7": Robot(URDF_DIR / "xarm7.urdf"),
    "z1": Robot(URDF_DIR / "z1.urdf"),
    "talos_left_arm": Robot(URDF_DIR / "talos_left_arm.urdf"),
    "double_pendulum": Robot(URDF_DIR / "double_pendulum.urdf"),
    "kinova": Robot(URDF_DIR / "kinova.urdf"),
    "so101": Robot(URDF_DIR / "so101.urdf"),
    "panda_finger": Robot(URDF_DIR / "panda.urdf", {"panda_finger_joint2": 0.02}),
    "romeo_left_arm": Robot(ERD / "romeo_description/urdf/romeo.urdf", tip="l_wrist"),
    "talos_torso_left_arm": Robot(ERD / "talos_data/robots/talos_full_v2.urdf", tip="arm_left_7_link"),
    "tiago_torso_arm": Robot(ERD / "tiago_description/robots/tiago_no_hand.urdf", tip="arm_7_link"),
    "baxter_left_arm": Robot(ERD / "baxter_description/urdf/baxter.urdf", tip="left_wrist"),
    "b1_z1_arm": Robot(ERD / "b1_description/urdf/b1-z1.urdf", tip="link06"),
    "g1_waist_left_arm": Robot(ERD / "g1_description/urdf/g1_29dof_rev_1_0.urdf", tip="left_wrist_yaw_link"),
    "pr2_torso_left_arm": Robot(ERD / "pr2_description/urdf/pr2.urdf", tip="l_wrist_roll_link"),
}
# The test robots cut from a larger robot.
CUT_CHAINS = tuple(k for k, r in ROBOTS.items() if r.tip is not None)
# Chains cut from example-robot-data's robots that only the op-count table measures: a 3-joint leg.
OP_COUNT_ONLY: dict[str, Robot] = {
    "solo12_front_left_leg": Robot(ERD / "solo_description/robots/solo12.urdf", tip="FL_FOOT"),
}

# The tolerances per function (forward dynamics solves with M, so it gets more room).
TOLERANCE = {
    "mass_matrix": 1e-12,
    "gravity": 1e-12,
    "coriolis_vector": 1e-12,
    "inverse_dynamics": 1e-12,
    "forward_dynamics": 1e-10,
    "coriolis_matrix": 1e-12,
    "kinetic_energy": 1e-12,
    "potential_energy": 1e-12,
}
# The nominal model's derivatives (no `_param` twins), against computeRNEADerivatives,
# computeABADerivatives and computeMinverse: ∂FD and M⁻¹ solve with M, as FD does.
DERIVATIVES = {
    "inverse_dynamics_dq": 1e-10,
    "inverse_dynamics_dqd": 1e-10,
    "forward_dynamics_dq": 1e-10,
    "forward_dynamics_dqd": 1e-10,
    "mass_matrix_inverse": 1e-10,
}
# The functions that give in one call what computeRNEADerivatives and computeABADerivatives give:
# their outputs, each against the reference of the function of the same matrix.
FUSED = {
    "inverse_dynamics_derivatives": ("inverse_dynamics_dq", "inverse_dynamics_dqd", "mass_matrix"),
    "forward_dynamics_derivatives": ("forward_dynamics_dq", "forward_dynamics_dqd", "mass_matrix_inverse"),
}
DERIVATIVES |= {f"{f}[{k}]": 1e-10 for f, parts in FUSED.items() for k in range(len(parts))}
# The recursive derivative algorithm itself (design/spatial/rnea_derivatives.py) on the URDF's
# chain as read, whichever candidate the design ships, against computeRNEADerivatives.
ALGORITHMS = {f"rnea_derivatives_{frame}_{x}": 1e-10 for frame in ("joint", "base") for x in ("dq", "dqd")}
STATES = 100
# Rotor inertias [kg m²] on some robots' joints (Pinocchio's `model.armature`); the others have none.
ARMATURE: dict[str, tuple[float, ...]] = {
    "ur5": (0.5, 0.4, 0.3, 0.05, 0.04, 0.03),
    "panda": (0.1, 0.2, 0.1, 0.2, 0.01, 0.02, 0.01),
    "double_pendulum": (0.01, 0.02),
    "so101": (0.0119025,) * 6,  # a 1:345 servo gear, as design/arms/so101.toml
    "panda_finger": (0.1, 0.2, 0.1, 0.2, 0.01, 0.02, 0.01, 0.5),
}


def robot(name: str) -> Robot:
    """A test robot by name (`ROBOTS`, `OP_COUNT_ONLY`)."""
    return ROBOTS[name] if name in ROBOTS else OP_COUNT_ONLY[name]


def locked_joints(name: str) -> dict[str, float]:
    """The joints a test robot locks, and their values [rad or m]: the given ones and, for a
    chain, the joints off its path whose range excludes 0, at their range's middle (the others off
    the path lock at 0)."""
    r = robot(name)
    if r.tip is None:
        return dict(r.locked)
    import pinocchio as pin

    return _off_path_values(pin.buildModelFromUrdf(str(r.urdf)), r.tip) | r.locked


def _off_path_values(model: Any, tip: str) -> dict[str, float]:
    """The joints of `model` off its root-to-`tip` path whose range excludes 0, each at its
    range's middle."""
    on_path = set(_path_joints(model, tip))
    out = {}
    for j in range(1, model.njoints):
        if model.joints[j].nq != 1 or j in on_path:
            continue
        iq = model.joints[j].idx_q
        lo, hi = float(model.lowerPositionLimit[iq]), float(model.upperPositionLimit[iq])
        if lo < hi and not lo <= 0.0 <= hi:
            out[str(model.names[j])] = 0.5 * (lo + hi)
    return out


def _path_joints(model: Any, tip: str) -> list[int]:
    """Pinocchio's joints from the root to link `tip`, root first."""
    path = []
    j = int(model.frames[model.getBodyId(tip)].parentJoint)
    while j != 0:
        path.append(j)
        j = int(model.parents[j])
    return path[::-1]


def arm_file(directory: Path, name: str) -> Path:
    """An arm file for a test robot, written into `directory` (the URDF is named absolutely)."""
    r, locked = robot(name), locked_joints(name)
    lines = [f'name = "{name}"', f'urdf = "{r.urdf.as_posix()}"']
    if r.tip is not None:
        lines += [f'tip_link = "{r.tip}"', "lock_off_chain = true"]
    if name in ARMATURE:
        lines.append(f"armature = {list(ARMATURE[name])}")
    if locked:
        lines.append("[locked_joints]")
        lines.extend(f"{k} = {v!r}" for k, v in locked.items())
    lines += ["[controller]", "kp = 100.0", "kv = 20.0", "q = 50.0"]
    path = directory / f"{name}.toml"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def joint_type(model: Any, j: int) -> JointType:
    """The joint type of Pinocchio's joint j (every joint of a test robot has one)."""
    found = by_pinocchio_model(model.joints[j].shortname())
    assert found is not None, model.names[j]
    return found[0]


def pinocchio_q(model: Any, q: np.ndarray) -> np.ndarray:
    """Pinocchio's configuration for joint coordinates q, as each joint's type spells it."""
    out: list[float] = []
    for j in range(1, model.njoints):
        out.extend(joint_type(model, j).pinocchio_q(float(q[model.joints[j].idx_v])))
    return np.array(out)


def _reduced(model: Any, lock: list[int], values: dict[str, float]) -> Any:
    """`model` with its joints `lock` locked, each at its entry of `values` [rad or m], else at 0."""
    import pinocchio as pin

    if not lock:
        return model
    q = pin.neutral(model)
    for j in lock:
        entries = joint_type(model, j).pinocchio_q(values.get(str(model.names[j]), 0.0))
        q[model.joints[j].idx_q : model.joints[j].idx_q + len(entries)] = entries
    return pin.buildReducedModel(model, lock, q)


def pinocchio_model(name: str) -> Any:
    """Pinocchio's model of a test robot: the URDF with the robot's joints locked (for a chain,
    every joint off its path) and its armature."""
    import pinocchio as pin

    r = robot(name)
    model = pin.buildModelFromUrdf(str(r.urdf))
    if r.tip is None:
        model = _reduced(model, [model.getJointId(k) for k in r.locked], r.locked)
    else:
        on_path = set(_path_joints(model, r.tip))
        lock = [j for j in range(1, model.njoints) if j not in on_path]
        model = _reduced(model, lock, _off_path_values(model, r.tip) | r.locked)
    if name in ARMATURE:
        model.armature[:] = np.array(ARMATURE[name])
    return model


def shipped_model(arm_file: Path, joints: list[str]) -> Any:
    """Pinocchio's model of a shipped URDF arm from its arm file: every URDF joint not among the
    arm's moving `joints` locked at its `[locked_joints]` value (else 0, as `lock_off_chain`
    does), the file's armature and gravity."""
    import tomllib

    import pinocchio as pin

    spec = tomllib.loads(arm_file.read_text(encoding="utf-8"))
    model = pin.buildModelFromUrdf(str(arm_file.parent / spec["urdf"]))
    locked = {k: float(v) for k, v in spec.get("locked_joints", {}).items()}
    model = _reduced(model, [j for j in range(1, model.njoints) if model.names[j] not in joints], locked)
    assert list(model.names)[1:] == joints, f"{arm_file}: Pinocchio's joints differ from the arm's"
    armature = spec.get("armature", {})
    if isinstance(armature, dict):
        armature = [float(armature.get(j, 0.0)) for j in joints]
    model.armature[:] = np.array(armature, dtype=float) if len(armature) else np.zeros(len(joints))
    if "gravity" in spec:
        model.gravity.linear = np.array(spec["gravity"], dtype=float)
    return model


@dataclass
class Result:
    robot: str
    n: int
    errors: dict[str, float]  # function (nominal, and `_param` at perturbed parameters) -> worst error


def check(robot: str, states: int = STATES, seed: int = 8) -> Result:
    import pinocchio as pin

    with tempfile.TemporaryDirectory() as tmp:
        cfg = config.load(arm_file(Path(tmp), robot))
    fs = {s.function.name(): s.function for s in functions.dynamics_functions(cfg)}
    model = pinocchio_model(robot)
    assert cfg.chain is not None and model.nv == cfg.n
    data = model.createData()
    rng = np.random.default_rng(seed)
    n = cfg.n
    lo, hi = hinf.ranges(cfg.limits)
    nominal = functions.nominal_parameters(cfg)
    errors: dict[str, float] = {}

    def record(name: str, ours: Any, ref: Any) -> None:
        o, r = np.asarray(ours, dtype=float).ravel(), np.asarray(ref, dtype=float).ravel()
        err = float(np.max(np.abs(o - r)) / (1.0 + np.max(np.abs(r))))
        errors[name] = max(errors.get(name, 0.0), err)

    def reference(m: Any, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, tau: np.ndarray) -> dict[str, Any]:
        d = m.createData()
        x = pinocchio_q(m, q)
        crba = np.array(pin.crba(m, d, x))
        g = np.array(pin.computeGeneralizedGravity(m, d, x))
        return {
            "mass_matrix": np.triu(crba) + np.triu(crba, 1).T,  # crba fills the upper triangle
            "gravity": g,
            "coriolis_vector": np.array(pin.nonLinearEffects(m, d, x, qd)) - g,
            "inverse_dynamics": np.array(pin.rnea(m, d, x, qd, qdd)),
            "forward_dynamics": np.array(pin.aba(m, d, x, qd, tau)),
            "coriolis_matrix": np.array(pin.computeCoriolisMatrix(m, d, x, qd)),
            "kinetic_energy": pin.computeKineticEnergy(m, d, x, qd),
            "potential_energy": pin.computePotentialEnergy(m, d, x),
        }

    def derivatives(m: Any, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, tau: np.ndarray) -> dict[str, Any]:
        d = m.createData()
        x = pinocchio_q(m, q)
        # copies at once: the results are views of `d`, and computeABADerivatives overwrites d.dtau_dq
        did_dq, did_dqd = (np.array(a) for a in pin.computeRNEADerivatives(m, d, x, qd, qdd)[:2])
        dfd_dq, dfd_dqd = (np.array(a) for a in pin.computeABADerivatives(m, d, x, qd, tau)[:2])
        minv = np.array(pin.computeMinverse(m, d, x))
        return {
            "inverse_dynamics_dq": did_dq,
            "inverse_dynamics_dqd": did_dqd,
            "forward_dynamics_dq": dfd_dq,
            "forward_dynamics_dqd": dfd_dqd,
            "mass_matrix_inverse": np.triu(minv) + np.triu(minv, 1).T,  # the upper triangle is Pinocchio's
        }

    def call(f: ca.Function, args: dict[str, Any]) -> Any:
        return np.array(f.call({k: ca.DM(v) for k, v in args.items() if k in f.name_in()})[f.name_out(0)])

    xs = [ca.SX.sym(name, n) for name in ("q", "qd", "qdd")]
    frames: tuple[spatial.Frame, ...] = ("joint", "base")
    outs = [
        spatial.rnea_derivatives(cfg.chain, spatial.nominal(cfg.chain), xs[0], xs[1], xs[2], cfg.gravity_vector, f)
        for f in frames
    ]
    cm = ca.Function("rnea_derivatives", xs, [e for pair in outs for e in pair])

    perturbed = model.copy()
    for _ in range(states):
        q = rng.uniform(lo, hi)
        qd, qdd = rng.normal(0.0, 2.0, n), rng.normal(0.0, 5.0, n)
        tau = np.array(pin.rnea(model, data, pinocchio_q(model, q), qd, rng.normal(0.0, 5.0, n)))
        args = {"q": q, "qd": qd, "qdd": qdd, "tau": tau}
        ref = reference(model, q, qd, qdd, tau)
        for name in TOLERANCE:
            record(name, call(fs[name], args), ref[name])
        ref |= derivatives(model, q, qd, qdd, tau)
        for name in DERIVATIVES:
            if name in fs:
                record(name, call(fs[name], args), ref[name])
        for name, parts in FUSED.items():
            f = fs[name]
            res = f.call({k: ca.DM(v) for k, v in args.items() if k in f.name_in()})
            for k, part in enumerate(parts):
                record(f"{name}[{k}]", np.array(res[f.name_out(k)]), ref[part])
        values = cm(q, qd, qdd)
        for k, frame in enumerate(frames):
            record(f"rnea_derivatives_{frame}_dq", values[2 * k], ref["inverse_dynamics_dq"])
            record(f"rnea_derivatives_{frame}_dqd", values[2 * k + 1], ref["inverse_dynamics_dqd"])
        # A plant that differs from the URDF: masses, centres of mass and inertias changed.
        mass = nominal["mass"] * rng.uniform(0.5, 1.5, (n, 1))
        com = nominal["com"] + rng.uniform(-0.02, 0.02, (n, 3))
        inertia = nominal["inertia"] * rng.uniform(0.5, 1.5, (n, 1))
        armature = nominal["armature"] * rng.uniform(0.5, 1.5, (n, 1)) + rng.uniform(0.0, 0.05, (n, 1))
        perturbed.armature[:] = armature[:, 0]
        for i in range(n):
            xx, yy, zz, xy, xz, yz = inertia[i]
            tensor = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
            perturbed.inertias[i + 1] = pin.Inertia(float(mass[i, 0]), com[i], tensor)
        ref = reference(perturbed, q, qd, qdd, tau)
        pargs = {**args, "mass": mass, "com": com, "inertia": inertia, "armature": armature}
        for name in TOLERANCE:
            record(name + "_param", call(fs[name + "_param"], pargs), ref[name])
    return Result(robot, n, errors)


def table(results: list[Result], pick: Callable[[str], bool]) -> str:
    names = [k for k in (*TOLERANCE, *DERIVATIVES, *ALGORITHMS) if pick(k)]
    head = "| robot | n | " + " | ".join(f"`{k}`" for k in names) + " |"
    rows = [head, "|---|---|" + "---|" * len(names)]
    for r in results:
        rows.append(f"| {r.robot} | {r.n} | " + " | ".join(f"{r.errors[k]:.1e}" for k in names) + " |")
    return "\n".join(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--states", type=int, default=STATES)
    args = ap.parse_args()
    results = [check(robot, args.states) for robot in ROBOTS]
    worst = {r.robot: max(v for k, v in r.errors.items() if k.endswith("_param")) for r in results}
    text = "\n".join(
        [
            f"Nominal parameters, worst over {args.states} states (Pinocchio 4.1.0, CasADi {casadi_version()}):",
            "",
            table(results, lambda k: k in TOLERANCE),
            "",
            "The derivatives of the nominal model against computeRNEADerivatives, computeABADerivatives and "
            "computeMinverse, same states:",
            "",
            table(results, lambda k: k in DERIVATIVES),
            "",
            "The recursive derivative algorithm of Carpentier and Mansard (design/spatial/rnea_derivatives.py), in "
            "joint frames and in the base frame, on each URDF chain against computeRNEADerivatives, same states:",
            "",
            table(results, lambda k: k in ALGORITHMS),
            "",
            "The `*_param` twins at perturbed parameters, worst over all eight functions: "
            + ", ".join(f"{k} {v:.1e}" for k, v in worst.items())
            + ".",
        ]
    )
    print(
        records.write(records.DOCS / "pinocchio-check.md", "pinocchio-check", "python -m tools.pinocchio_check", text)
    )


if __name__ == "__main__":
    main()
