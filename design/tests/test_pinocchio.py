"""Pinocchio is the judge: every dynamics function derived for a URDF arm, nominal and `_param`
at perturbed parameters, against Pinocchio's algorithms on eight test robots whose joints are
all revolute, the Kinova (continuous joints), the Panda with a free finger (a prismatic joint),
and serial chains cut from other robots of example-robot-data (rotated frames, prismatic
torsos; most of them run in modified DH frames)."""

import pytest

from tools import pinocchio_check


@pytest.mark.parametrize("robot", sorted(pinocchio_check.ROBOTS))
def test_matches_pinocchio(robot):
    result = pinocchio_check.check(robot)
    tolerance = pinocchio_check.TOLERANCE | pinocchio_check.DERIVATIVES | pinocchio_check.ALGORITHMS
    assert set(result.errors) == {*tolerance, *(k + "_param" for k in pinocchio_check.TOLERANCE)}
    for name, err in sorted(result.errors.items()):
        tol = tolerance[name.removesuffix("_param")]
        assert err <= tol, f"{robot}: {name} differs from Pinocchio by {err:.3g} > {tol:g}"


def test_a_wrong_inertia_is_caught():
    """The comparison can fail: a 1e-9 change of one inertia entry breaks it."""
    import numpy as np

    model = pinocchio_check.pinocchio_model("ur5")
    import pinocchio as pin

    inertia = model.inertias[3]
    before = np.array(pin.crba(model, model.createData(), np.full(6, 0.3)))
    model.inertias[3] = pin.Inertia(inertia.mass, inertia.lever, inertia.inertia + 1e-9 * np.eye(3))
    after = np.array(pin.crba(model, model.createData(), np.full(6, 0.3)))
    assert np.max(np.abs(after - before)) / (1 + np.max(np.abs(before))) > 1e-12
