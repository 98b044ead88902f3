"""The modified Denavit–Hartenberg re-framing (design/spatial/mdh.py): the re-framed chain has the
URDF chain's joint-space dynamics, its placements are its table's, and the design takes it only
where it is cheaper."""

import casadi as ca
import numpy as np
import pytest

from design import dynamics, spatial
from design.spatial import mdh
from design.spatial.fold import placement_angle
from tools import mdh_ops

# The shipped URDF arms, test robots with rotated frames, and chains of example-robot-data's
# robots (torso and arm, a prismatic torso, a leg).
CHAINS = [
    *mdh_ops.SHIPPED,
    "kinova",
    "xarm7",
    "z1",
    "talos_left_arm",
    "panda_finger",
    "double_pendulum",
    "romeo_left_arm",
    "talos_torso_left_arm",
    "tiago_torso_arm",
    "baxter_left_arm",
    "solo12_front_left_leg",
    "b1_z1_arm",
    "g1_waist_left_arm",
    "pr2_torso_left_arm",
    "puma560",
]


def _functions(chain, params, g):
    n = len(chain.joints)
    q, qd, qdd, tau = (ca.SX.sym(s, n) for s in ("q", "qd", "qdd", "tau"))
    return (
        ca.Function("id", [q, qd, qdd], [spatial.rnea(chain, params, q, qd, qdd, g)]),
        ca.Function("m", [q], [spatial.crba(chain, params, q)]),
        ca.Function("fd", [q, qd, tau], [spatial.aba(chain, params, q, qd, tau, g, [0.0] * n)]),
    )


def _rel(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b)) / (1.0 + np.max(np.abs(b))))


@pytest.mark.parametrize("name", CHAINS)
def test_reframed_dynamics_agree(name):
    chain, g = mdh_ops.chain_of(name)
    params = spatial.nominal(chain)
    re, re_params, re_g, table = spatial.reframe(chain, params, g)
    assert len(table) == len(chain.joints)
    assert [j.name for j in re.joints] == [j.name for j in chain.joints]
    assert [j.type for j in re.joints] == [j.type for j in chain.joints]
    assert all(j.axis == (0.0, 0.0, 1.0) for j in re.joints)
    ref, new = _functions(chain, params, g), _functions(re, re_params, re_g)
    n = len(chain.joints)
    rng = np.random.default_rng(3)
    for _ in range(20):
        q, qd, qdd, tau = (rng.uniform(-2.0, 2.0, n) for _ in range(4))
        assert _rel(new[0](q, qd, qdd), ref[0](q, qd, qdd)) <= 1e-12
        assert _rel(new[1](q), ref[1](q)) <= 1e-12
        assert _rel(new[2](q, qd, tau), ref[2](q, qd, tau)) <= 1e-10


@pytest.mark.parametrize("name", CHAINS)
def test_table_round_trips(name):
    """Each placement is its row's Rot_x(α) Trans(a, b, 0) Rot_z(θ) Trans_z(d), and a revolute
    joint's θ folds into its angle exactly where it is no multiple of π/2."""
    chain, g = mdh_ops.chain_of(name)
    re, _, _, table = spatial.reframe(chain, spatial.nominal(chain), g)
    for jt, row in zip(re.joints, table, strict=True):
        e, t = mdh.placement(row)
        assert (jt.rotation, jt.translation) == (e, t)
        ca_, sa = mdh.cos_sin(row.alpha)
        c, s = mdh.cos_sin(row.theta)
        full = np.array([[1, 0, 0], [0, ca_, -sa], [0, sa, ca_]]) @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        assert np.max(np.abs(full - np.array(e))) <= 1e-15
        want = np.array([[1, 0, 0], [0, ca_, -sa], [0, sa, ca_]]) @ (np.array([row.a, row.b, 0.0]) + [0, 0, 0])
        want = want + np.array(e) @ np.array([0.0, 0.0, row.d])
        assert np.max(np.abs(want - np.array(t))) <= 1e-15
        quarter = row.theta / (0.5 * np.pi)
        if jt.type.folds_turns_about_axis and quarter != round(quarter):
            folded = placement_angle(jt.axis, jt.rotation)
            assert folded is not None, (name, row)
            assert abs(folded[1] - row.theta) <= 1e-15
            assert folded[0] == ((1.0, 0.0, 0.0), (0.0, ca_, -sa), (0.0, sa, ca_))


def test_the_rows_describe_the_geometry():
    """The PUMA 560 of its standard DH table: re-framed, its twists α are ±π/2 and 0, and its
    lengths a and offsets d are the table's (the MDH table of a standard-DH arm shifts them by one
    joint)."""
    chain, g = mdh_ops.chain_of("puma560")
    _, _, _, table = spatial.reframe(chain, spatial.nominal(chain), g)
    h = 0.5 * np.pi
    assert [abs(r.alpha) for r in table] == [0.0, h, 0.0, h, h, h]
    assert sorted(abs(r.a) for r in table if r.a) == [0.0203, 0.4318]
    assert sorted(abs(r.d) for r in table if r.d) == pytest.approx([0.15005, 0.4318], abs=1e-15)
    assert all(r.b == 0.0 for r in table)


@pytest.mark.parametrize("name", [*mdh_ops.SHIPPED, "xarm7", "g1_waist_left_arm"])
def test_the_cheaper_framing_is_taken(name):
    chain, g = mdh_ops.chain_of(name)
    *_, fr = dynamics.framing(chain, spatial.nominal(chain), g)
    assert fr is not None
    assert fr.ops[fr.chosen] == min(fr.ops.values())
    assert fr.chosen == "urdf" or fr.ops["mdh"] < fr.ops["urdf"]


def test_symbolic_links_keep_the_urdf_frames():
    chain, g = mdh_ops.chain_of("so101")
    n = len(chain.joints)
    m = ca.SX.sym("m", n)
    params = [spatial.LinkParams(m[i], (0.0, 0.0, 0.0), (1.0, 1.0, 1.0, 0.0, 0.0, 0.0)) for i in range(n)]
    out, _, gg, fr = dynamics.framing(chain, params, g)
    assert fr is None and gg == g and [j.rotation for j in out.joints] == [j.rotation for j in chain.joints]
