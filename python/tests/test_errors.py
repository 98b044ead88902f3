"""Every bad argument is a Python exception with one line naming the argument, what is allowed
and what was given: TypeError for a wrong type, dtype or argument list, ValueError for a wrong
shape, a non-finite value, an unknown arm or parameter, and a run's or study's error."""

from __future__ import annotations

import re

import hinfgen
import numpy as np
import pytest


def raises(exc: type[Exception], message: str) -> pytest.RaisesExc[Exception]:
    """pytest.raises matching the whole one-line message."""
    assert "\n" not in message
    return pytest.raises(exc, match="^" + re.escape(message) + "$")


def test_unknown_arm_lists_the_arms() -> None:
    known = ", ".join(hinfgen.arms())
    with raises(ValueError, f'arm: unknown arm "pandaa"; generated arms are {known}'):
        hinfgen.arm("pandaa")
    with raises(ValueError, f'arm: unknown arm "nope"; generated arms are {known}'):
        hinfgen.simulate("nope")


def test_unknown_function_lists_the_functions() -> None:
    arm = hinfgen.arm("paper_2link")
    with raises(AttributeError, f'arm paper_2link: no attribute "mass"; its functions are {", ".join(arm.functions)}'):
        arm.mass  # noqa: B018


def test_wrong_shape() -> None:
    arm = hinfgen.arm("panda")
    with raises(ValueError, "panda.mass_matrix: q: must have shape (7,) or (..., 7), got shape (6,)"):
        arm.mass_matrix(np.zeros(6))
    with raises(ValueError, "panda.mass_matrix: q: must have shape (7,) or (..., 7), got shape (7, 3)"):
        arm.mass_matrix(np.zeros((7, 3)))
    with raises(ValueError, "panda.mass_matrix: q: must have shape (7,) or (..., 7), got shape ()"):
        arm.mass_matrix(1.0)
    with raises(ValueError, "panda.computed_torque: kp: must have shape (7, 7) or (..., 7, 7), got shape (7,)"):
        arm.computed_torque(*[np.zeros(7)] * 5, kp=np.ones(7))
    with raises(
        ValueError, 'panda.mass_matrix_param: params["com"]: must have shape (7, 3) or (..., 7, 3), got shape (3, 7)'
    ):
        arm.mass_matrix_param(np.zeros(7), {"com": np.zeros((3, 7))})


def test_batch_shapes_must_agree() -> None:
    arm = hinfgen.arm("panda")
    with raises(
        ValueError,
        "panda.forward_dynamics: tau: batch shape (4,) differs from q's (5,); "
        "batched arguments must share their leading dimensions",
    ):
        arm.forward_dynamics(np.zeros((5, 7)), np.zeros(7), np.zeros((4, 7)))


def test_wrong_dtype() -> None:
    arm = hinfgen.arm("ur5")
    allowed = "must be real numbers (float64; int and float32 arrays are converted)"
    with raises(TypeError, f"ur5.gravity: q: {allowed}, got dtype complex128"):
        arm.gravity(np.zeros(6, dtype=complex))
    with raises(TypeError, f"ur5.gravity: q: {allowed}, got dtype bool"):
        arm.gravity(np.zeros(6, dtype=bool))
    with raises(TypeError, f"ur5.gravity: q: {allowed}, got dtype str32"):
        arm.gravity(["a"] * 6)
    with raises(ValueError, "ur5.gravity: q: integers must be at most 2^53 in magnitude to convert exactly to float64"):
        arm.gravity(np.full(6, 2**60, dtype=np.int64))


def test_non_finite_values_are_refused() -> None:
    arm = hinfgen.arm("panda")
    q = np.zeros((3, 7))
    q[2, 4] = np.nan
    with raises(ValueError, "panda.mass_matrix: q: value at index (2, 4) is NaN; values must be finite"):
        arm.mass_matrix(q)
    with raises(ValueError, "panda.forward_dynamics: tau: value at index (0,) is inf; values must be finite"):
        arm.forward_dynamics(np.zeros(7), np.zeros(7), np.array([np.inf] + [0.0] * 6))
    with raises(ValueError, 'panda.gravity_param: params["mass"]: value at index (6,) is NaN; values must be finite'):
        arm.gravity_param(np.zeros(7), {"mass": np.array([1.0] * 6 + [np.nan])})


def test_the_control_weight_range() -> None:
    arm = hinfgen.arm("paper_2link")
    z = np.zeros(2)
    with raises(
        ValueError,
        "paper_2link.hinf_torque: r: must be in [1e-12, 1e12] (the arm files' range of controller.r), got 0e0",
    ):
        arm.hinf_torque(z, z, z, z, z, r=0.0)


def test_argument_lists() -> None:
    arm = hinfgen.arm("paper_2link")
    z = np.zeros(2)
    with raises(
        TypeError,
        'paper_2link.forward_dynamics: missing argument "tau"; '
        "call it as paper_2link.forward_dynamics(q, qd, tau, *, out, threads)",
    ):
        arm.forward_dynamics(z, z)  # type: ignore[call-arg]
    usage = "call it as paper_2link.gravity(q, *, out, threads)"
    with raises(TypeError, f"paper_2link.gravity: takes 1 positional arguments, got 2; {usage}"):
        arm.gravity(z, z)  # type: ignore[misc]
    with raises(TypeError, f'paper_2link.gravity: unexpected argument "kp"; {usage}'):
        arm.gravity(z, kp=np.eye(2))  # type: ignore[call-arg]
    with raises(TypeError, 'paper_2link.gravity: argument "q" given twice'):
        arm.gravity(z, q=z)  # type: ignore[misc]
    with raises(
        ValueError,
        'paper_2link.gravity_param: params: unknown parameter "masses"; '
        "the arm's parameters are mass, length, com, inertia, armature",
    ):
        arm.gravity_param(z, {"masses": z})
    with raises(
        TypeError,
        "paper_2link.gravity_param: params: must be a dict of some of mass, length, com, inertia, armature "
        "(the rest nominal), got list",
    ):
        arm.gravity_param(z, [1.0, 2.0])  # type: ignore[arg-type]


def test_simulate_errors() -> None:
    with raises(ValueError, 'law: must be "ctc" or "hinf", got "pid"'):
        hinfgen.simulate("paper_2link", "pid")
    with raises(ValueError, 'r: only allowed with law="hinf"'):
        hinfgen.simulate("paper_2link", "ctc", r=1.0)
    with raises(ValueError, "horizon: must be a whole number of steps (step 0.0003 s), got 1.001 s"):
        hinfgen.simulate("paper_2link", horizon=1.001, step=3e-4, tf=0.3)
    with raises(ValueError, "q0: must have shape (2,) or (..., 2), got shape (3,)"):
        hinfgen.simulate("paper_2link", q0=[0.0, 0.0, 0.0])
    with raises(ValueError, "td: value at index (1,) is NaN; values must be finite"):
        hinfgen.simulate("paper_2link", td=[0.0, np.nan])


def test_out_must_fit() -> None:
    arm = hinfgen.arm("ur5")
    q = np.zeros((4, 6))
    allowed = "ur5.mass_matrix: out: must be a writeable C-contiguous float64 array of shape (4, 6, 6)"
    with raises(ValueError, f"{allowed}, got one of shape (4, 36) and dtype float64"):
        arm.mass_matrix(q, out=np.empty((4, 36)))
    with raises(ValueError, f"{allowed}, got one of shape (4, 6, 6) and dtype float32"):
        arm.mass_matrix(q, out=np.empty((4, 6, 6), dtype=np.float32))
    with raises(ValueError, f"{allowed}, got list"):
        arm.mass_matrix(q, out=[])  # type: ignore[arg-type]
    frozen = np.empty((4, 6, 6))
    frozen.flags.writeable = False
    with pytest.raises(ValueError, match="^ur5.mass_matrix: out: .*it may not be an input"):
        arm.mass_matrix(q, out=frozen)
    with pytest.raises(ValueError, match="^ur5.gravity: out: .*it may not be an input"):
        arm.gravity(q, out=q)


def test_threads_must_be_a_count() -> None:
    arm = hinfgen.arm("ur5")
    q = np.zeros((4, 6))
    allowed = "ur5.mass_matrix: threads: must be None (every core) or a whole number from 1 to 1024, got"
    for bad, shown in ((0, "0"), (-2, "-2"), (1025, "1025"), (1.5, "1.5"), ("2", "'2'"), (True, "True")):
        with raises(ValueError, f"{allowed} {shown}"):
            arm.mass_matrix(q, threads=bad)  # type: ignore[arg-type]
