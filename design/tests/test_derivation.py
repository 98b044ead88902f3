"""The derivation: eq. (12), Christoffel C, the Lyapunov solve, LDLᵀ, angle conventions."""

import casadi as ca
import numpy as np
import pytest

from design import config, control, functions, model

from .conftest import ROOT

RNG = np.random.default_rng(7)


def design_of(doc):
    return functions.build(config.parse(doc, f"{doc['name']}.toml"))


def fn(design, name):
    return next(s.function for s in design.functions if s.function.name() == name)


def one_link(reference="down", angles="absolute"):
    return {
        "name": "x",
        "angles": angles,
        "gravity": {"magnitude": 9.81, "reference": reference},
        "links": [{"mass": 2.0, "length": 1.0, "com": 0.6, "inertia": 0.1}],
        "controller": {"kp": 100.0, "kv": 20.0, "q": 100.0},
    }


def test_paper_arm_equals_eq_12(paper_doc):
    d = design_of(paper_doc)
    m_f, g_f = fn(d, "mass_matrix"), fn(d, "gravity")
    m1 = m2 = 10.0
    l1 = l2 = 4.0
    g = 9.81
    for q in RNG.uniform(-np.pi, np.pi, (200, 2)):
        s1, c1, s2, c2 = np.sin(q[0]), np.cos(q[0]), np.sin(q[1]), np.cos(q[1])
        m12 = m2 * l1 * l2 * (s1 * s2 + c1 * c2)
        want_m = np.array([[(m1 + m2) * l1**2, m12], [m12, m2 * l2**2]])
        want_g = np.array([-(m1 + m2) * l1 * g * s1, -m2 * l2 * g * s2])
        np.testing.assert_allclose(np.array(m_f(q)), want_m, rtol=0, atol=1e-12 * 320)
        np.testing.assert_allclose(np.array(g_f(q)).ravel(), want_g, rtol=0, atol=1e-12 * 800)


def test_one_link_pendulum():
    d = design_of(one_link("down"))
    for q in RNG.uniform(-np.pi, np.pi, 20):
        assert float(fn(d, "mass_matrix")(q)) == pytest.approx(2.0 * 0.6**2 + 0.1, rel=1e-14)
        assert float(fn(d, "gravity")(q)) == pytest.approx(2.0 * 9.81 * 0.6 * np.sin(q), rel=1e-12, abs=1e-12)
        assert float(fn(d, "coriolis_matrix")(q, 1.3)) == 0.0


@pytest.mark.parametrize("arm", ["paper_2link", "planar_3link", "planar_6link"])
def test_mdot_minus_2c_is_skew(arm):
    cfg = config.load(f"design/arms/{arm}.toml")
    n = cfg.n
    q, qd = ca.SX.sym("q", n), ca.SX.sym("qd", n)
    p = model.Params(
        [lk.mass for lk in cfg.links],
        [lk.length for lk in cfg.links],
        [lk.com for lk in cfg.links],
        [lk.inertia for lk in cfg.links],
        cfg.gravity.magnitude,
    )
    dyn = model.derive(q, qd, p, cfg.angles, cfg.gravity.reference)
    mdot = ca.reshape(ca.jtimes(ca.vec(dyn.mass_matrix), q, qd), n, n)
    f = ca.Function("n", [q, qd], [mdot - 2 * dyn.coriolis_matrix, dyn.mass_matrix])
    for _ in range(50):
        nmat, m = (np.array(x) for x in f(RNG.uniform(-3, 3, n), RNG.uniform(-3, 3, n)))
        assert np.max(np.abs(nmat + nmat.T)) <= 1e-12 * np.max(np.abs(m)) * 3
        assert np.max(np.abs(nmat)) > 0 or n == 1


def test_relative_angles_are_a_change_of_coordinates(paper_doc):
    """M_rel(q) = Jᵀ M_abs(J q) J and G_rel(q) = Jᵀ G_abs(J q), J lower-triangular ones."""
    rel_doc = {**paper_doc, "angles": "relative"}
    for link in rel_doc["links"]:
        link["com"], link["inertia"] = 1.5, 2.0
    abs_doc = {**rel_doc, "angles": "absolute"}
    d_rel, d_abs = design_of(rel_doc), design_of(abs_doc)
    j = np.tril(np.ones((2, 2)))
    for q in RNG.uniform(-np.pi, np.pi, (50, 2)):
        m_rel = np.array(fn(d_rel, "mass_matrix")(q))
        m_abs = np.array(fn(d_abs, "mass_matrix")(j @ q))
        np.testing.assert_allclose(m_rel, j.T @ m_abs @ j, rtol=1e-13, atol=1e-12)
        g_rel = np.array(fn(d_rel, "gravity")(q)).ravel()
        g_abs = np.array(fn(d_abs, "gravity")(j @ q)).ravel()
        np.testing.assert_allclose(g_rel, j.T @ g_abs, rtol=1e-13, atol=1e-11)


def test_reference_direction_rotates_gravity(paper_doc):
    horiz = {**paper_doc, "gravity": {"magnitude": 9.81, "reference": "horizontal"}}
    d_up, d_h = design_of(paper_doc), design_of(horiz)
    for q in RNG.uniform(-np.pi, np.pi, (20, 2)):
        np.testing.assert_allclose(
            np.array(fn(d_h, "gravity")(q)), np.array(fn(d_up, "gravity")(q - np.pi / 2)), atol=1e-11
        )


def test_ldlt_solve_matches_numpy():
    n = 5
    m, b = ca.SX.sym("m", n, n), ca.SX.sym("b", n)
    f = ca.Function("solve", [m, b], [model.ldlt_solve(m, b)])
    for _ in range(20):
        a = RNG.normal(size=(n, n))
        spd = a @ a.T + n * np.eye(n)
        rhs = RNG.normal(size=n)
        np.testing.assert_allclose(np.array(f(spd, rhs)).ravel(), np.linalg.solve(spd, rhs), rtol=1e-12)


@pytest.mark.parametrize(
    "kp,kv,q",
    [
        (100.0, 20.0, 100.0),
        ([400.0, 50.0], [40.0, 9.0], [10.0, 20.0, 30.0, 40.0]),
        ([[50.0, 10.0], [10.0, 30.0]], [[12.0, 2.0], [2.0, 9.0]], 5.0),
    ],
)
def test_lyapunov_residual_and_positive_definite(kp, kv, q):
    ctx = config._Ctx("x.toml")
    kp, kv = ctx.spd(kp, "kp", 2, ""), ctx.spd(kv, "kv", 2, "")
    qm = ctx.spd(q, "q", 4, "")
    a = control.error_system(kp, kv)
    p = control.solve_lyapunov(a, qm)
    assert control.lyapunov_residual(p, a, qm) <= 1e-12
    assert np.linalg.eigvalsh(p).min() > 0
    # The transposed call solves A P + P Aᵀ = −Q: a different matrix when A is not normal.
    wrong = control.scipy.linalg.solve_continuous_lyapunov(a, -qm)
    assert control.lyapunov_residual(wrong, a, qm) > 1e-3


def test_paper_p_matches_hinf_notes(paper_doc):
    p = design_of(paper_doc).p
    np.testing.assert_allclose(
        p, np.block([[262.5 * np.eye(2), 0.5 * np.eye(2)], [0.5 * np.eye(2), 2.525 * np.eye(2)]]), rtol=1e-12
    )


def test_hinf_auxiliary_is_eq_8(paper_doc):
    paper_doc["controller"]["r"] = 0.01
    d = design_of(paper_doc)
    aux, m_f = fn(d, "hinf_auxiliary"), fn(d, "mass_matrix")
    for _ in range(20):
        q, e, ed = RNG.uniform(-3, 3, 2), RNG.uniform(-1, 1, 2), RNG.uniform(-1, 1, 2)
        g = np.vstack([np.zeros((2, 2)), -np.linalg.inv(np.array(m_f(q)))])
        want = -(1 / 0.01) * g.T @ d.p @ np.concatenate([e, ed])  # u = −(1/r) gᵀ P x
        p21, p22 = d.p[2:, :2], d.p[2:, 2:]
        got = aux(q, e, ed, d.config.controller.kp, d.config.controller.kv, p21, p22, d.certificate.r)
        np.testing.assert_allclose(np.array(got).ravel(), want, rtol=1e-11)


@pytest.mark.parametrize("arm", ["paper_2link", "planar_3link", "planar_6link"])
@pytest.mark.parametrize("reference", ["up", "down", "horizontal"])
def test_cheap_energies_equal_the_geometric_definition(arm, reference):
    """T and V in the angle-difference form equal Σ ½ m |J q̇|² + ½ I θ̇² and Σ m g y."""
    cfg = config.load(f"design/arms/{arm}.toml")
    n = cfg.n
    q, qd = ca.SX.sym("q", n), ca.SX.sym("qd", n)
    p = model.Params(
        [lk.mass for lk in cfg.links],
        [lk.length for lk in cfg.links],
        [lk.com for lk in cfg.links],
        [lk.inertia for lk in cfg.links],
        9.81,
    )
    fast = model.energies(q, qd, p, cfg.angles, reference)
    slow = model.energies_geometric(q, qd, p, cfg.angles, reference)
    f = ca.Function("e", [q, qd], [fast.kinetic, slow.kinetic, fast.potential, slow.potential])
    for _ in range(50):
        t1, t2, v1, v2 = (float(x) for x in f(RNG.uniform(-np.pi, np.pi, n), RNG.uniform(-3, 3, n)))
        assert t1 == pytest.approx(t2, rel=1e-12, abs=1e-12)
        assert v1 == pytest.approx(v2, rel=1e-12, abs=1e-11)


@pytest.mark.parametrize("arm", ["paper_2link", "so101"])
def test_armature_joins_the_mass_matrix_and_every_function_that_uses_it(arm):
    """M + diag(a) in M, inverse dynamics (a q̈), forward dynamics, T (½ a q̇²), and in the
    `_param` twins as the runtime parameter `armature`; C, C q̇ and G do not change."""
    import casadi as ca
    import numpy as np

    from design import config, functions

    cfg = config.load(ROOT / "design" / "arms" / f"{arm}.toml")
    fs = {s.function.name(): s.function for s in functions.build(cfg).functions}
    nominal = functions.nominal_parameters(cfg)
    n = cfg.n
    rng = np.random.default_rng(3)
    q, qd, qdd = rng.uniform(-0.5, 0.5, n), rng.normal(size=n), rng.normal(size=n)
    a = rng.uniform(0.1, 1.0, n)

    def call(name, **kw):
        f = fs[name]
        args = {"q": q, "qd": qd, "qdd": qdd, **nominal, **kw}
        return np.array(f.call({k: ca.DM(v) for k, v in args.items() if k in f.name_in()})[f.name_out(0)])

    base = nominal["armature"][:, 0]
    extra = {"armature": (base + a)[:, None]}
    assert np.allclose(call("mass_matrix_param", **extra) - call("mass_matrix_param"), np.diag(a), atol=1e-12)
    assert np.allclose(call("mass_matrix_param"), call("mass_matrix"), atol=1e-12)
    tau = call("inverse_dynamics_param", **extra)
    assert np.allclose(tau - call("inverse_dynamics_param"), (a * qdd)[:, None], atol=1e-10)
    assert np.allclose(call("forward_dynamics_param", tau=tau, **extra), qdd[:, None], atol=1e-9)
    t = call("kinetic_energy_param", **extra) - call("kinetic_energy_param")
    assert np.allclose(t, 0.5 * a @ qd**2, atol=1e-10)
    for name in ("coriolis_vector_param", "gravity_param", "coriolis_matrix_param"):
        assert np.allclose(call(name, **extra), call(name), atol=1e-12), name
    if arm == "so101":  # the nominal functions carry the arm file's armature
        m_rigid = call("mass_matrix_param", armature=np.zeros((n, 1)))
        assert np.allclose(call("mass_matrix") - m_rigid, np.diag(base), atol=1e-12)
        assert base.min() > 0.0


@pytest.mark.parametrize(
    ("ratio", "gamma_ctc", "gamma", "says"),
    [
        (0.001, 1.0, 0.9999, "hardly matters"),
        # A light arm's case: an auxiliary gain of 0.5 % of the feedback that cuts γ* 2.5-fold.
        (0.005, 2.5, 1.0, "matters for the certificate: it lowers the certified attenuation 2.5-fold"),
        (0.3, 2.5, 1.0, "matters at r = 1: it adds up to"),
    ],
)
def test_the_design_reports_verdict_follows_its_numbers(ratio, gamma_ctc, gamma, says):
    from design import report

    text = report.auxiliary_verdict(
        r=1.0, aux_peak=ratio * 100.0, ratio=ratio, ctc_min=100.0, gamma_ctc=gamma_ctc, gamma=gamma, r_half=0.1
    )
    assert says in text, text
    assert ("hardly matters" in text) == (says == "hardly matters"), text
