"""The derivative functions against central differences of the functions they differentiate:
∂ID, ∂FD and M⁻¹ on the planar arms (the URDF arms are judged by Pinocchio in
test_pinocchio.py), and every closed-loop Jacobian against central differences of its
closed-loop function, at nominal and perturbed plants and at a state with saturated joints."""

from __future__ import annotations

import tempfile
from functools import cache
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from design import config, functions, reference, spatial
from tools import pinocchio_check

ARMS = Path(__file__).resolve().parent.parent / "arms"
PLANAR = ("paper_2link", "planar_3link", "planar_4link", "planar_6link")
CLOSED = ("paper_2link", "ur5")
STATES = 10

# A central difference of step h errs by c h² + O(h⁴) (truncation) plus about eps |f| / h
# (rounding). Richardson's (4 D(h) − D(2h)) / 3 cancels the h² term; the step, scaled by each
# coordinate's size, is a quarter of eps^(1/5), where h⁴ and eps / h balance for derivatives of
# order 1, because the loops' high gains make their fifth derivatives large (at eps^(1/5) the
# UR5's closed loop shows 3e-9 of truncation; at a quarter of it, 1e-11). The bound (`bound`)
# scales each term by its size, ‖J‖∞ and ‖f‖∞, and leaves three orders of magnitude for the
# fifth derivatives and the conditioning of M.
EPS = float(np.finfo(float).eps)
STEP = 0.25 * EPS ** (1.0 / 5.0)
MARGIN = 1e3


def bound(jacobian: np.ndarray, f: np.ndarray) -> float:
    """The largest error a correct Jacobian may show against `central`, relative to 1 + ‖J‖∞."""
    size_j, size_f = 1.0 + float(np.max(np.abs(jacobian))), 1.0 + float(np.max(np.abs(f)))
    return MARGIN * (STEP**4 * size_j + EPS * size_f / STEP) / size_j


@cache
def design(arm: str) -> functions.Design:
    return functions.build(config.load(ARMS / f"{arm}.toml"))


def by_name(arm: str) -> dict[str, ca.Function]:
    return {s.function.name(): s.function for s in design(arm).functions}


def spec(arm: str, name: str) -> functions.FunctionSpec:
    return next(s for s in design(arm).functions if s.function.name() == name)


def call(f: ca.Function, point: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    res = f.call({k: ca.DM(v) for k, v in point.items() if k in f.name_in()})
    return {k: np.array(v) for k, v in res.items()}


def central(f: ca.Function, point: dict[str, np.ndarray], wrt: str, out: str) -> np.ndarray:
    """∂out/∂wrt by Richardson-extrapolated central differences, one column per coordinate of `wrt`."""
    x = np.asarray(point[wrt], dtype=float).ravel()

    def difference(j: int, h: float) -> np.ndarray:
        up, down = x.copy(), x.copy()
        up[j] += h
        down[j] -= h
        hi = call(f, {**point, wrt: up})[out].ravel()
        lo = call(f, {**point, wrt: down})[out].ravel()
        return np.asarray((hi - lo) / (up[j] - down[j]))

    cols = []
    for j in range(x.size):
        h = STEP * max(1.0, abs(x[j]))
        cols.append((4.0 * difference(j, h) - difference(j, 2.0 * h)) / 3.0)
    return np.column_stack(cols)


def error(ours: np.ndarray, ref: np.ndarray) -> float:
    return float(np.max(np.abs(ours - ref)) / (1.0 + np.max(np.abs(ref))))


def states(arm: str, names: tuple[str, ...], seed: int) -> list[dict[str, np.ndarray]]:
    """Seeded points for the inputs `names`, drawn as the reference values draw them."""
    sampler = reference._Sampler(design(arm))
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(STATES):
        point: dict[str, np.ndarray] = {}
        for name in names:
            point[name] = sampler.draw(rng, name, point)
        out.append(point)
    return out


# derivative function -> (the function it differentiates, its output, the input it is taken in)
DERIVATIVE_OF = {
    "inverse_dynamics_dq": ("inverse_dynamics", "tau", "q"),
    "inverse_dynamics_dqd": ("inverse_dynamics", "tau", "qd"),
    "forward_dynamics_dq": ("forward_dynamics", "qdd", "q"),
    "forward_dynamics_dqd": ("forward_dynamics", "qdd", "qd"),
    "mass_matrix_inverse": ("forward_dynamics", "qdd", "tau"),
}


@pytest.mark.parametrize("arm", PLANAR)
@pytest.mark.parametrize("name", sorted(DERIVATIVE_OF))
def test_planar_derivatives_match_central_differences(arm: str, name: str) -> None:
    fs = by_name(arm)
    base, out, wrt = DERIVATIVE_OF[name]
    (port,) = spec(arm, name).outputs
    for point in states(arm, ("q", "qd", "qdd", "tau"), seed=len(name)):
        ours = call(fs[name], point)[port.name]
        err, tol = error(ours, central(fs[base], point, wrt, out)), bound(ours, call(fs[base], point)[out])
        assert err <= tol, f"{arm}: {name} differs from central differences by {err:.3g} > {tol:.3g}"


def test_inverse_dynamics_dqd_is_free_of_qdd_and_dqdd_is_m() -> None:
    """∂ID/∂q̇ takes no q̈ (it does not depend on it), and ∂ID/∂q̈ is M, as the doc says."""
    fs = by_name("planar_3link")
    assert "qdd" not in fs["inverse_dynamics_dqd"].name_in()
    for point in states("planar_3link", ("q", "qd", "qdd"), seed=3):
        m = call(fs["mass_matrix"], point)["m"]
        tau = call(fs["inverse_dynamics"], point)["tau"]
        assert error(central(fs["inverse_dynamics"], point, "qdd", "tau"), m) <= bound(m, tau)


def closed_loop_inputs(arm: str) -> tuple[str, ...]:
    return tuple(p.name for p in spec(arm, "closed_loop_hinf_torque").inputs)


def check_jacobian(arm: str, law: str, point: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The Jacobian's five outputs against central differences of closed_loop_<law>."""
    fs = by_name(arm)
    loop, jac = fs[f"closed_loop_{law}"], fs[f"closed_loop_{law}_jacobian"]
    assert jac.name_in() == loop.name_in(), "the Jacobian takes exactly the closed loop's inputs"
    ours = call(jac, point)
    values = call(loop, point)
    for out, wrt, name in (
        ("qdd", "q", "dqdd_dq"),
        ("qdd", "qd", "dqdd_dqd"),
        ("qdd", "tau_ext", "dqdd_dtau"),
        ("tau", "q", "dtau_dq"),
        ("tau", "qd", "dtau_dqd"),
    ):
        err, tol = error(ours[name], central(loop, point, wrt, out)), bound(ours[name], values[out])
        assert err <= tol, f"{arm}: closed_loop_{law}_jacobian {name} differs by {err:.3g} > {tol:.3g}"
    return ours


def unsaturated_margin(arm: str, law: str, point: dict[str, np.ndarray]) -> float:
    """How far the law's torque is from ±effort on its nearest joint, relative to the effort."""
    loop = by_name(arm)[f"closed_loop_{law}"]
    command = call(loop, {**point, "effort": np.full_like(point["effort"], np.inf)})["tau"].ravel()
    return float(np.min(np.abs(np.abs(command) - point["effort"]) / point["effort"]))


@pytest.mark.parametrize("arm", CLOSED)
@pytest.mark.parametrize("law", functions.CLOSED_LOOP_LAWS)
@pytest.mark.parametrize("plant", ["nominal", "perturbed"])
def test_closed_loop_jacobian_matches_central_differences(arm: str, law: str, plant: str) -> None:
    nominal = functions.nominal_parameters(design(arm).config)
    checked = 0
    for point in states(arm, closed_loop_inputs(arm), seed=7):
        if plant == "nominal":
            point |= {k: v for k, v in nominal.items() if k in point}
        # a difference across a saturation's kink measures neither side: keep 5 % of the effort
        # clear of it (a step of 4e-4 of q moves the high-gain law's torque by some tenths of a percent)
        if unsaturated_margin(arm, law, point) < 0.05:
            continue
        check_jacobian(arm, law, point)
        checked += 1
    assert checked >= STATES // 2


@pytest.mark.parametrize("arm", CLOSED)
def test_saturated_joints_have_no_torque_derivative(arm: str) -> None:
    """A joint whose torque sits at its limit feeds no state back: its rows of ∂τ/∂q and ∂τ/∂q̇
    vanish, the others do not, and the plant's rows still match central differences."""
    (point,) = states(arm, closed_loop_inputs(arm), seed=11)[:1]
    loop = by_name(arm)["closed_loop_hinf_torque"]
    command = call(loop, {**point, "effort": np.full_like(point["effort"], np.inf)})["tau"].ravel()
    effort = np.abs(command) * 1.5 + 1.0
    effort[0] = 0.5 * abs(command[0])  # joint 1 saturated
    point["effort"] = effort
    ours = check_jacobian(arm, "hinf_torque", point)
    for name in ("dtau_dq", "dtau_dqd"):
        assert np.all(ours[name][0] == 0.0), f"{arm}: {name} row 1 of the saturated joint is not zero"
        assert np.any(ours[name][1:] != 0.0), f"{arm}: {name} of the unsaturated joints is zero"


def test_a_wrong_derivative_is_caught() -> None:
    """The comparison can fail: one entry of ∂ID/∂q off by 1e-7 of the Jacobian's size, or the
    derivative taken in the wrong variable, is outside the tolerance."""
    fs = by_name("planar_3link")
    (point,) = states("planar_3link", ("q", "qd", "qdd"), seed=5)[:1]
    ref = central(fs["inverse_dynamics"], point, "q", "tau")
    ours = call(fs["inverse_dynamics_dq"], point)["did_dq"]
    tol = bound(ours, call(fs["inverse_dynamics"], point)["tau"])
    assert error(ours, ref) <= tol
    wrong = ours.copy()
    wrong[1, 2] += 1e-7 * (1.0 + np.max(np.abs(ref)))
    assert error(wrong, ref) > tol
    assert error(call(fs["inverse_dynamics_dqd"], point)["did_dqd"], ref) > tol


def recursive_chain(name: str) -> tuple[spatial.Chain, list[spatial.LinkParams], spatial.Vec]:
    """The spatial chain an arm's recursive algorithms run on, its links and gravity: a shipped arm's
    (for a planar arm, its chain of relative angles), or a Pinocchio test robot's."""
    if name in pinocchio_check.ROBOTS:
        with tempfile.TemporaryDirectory() as tmp:
            cfg = config.load(pinocchio_check.arm_file(Path(tmp), name))
    else:
        cfg = config.load(ARMS / f"{name}.toml")
    if cfg.chain is not None:
        return cfg.chain, spatial.nominal(cfg.chain), cfg.gravity_vector
    links = cfg.links
    chain, params = spatial.planar_chain(
        [lk.mass for lk in links], [lk.length for lk in links], [lk.com for lk in links], [lk.inertia for lk in links]
    )
    return chain, params, spatial.planar_gravity(cfg.gravity.magnitude, cfg.gravity.reference)


# Every shipped arm, and the test robots with continuous joints (kinova) and a prismatic one (panda_finger).
RECURSIVE_CHAINS = (*sorted(p.stem for p in ARMS.glob("*.toml")), "kinova", "panda_finger")


@pytest.mark.parametrize("name", RECURSIVE_CHAINS)
@pytest.mark.parametrize("frame", ["joint", "base"])
def test_recursive_derivatives_equal_ad_of_rnea(name: str, frame: spatial.Frame) -> None:
    """The recursive derivative algorithm of Carpentier and Mansard, in either frame, against
    CasADi's AD of the recursive Newton–Euler graph on the same chain, at 20 seeded states, to
    1e-12 of the size."""
    chain, params, gravity = recursive_chain(name)
    n = len(chain.joints)
    q, qd, qdd = ca.SX.sym("q", n), ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
    tau = spatial.rnea(chain, params, q, qd, qdd, gravity)
    dq, dqd = spatial.rnea_derivatives(chain, params, q, qd, qdd, gravity, frame)
    assert not ca.depends_on(dqd, qdd), "∂τ/∂q̇ does not depend on q̈"
    f = ca.Function("f", [q, qd, qdd], [dq, dqd, ca.jacobian(tau, q), ca.jacobian(tau, qd)])
    rng = np.random.default_rng(20)
    for _ in range(20):
        x = [rng.uniform(-np.pi, np.pi, n), rng.normal(0.0, 2.0, n), rng.normal(0.0, 5.0, n)]
        ours_q, ours_qd, ad_q, ad_qd = (np.array(v) for v in f(*x))
        for ours, ad, what in ((ours_q, ad_q, "∂τ/∂q"), (ours_qd, ad_qd, "∂τ/∂q̇")):
            assert np.max(np.abs(ad)) > 1e-3, f"{name}: {what} is trivially small here"
            assert np.count_nonzero(ours) > n, f"{name}: {what} is nearly empty"
            err = error(ours, ad)
            assert err <= 1e-12, f"{name}: {what} by the recursive algorithm differs from AD by {err:.3g}"
        # the comparison can fail: the two derivatives are not each other
        assert error(ours_q, ad_qd) > 1e-6


@pytest.mark.parametrize("arm", ("ur5", "paper_2link"))
def test_recursive_candidates_are_measured(arm: str) -> None:
    """Each ID and FD derivative records the recursive algorithm's count beside AD's, and the
    shipped one is the cheapest (ties by label)."""
    for name, prefix in (
        ("inverse_dynamics_dq", ""),
        ("inverse_dynamics_dqd", ""),
        ("forward_dynamics_dq", "minv_id_"),
        ("forward_dynamics_dqd", "minv_id_"),
    ):
        s = spec(arm, name)
        for label in (f"{prefix}recursive_cm", f"{prefix}recursive_cm_base"):
            assert label in s.alternatives, f"{arm}: {name} has no {label} candidate"
        assert functions.op_count(s.function) == min(s.alternatives.values())


@pytest.mark.parametrize("arm", (*PLANAR, "ur5", "panda", "so101"))
def test_fused_derivatives_match_the_separate_functions(arm: str) -> None:
    """`inverse_dynamics_derivatives` and `forward_dynamics_derivatives` give, in one call, what
    the separate functions give (to round-off: their graphs may be different derivations), and
    ship their cheapest candidate."""
    fs = by_name(arm)
    n = fs["mass_matrix"].size1_out(0)
    rng = np.random.default_rng(21)
    for _ in range(STATES):
        point = {
            "q": rng.uniform(-np.pi, np.pi, n),
            "qd": rng.normal(0.0, 2.0, n),
            "qdd": rng.normal(0.0, 5.0, n),
            "tau": rng.normal(0.0, 5.0, n),
        }
        for fused, parts in pinocchio_check.FUSED.items():
            outs = call(fs[fused], point)
            for k, part in enumerate(parts):
                ours = outs[fs[fused].name_out(k)]
                ref = call(fs[part], point)[fs[part].name_out(0)]
                assert np.max(np.abs(ref)) > 1e-6, f"{arm}: {part} is trivially zero here"
                err = error(ours, ref)
                assert err <= 1e-11, f"{arm}: {fused} output {k} differs from {part} by {err:.3g}"
    for fused in pinocchio_check.FUSED:
        s = spec(arm, fused)
        assert functions.op_count(s.function) == min(s.alternatives.values())
