"""The extension's functions against independent values: the URDF arms against Pinocchio (`pin`)
at 100 seeded states, nominal and `*_param` at perturbed parameters; the planar arms against
CasADi's values stored in design/ir/<arm>.reference.json. Errors are the cross-check's measure,
max |ours − theirs| / (1 + max |theirs|)."""

from __future__ import annotations

import json
import threading
import time
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import hinfgen
import numpy as np
import numpy.typing as npt
import pinocchio as pin
import pytest

from tools import pinocchio_check

ROOT = Path(__file__).resolve().parent.parent.parent
STATES = 100
# Forward dynamics and the H∞ input solve with M, so they get more room, as in tools/pinocchio_check.py.
TOLERANCE = {
    **pinocchio_check.TOLERANCE,
    **{k: tol for k, tol in pinocchio_check.DERIVATIVES.items() if "[" not in k},
    # each of their matrices against the reference of the function of the same matrix
    **{k: 1e-10 for k in pinocchio_check.FUSED},
    "computed_torque": 1e-12,
    "hinf_auxiliary": 1e-10,
    "hinf_torque": 1e-10,
    # Their q̈ is the forward dynamics' (1e-10).
    "closed_loop_computed_torque": 1e-10,
    "closed_loop_hinf_torque": 1e-10,
    "closed_loop_computed_torque_jacobian": 1e-10,
    "closed_loop_hinf_torque_jacobian": 1e-10,
}
URDF_ARMS = [a for a in hinfgen.arms() if "urdf" in tomllib.loads((ROOT / f"design/arms/{a}.toml").read_text())]
PLANAR_ARMS = [a for a in hinfgen.arms() if a not in URDF_ARMS]

Array = npt.NDArray[np.float64]


def error(ours: Any, ref: Any) -> float:
    o, r = np.asarray(ours, dtype=float).ravel(), np.asarray(ref, dtype=float).ravel()
    assert o.shape == r.shape
    return float(np.max(np.abs(o - r)) / (1.0 + np.max(np.abs(r))))


def shipped_model(name: str) -> Any:
    return pinocchio_check.shipped_model(ROOT / f"design/arms/{name}.toml", hinfgen.arm(name).joints)


def pin_reference(model: Any, q: Array, qd: Array, qdd: Array, tau: Array) -> dict[str, Any]:
    d = model.createData()
    x = pinocchio_check.pinocchio_q(model, q)
    crba = np.array(pin.crba(model, d, x))
    g = np.array(pin.computeGeneralizedGravity(model, d, x))
    return {
        "mass_matrix": np.triu(crba) + np.triu(crba, 1).T,
        "gravity": g,
        "coriolis_vector": np.array(pin.nonLinearEffects(model, d, x, qd)) - g,
        "inverse_dynamics": np.array(pin.rnea(model, d, x, qd, qdd)),
        "forward_dynamics": np.array(pin.aba(model, d, x, qd, tau)),
        "coriolis_matrix": np.array(pin.computeCoriolisMatrix(model, d, x, qd)),
        "kinetic_energy": pin.computeKineticEnergy(model, d, x, qd),
        "potential_energy": pin.computePotentialEnergy(model, d, x),
        **derivatives(model, x, qd, qdd, tau),
    }


def derivatives(model: Any, x: Array, qd: Array, qdd: Array, tau: Array) -> dict[str, Any]:
    """computeRNEADerivatives, computeABADerivatives and computeMinverse at Pinocchio's q `x`."""
    d = model.createData()
    # Copied at once: the results are views of `d`, which the next call overwrites.
    did_dq, did_dqd = (np.array(a) for a in pin.computeRNEADerivatives(model, d, x, qd, qdd)[:2])
    dfd_dq, dfd_dqd = (np.array(a) for a in pin.computeABADerivatives(model, d, x, qd, tau)[:2])
    minv = np.array(pin.computeMinverse(model, d, x))
    return {
        "inverse_dynamics_dq": did_dq,
        "inverse_dynamics_dqd": did_dqd,
        "forward_dynamics_dq": dfd_dq,
        "forward_dynamics_dqd": dfd_dqd,
        "mass_matrix_inverse": np.triu(minv) + np.triu(minv, 1).T,  # the upper triangle is Pinocchio's
    }


def states(arm: hinfgen.Arm, seed: int) -> dict[str, Array]:
    """STATES seeded states within the joint limits (|q| <= 3 where a joint has none)."""
    rng = np.random.default_rng(seed)
    c = arm.constants
    lo, hi = np.maximum(c["Q_MIN"], -3.0), np.minimum(c["Q_MAX"], 3.0)
    n = arm.n
    return {
        "q": rng.uniform(lo, hi, (STATES, n)),
        "qd": rng.normal(0.0, 2.0, (STATES, n)),
        "qdd": rng.normal(0.0, 5.0, (STATES, n)),
        "tau": rng.normal(0.0, 20.0, (STATES, n)),
        "q_ref": rng.uniform(lo, hi, (STATES, n)),
        "qd_ref": rng.normal(0.0, 2.0, (STATES, n)),
        "qdd_ref": rng.normal(0.0, 5.0, (STATES, n)),
    }


@pytest.mark.parametrize("name", URDF_ARMS)
def test_urdf_arm_matches_pinocchio(name: str) -> None:
    arm = hinfgen.arm(name)
    model = shipped_model(name)
    s = states(arm, seed=11)
    d = arm.design()
    worst: dict[str, float] = {}

    def record(key: str, ours: Any, ref: Any) -> None:
        worst[key] = max(worst.get(key, 0.0), error(ours, ref))

    nominal = arm.nominal()
    perturbed = model.copy()
    rng = np.random.default_rng(12)
    n = arm.n
    # Every state through the batched call, compared state by state.
    nominal_functions = (*pinocchio_check.TOLERANCE, *(k for k in pinocchio_check.DERIVATIVES if "[" not in k))
    batched = {
        f: getattr(arm, f)(*(s[k] for k in getattr(arm, f).inputs if k in s))
        for f in (*nominal_functions, *pinocchio_check.FUSED)
    }
    for i in range(STATES):
        q, qd, qdd, tau = s["q"][i], s["qd"][i], s["qdd"][i], s["tau"][i]
        ref = pin_reference(model, q, qd, qdd, tau)
        for f in nominal_functions:
            record(f, batched[f][i], ref[f])
        for f, parts in pinocchio_check.FUSED.items():  # a tuple of (STATES, n, n) arrays
            for k, part in enumerate(parts):
                record(f, batched[f][k][i], ref[part])
        # The laws, from Pinocchio's RNEA and mass matrix at the designed gains.
        e, ed = s["q_ref"][i] - q, s["qd_ref"][i] - qd
        ctc = np.array(
            pin.rnea(
                model,
                model.createData(),
                pinocchio_check.pinocchio_q(model, q),
                qd,
                s["qdd_ref"][i] + d["kv"] @ ed + d["kp"] @ e,
            )
        )
        u = np.linalg.solve(ref["mass_matrix"], d["p21"] @ e + d["p22"] @ ed) / d["r"]
        signals = (q, qd, s["q_ref"][i], s["qd_ref"][i], s["qdd_ref"][i])
        record("computed_torque", arm.computed_torque(*signals), ctc)
        record("hinf_auxiliary", arm.hinf_auxiliary(q, e, ed), u)
        record("hinf_torque", arm.hinf_torque(*signals), ctc + u)
        # A plant that differs from the URDF: the `*_param` twins against Pinocchio's changed model.
        p = {
            "mass": nominal["mass"] * rng.uniform(0.5, 1.5, n),
            "com": nominal["com"] + rng.uniform(-0.02, 0.02, (n, 3)),
            "inertia": nominal["inertia"] * rng.uniform(0.5, 1.5, (n, 1)),
            "armature": nominal["armature"] * rng.uniform(0.5, 1.5, n) + rng.uniform(0.0, 0.05, n),
        }
        perturbed.armature[:] = p["armature"]
        for j in range(n):
            xx, yy, zz, xy, xz, yz = p["inertia"][j]
            tensor = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
            perturbed.inertias[j + 1] = pin.Inertia(float(p["mass"][j]), p["com"][j], tensor)
        ref = pin_reference(perturbed, q, qd, qdd, tau)
        args = {"q": q, "qd": qd, "qdd": qdd, "tau": tau}
        for f in pinocchio_check.TOLERANCE:
            g = getattr(arm, f + "_param")
            record(f + "_param", g(*(args[k] for k in g.inputs if k in args), p), ref[f])
        # The closed loop: the law on the URDF's model, saturated at ±effort (half the arm's, so
        # that some joints saturate), plus a torque from outside, into the changed plant's ABA.
        effort = 0.5 * arm.constants["EFFORT"]
        for law, command in (("computed_torque", ctc), ("hinf_torque", ctc + u)):
            applied = np.clip(command, -effort, effort)
            plant = np.array(
                pin.aba(perturbed, perturbed.createData(), pinocchio_check.pinocchio_q(perturbed, q), qd, applied + tau)
            )
            qdd_cl, tau_cl, u_cl = getattr(arm, "closed_loop_" + law)(*signals, tau, effort, p)
            record(
                "closed_loop_" + law,
                np.concatenate([qdd_cl, tau_cl, u_cl]),
                np.concatenate([plant, applied, u if law == "hinf_torque" else np.zeros(n)]),
            )
    # The closed-loop Jacobians have no Pinocchio counterpart: test_closed_loop.py holds them
    # against CasADi, design/tests/test_derivatives.py against central differences of the loop.
    jacobians = {"closed_loop_computed_torque_jacobian", "closed_loop_hinf_torque_jacobian"}
    assert set(worst) | {"computed_torque", "hinf_auxiliary", "hinf_torque"} | jacobians == set(arm.functions)
    for key, err in sorted(worst.items()):
        tol = TOLERANCE[key.removesuffix("_param")]
        assert err <= tol, f"{name}: {key} differs from Pinocchio by {err:.3g} > {tol:g}"


def from_flat(flat: list[float], n: int) -> Any:
    """A reference value, flat column-major, as the extension's NumPy shape."""
    x = np.array(flat)
    if x.size == 1:
        return float(x[0])
    if x.size == n:
        return x
    return x.reshape(x.size // n, n).T


@pytest.mark.parametrize("name", PLANAR_ARMS)
def test_planar_arm_matches_casadi(name: str) -> None:
    arm = hinfgen.arm(name)
    ref = json.loads((ROOT / f"design/ir/{name}.reference.json").read_text())
    # The closed-loop functions (three outputs) are checked in test_closed_loop.py.
    assert set(ref["functions"]) == set(arm.functions)
    single = {f: v for f, v in ref["functions"].items() if len(v["outputs"]) == 1}
    for f, values in sorted(single.items()):
        g = getattr(arm, f)
        (out,) = values["outputs"].values()
        for k in range(ref["samples"]):
            given = {i: from_flat(v[k], arm.n) for i, v in values["inputs"].items()}
            signals = [
                given[i] for i in g.inputs if i not in arm.param_names and i not in ("kp", "kv", "p21", "p22", "r")
            ]
            design = {i: given[i] for i in ("kp", "kv", "p21", "p22", "r") if i in given}
            params = {i: given[i] for i in arm.param_names if i in given and f.endswith("_param")}
            got = g(*signals, params, **design) if f.endswith("_param") else g(*signals, **design)
            tol = TOLERANCE[f.removesuffix("_param")]
            err = error(got, from_flat(out[k], arm.n))
            assert err <= tol, f"{name}: {f} at sample {k} differs from CasADi by {err:.3g} > {tol:g}"


@pytest.mark.parametrize("name", hinfgen.arms())
def test_batched_equals_the_loop_bit_for_bit(name: str) -> None:
    arm = hinfgen.arm(name)
    s = states(arm, seed=5)
    s["e"], s["ed"] = s["q_ref"] - s["q"], s["qd_ref"] - s["qd"]
    nominal = arm.nominal()
    batch_params = {k: np.stack([v * (1.0 + 0.01 * i) for i in range(STATES)]) for k, v in nominal.items()}
    for f in arm.functions:
        g = getattr(arm, f)
        if len(g.outputs) > 1:
            continue  # the closed-loop functions: test_closed_loop.py
        signals = [s[i] for i in g.inputs if i in s]
        if f.endswith("_param"):
            batched = g(*signals, batch_params)
            loop = [g(*(x[i] for x in signals), {k: v[i] for k, v in batch_params.items()}) for i in range(STATES)]
        else:
            batched = g(*signals)
            loop = [g(*(x[i] for x in signals)) for i in range(STATES)]
        looped = np.array(loop)
        assert batched.shape == looped.shape, f
        assert batched.dtype == np.float64
        assert np.array_equal(batched.view(np.uint64), looped.view(np.uint64)), f"{name}: {f}"


def test_shapes_and_broadcasting() -> None:
    arm = hinfgen.arm("panda")
    q = np.linspace(-0.5, 0.5, 7)
    assert arm.mass_matrix(q).shape == (7, 7)
    assert arm.mass_matrix(np.tile(q, (3, 4, 1))).shape == (3, 4, 7, 7)
    assert isinstance(arm.kinetic_energy(q, q), float)
    assert arm.kinetic_energy(np.tile(q, (5, 1)), q).shape == (5,)
    assert arm.mass_matrix(np.zeros((0, 7))).shape == (0, 7, 7)
    # An unbatched argument is used for every state; the result equals the single call's.
    qs = np.tile(q, (4, 1))
    fd = arm.forward_dynamics(qs, np.zeros(7), np.ones(7))
    assert np.array_equal(fd[2], arm.forward_dynamics(q, np.zeros(7), np.ones(7)))
    # Lists and ints are converted exactly; the matrix is symmetric and row-major as NumPy's.
    m = arm.mass_matrix([0, 0, 0, -1, 0, 1, 0])
    assert np.array_equal(m, arm.mass_matrix(np.array([0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0])))
    assert np.array_equal(m, m.T)
    assert np.array_equal(arm.mass_matrix(q.astype(np.float32)), arm.mass_matrix(q.astype(np.float32).astype(float)))
    # Non-contiguous input is copied, not misread.
    wide = np.zeros((3, 14))
    wide[:, ::2] = q
    assert np.array_equal(arm.mass_matrix(wide[:, ::2]), arm.mass_matrix(np.tile(q, (3, 1))))


def test_the_design_and_params_defaults() -> None:
    arm = hinfgen.arm("paper_2link")
    q, qd, qr = np.array([0.1, 0.2]), np.array([0.0, 0.1]), np.array([0.2, 0.1])
    d = arm.design()
    c = arm.constants
    assert np.array_equal(d["kp"], c["KP"]) and np.array_equal(d["p21"], c["P21"]) and d["r"] == c["R"]
    default = arm.hinf_torque(q, qd, qr, qd, qd)
    assert np.array_equal(default, arm.hinf_torque(q, qd, qr, qd, qd, **d))
    assert not np.array_equal(default, arm.hinf_torque(q, qd, qr, qd, qd, r=10.0))
    # A stiffer K_p, and K_p per state.
    kp = np.stack([c["KP"], 4.0 * c["KP"]])
    both = arm.computed_torque(np.stack([q, q]), qd, qr, qd, qd, kp=kp)
    assert np.array_equal(both[0], arm.computed_torque(q, qd, qr, qd, qd))
    assert np.array_equal(both[1], arm.computed_torque(q, qd, qr, qd, qd, kp=4.0 * c["KP"]))
    assert np.array_equal(arm.mass_matrix_param(q), arm.mass_matrix(q))
    assert np.array_equal(arm.mass_matrix_param(q, {"mass": c["NOMINAL"]["mass"]}), arm.mass_matrix(q))
    heavier = arm.mass_matrix_param(q, params={"mass": 2.0 * c["NOMINAL"]["mass"]})
    assert np.allclose(heavier, 2.0 * arm.mass_matrix(q), rtol=1e-14)


def test_constants() -> None:
    arm = hinfgen.arm("panda")
    c = arm.constants
    assert arm.name == "panda" and arm.n == 7 and c["N"] == 7
    assert arm.joints == c["JOINTS"] and len(arm.joints) == 7
    for key in ("EFFORT", "Q_MIN", "Q_MAX", "QD_MAX", "MAX_CONTROL_PERIOD_AT"):
        assert c[key].shape == (7,), key
    nominal = c["NOMINAL"]
    assert set(nominal) == set(arm.param_names) == set(arm.nominal())
    assert nominal["mass"].shape == nominal["armature"].shape == (7,)
    assert nominal["com"].shape == (7, 3) and nominal["inertia"].shape == (7, 6)
    assert all(np.array_equal(nominal[k], v) for k, v in arm.nominal().items())
    for key in ("KP", "KV", "P21", "P22"):
        assert c[key].shape == (7, 7), key
    assert c["P"].shape == (14, 14)
    assert np.all(c["Q_MIN"] < c["Q_MAX"])
    assert 0 < c["GAMMA_STAR"] < c["GAMMA_CTC_STAR"] and c["BETA_STAR"] > 0 and c["MAX_CONTROL_PERIOD"] > 1e-3
    assert c["R"] == 200.0 and len(c["MODEL_HASH"]) == 64
    ir = json.loads((ROOT / "design/ir/panda.json").read_text())
    assert c["MODEL_HASH"] == ir["model_hash"]
    assert "mass_matrix" in dir(arm) and "forward_dynamics_param" in arm.functions
    assert hinfgen.arm("paper_2link").constants["EFFORT"][0] == np.inf


def test_the_pinocchio_comparison_can_fail() -> None:
    """A 1e-9 change of one inertia entry is caught at the tolerance."""
    arm = hinfgen.arm("panda")
    model = shipped_model("panda")
    q = np.full(7, 0.3)
    ref = pin_reference(model, q, q, q, q)["mass_matrix"]
    p = arm.nominal()
    assert error(arm.mass_matrix_param(q, p), ref) <= TOLERANCE["mass_matrix"]
    p["inertia"][3] += 1e-9 * np.array([1.0, 1.0, 1.0, 0.0, 0.0, 0.0])
    assert error(arm.mass_matrix_param(q, p), ref) > TOLERANCE["mass_matrix"]


def test_out_writes_into_the_given_array() -> None:
    arm = hinfgen.arm("ur5")
    q = np.random.default_rng(3).uniform(-1.0, 1.0, (50, 6))
    out = np.full((50, 6, 6), np.nan)
    got = arm.mass_matrix(q, out=out)
    assert got is out
    assert np.array_equal(out, arm.mass_matrix(q))
    e = np.empty(50)
    assert arm.kinetic_energy(q, q, out=e) is e and np.array_equal(e, arm.kinetic_energy(q, q))


def test_the_gil_is_released_during_a_batched_call() -> None:
    """Another Python thread runs while a long batched call is in Rust: the main thread's clock
    readings fall inside the call's middle, which they could not if the call held the GIL."""
    arm = hinfgen.arm("panda")
    q = np.zeros((1_000_000, 7))
    window: list[float] = []

    def work() -> None:
        window.append(time.perf_counter())
        arm.inverse_dynamics(q, np.zeros(7), np.zeros(7))
        window.append(time.perf_counter())

    t = threading.Thread(target=work)
    readings = []
    t.start()
    while t.is_alive():
        readings.append(time.perf_counter())
    t.join()
    start, end = window
    margin = 0.2 * (end - start)
    inside = [r for r in readings if start + margin < r < end - margin]
    assert len(inside) > 100, f"{len(inside)} readings inside the call ({1e3 * (end - start):.0f} ms)"


def test_a_split_batch_equals_one_thread_bit_for_bit() -> None:
    """A batch large enough to be split over threads gives the one-thread result bit for bit,
    for a matrix result, a vector result, a law with a batched design and into `out=`."""
    arm = hinfgen.arm("ur5")
    c = arm.constants
    rng = np.random.default_rng(11)
    count = 3 * 4096 + 17  # several tasks and a partial last one
    q = rng.uniform(c["Q_MIN"], c["Q_MAX"], (count, arm.n))
    qd = rng.normal(0.0, 1.0, (count, arm.n))
    tau = rng.normal(0.0, 10.0, (count, arm.n))
    r = np.full(count, arm.design()["r"]) * (1.0 + rng.uniform(0.0, 1.0, count))
    calls: list[Callable[..., Any]] = [
        lambda **k: arm.mass_matrix(q, **k),
        lambda **k: arm.forward_dynamics(q, qd, tau, **k),
        lambda **k: arm.hinf_torque(q, qd, q + 0.01, qd, tau, r=r, **k),
    ]
    for call in calls:
        one = call(threads=1)
        for threads in (None, 2, 3):
            assert np.array_equal(call(threads=threads).view(np.uint64), one.view(np.uint64)), threads
        out = np.empty_like(one)
        assert call(threads=2, out=out) is out
        assert np.array_equal(out.view(np.uint64), one.view(np.uint64))
