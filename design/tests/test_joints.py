"""Each joint type's methods agree with its motion subspace S, and every Pinocchio joint model it
is read from names the axis it moves about or along."""

import casadi as ca
import numpy as np
import pytest

from design.spatial.algebra import Inertia
from design.spatial.joints import JOINT_TYPES, PRISMATIC, REVOLUTE, REVOLUTE_UNBOUNDED, by_pinocchio_model, coordinates


def vec(rng: np.random.Generator) -> tuple[float, float, float]:
    x = rng.normal(size=3)
    return (float(x[0]), float(x[1]), float(x[2]))


def num(v) -> np.ndarray:
    return np.array([float(ca.DM(x)) for x in v])


@pytest.mark.parametrize("jt", JOINT_TYPES, ids=lambda t: t.label)
def test_methods_agree_with_the_subspace(jt):
    rng = np.random.default_rng(5)
    a = np.array(vec(rng))
    axis = tuple(float(x) for x in a / np.linalg.norm(a))
    s_ang, s_lin = (np.array(x, dtype=float) for x in jt.subspace(axis))
    assert sorted([np.linalg.norm(s_ang), np.linalg.norm(s_lin)]) == pytest.approx([0.0, 1.0])
    w, u, n, f, first = (vec(rng) for _ in range(5))
    qd = 0.7
    om, up = jt.velocity(w, u, qd, axis)
    assert num(om) == pytest.approx(np.add(w, qd * s_ang))
    assert num(up) == pytest.approx(np.add(u, qd * s_lin))
    assert float(ca.DM(jt.project(axis, (n, f)))) == pytest.approx(s_ang @ n + s_lin @ f)
    b = rng.normal(size=(3, 3))
    rot = (b @ b.T).tolist()
    ang, lin = jt.composite_momentum(axis, 2.5, first, rot)
    want_ang, want_lin = Inertia(2.5, first, rot).apply((tuple(s_ang), tuple(s_lin)))
    assert num(ang) == pytest.approx(num(want_ang))
    assert num(lin) == pytest.approx(num(want_lin))
    # the joint's rotation keeps its axis, and its origin moves along S's linear part
    assert num(jt.rotation(axis, 0.4).apply(axis)) == pytest.approx(np.array(axis))
    eye = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    assert num(jt.offset((0.1, 0.2, 0.3), eye, axis, 0.5)) == pytest.approx(np.add((0.1, 0.2, 0.3), 0.5 * s_lin))


def test_pinocchio_models_name_their_axes():
    for jt in JOINT_TYPES:
        for name, k in jt.pinocchio_models.items():
            assert by_pinocchio_model(name) == (jt, k)
            assert (k is None) == name.endswith("Unaligned")
            if k is not None:
                assert name[-1] == "XYZ"[k]
    assert by_pinocchio_model("JointModelSpherical") is None


def test_coordinates_name_every_unit_once():
    assert coordinates([REVOLUTE, REVOLUTE_UNBOUNDED]) == ("rad", "rad/s", "joint angles")
    assert coordinates([PRISMATIC, REVOLUTE]) == ("rad or m", "rad/s or m/s", "joint coordinates")
