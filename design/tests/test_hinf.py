"""The H∞ certificate: β* (grid and multistart), γ*, the inverse design modes, and their errors."""

import dataclasses

import numpy as np
import pytest

from design import config, functions, hinf
from design.hinf import DesignError

from .conftest import ROOT

RNG = np.random.default_rng(3)


def build(doc):
    return functions.build(config.parse(doc, f"{doc['name']}.toml"))


def brute_force_beta(design, samples=20000):
    cfg = design.config
    mm = next(s.function for s in design.functions if s.function.name() == "mass_matrix")
    prob = hinf.BetaProblem(mm, cfg.n)
    b = hinf.beta_matrix(design.p, design.q, cfg.controller.w)
    qs = RNG.uniform(-np.pi, np.pi, (samples, cfg.n))
    return prob.betas(prob.inverse_masses(qs), b), b, prob


def test_paper_arm_matches_hinf_notes(paper_doc):
    c = build(paper_doc).certificate
    assert c.beta_star == pytest.approx(1.79e-5, rel=2e-3)
    assert c.gamma_star == pytest.approx(4.23e-3, rel=2e-3)
    assert hinf.gamma_star(1e-6, c.beta_star) == pytest.approx(9.73e-4, rel=2e-3)
    assert abs(abs(c.maximiser[1] - c.maximiser[0]) - np.pi) < 1e-6 or abs(c.maximiser[1] - c.maximiser[0]) < 1e-6


@pytest.mark.parametrize("arm", ["paper_2link", "planar_3link"])
def test_grid_beta_is_not_below_any_sample(arm):
    d = functions.build(config.load(f"design/arms/{arm}.toml"))
    sample, b, prob = brute_force_beta(d)
    assert sample.max() <= d.certificate.beta_star * (1 + 1e-12)
    # and the supremum is attained where the certificate says
    assert prob.beta_at(np.array(d.certificate.maximiser), b) == pytest.approx(d.certificate.beta_star, rel=1e-9)


def test_multistart_beta_is_not_below_any_sample():
    d = functions.build(config.load("design/arms/planar_6link.toml"))
    sample, _, _ = brute_force_beta(d, samples=5000)
    assert sample.max() <= d.certificate.beta_star * (1 + 1e-9)
    assert d.certificate.starts == hinf.DEFAULT_STARTS and "multistart" in d.certificate.method


def test_gamma_closed_form(paper_doc):
    paper_doc["controller"]["r"] = 0.01
    c = build(paper_doc).certificate
    assert c.gamma_star == pytest.approx((1 / 0.01 + 1 / c.beta_star) ** -0.5, rel=1e-15)
    assert c.gamma_ctc_star == pytest.approx(np.sqrt(c.beta_star), rel=1e-15)
    assert c.gamma_star < c.gamma_ctc_star


def test_target_gamma_gives_the_largest_certifying_r(paper_doc):
    paper_doc["hinf"] = {"mode": "target_gamma", "target_gamma": 2e-3, "r_min": 1e-9}
    c = build(paper_doc).certificate
    assert c.gamma_star == pytest.approx(2e-3, rel=1e-12)
    assert hinf.gamma_star(c.r * (1 + 1e-6), c.beta_star) > 2e-3  # any larger r no longer certifies
    assert c.r == pytest.approx(1 / (1 / 2e-3**2 - 1 / c.beta_star), rel=1e-12)


def test_target_gamma_infeasible_states_best_achievable(paper_doc):
    paper_doc["hinf"] = {"mode": "target_gamma", "target_gamma": 1e-5, "r_min": 1e-6}
    with pytest.raises(DesignError) as e:
        build(paper_doc)
    best = hinf.gamma_star(1e-6, build({**paper_doc, "hinf": {}}).certificate.beta_star)
    msg = str(e.value)
    assert msg.startswith("paper_2link.toml: hinf.target_gamma: 1e-05 is infeasible with r >= hinf.r_min = 1e-06")
    assert f"The best achievable is γ* = {best:.6g}" in msg


def test_target_gamma_above_ctc_bound(paper_doc):
    paper_doc["hinf"] = {"mode": "target_gamma", "target_gamma": 1.0}
    with pytest.raises(DesignError, match=r"hinf.target_gamma: 1 >= γ_ctc\* = 0.00423303: computed torque alone"):
        build(paper_doc)


def test_optimal_q_scale_minimises_gamma(paper_doc):
    paper_doc["controller"]["r"] = 1e-5
    paper_doc["hinf"] = {"mode": "optimal_q_scale", "q_scale_min": 0.011, "q_scale_max": 50.0}
    d = build(paper_doc)
    s_opt, g_opt = d.certificate.q_scale, d.certificate.gamma_star
    # W = I, Q = 100 s I: β*(s) ∝ s² / (100 s − 1), smallest at s = 0.02, an interior optimum.
    assert s_opt == pytest.approx(0.02, rel=1e-3)
    np.testing.assert_allclose(d.q, s_opt * 100.0 * np.eye(4))
    for s in [0.011, 0.015, 0.05, 0.1, 1.0, 50.0, s_opt * 0.9, s_opt * 1.1]:
        doc = {**paper_doc, "controller": {**paper_doc["controller"], "q": 100.0 * s}, "hinf": {}}
        assert build(doc).certificate.gamma_star >= g_opt * (1 - 1e-6), s


def test_optimal_q_scale_lower_bound_must_keep_q_minus_wtw_pd(paper_doc):
    paper_doc["hinf"] = {"mode": "optimal_q_scale", "q_scale_min": 0.001, "q_scale_max": 1.0}
    pattern = r"hinf.q_scale_min, controller.q, controller.w: .* smallest eigenvalue is -0.9"
    with pytest.raises(DesignError, match=pattern):
        build(paper_doc)


@pytest.mark.parametrize(
    "hdoc,message",
    [
        ({"mode": "best"}, "hinf.mode: must be one of 'fixed_r', 'target_gamma', 'optimal_q_scale', got 'best'"),
        ({"mode": "target_gamma"}, "hinf.target_gamma: missing required key (mode = 'target_gamma')"),
        (
            {"mode": "target_gamma", "target_gamma": -1.0},
            "hinf.target_gamma: must be in [1e-09, 1e+09] [rad, rad/s per N m], got -1.0",
        ),
        ({"target_gamma": 1e-3}, "hinf.target_gamma: only allowed with mode = 'target_gamma'"),
        ({"mode": "optimal_q_scale", "q_scale_min": 1.0}, "hinf.q_scale_max: missing required key"),
        (
            {"mode": "optimal_q_scale", "q_scale_min": 2.0, "q_scale_max": 1.0},
            "hinf.q_scale_max: must be >= hinf.q_scale_min = 2.0, got 1.0",
        ),
        ({"grid": 4}, "hinf.grid: must be an integer >= 16, got 4"),
        ({"starts": 1.5}, "hinf.starts: must be an integer >= 1, got float"),
        ({"grid": 100_000_000}, "hinf.grid: at most 1000000 for n = 2 (1000000 configurations), got 100000000"),
        ({"starts": 100_000_000}, "hinf.starts: at most 1000, got 100000000"),
        ({"colour": 1}, "hinf.colour: unknown key"),
        (
            {"mode": "target_gamma", "target_gamma": 1e-300},
            "hinf.target_gamma: must be in [1e-09, 1e+09] [rad, rad/s per N m], got 1e-300",
        ),
        (
            {"mode": "optimal_q_scale", "q_scale_min": 1e-300, "q_scale_max": 1.0},
            "hinf.q_scale_min: must be in [1e-09, 1e+09] [-], got 1e-300",
        ),
        ({"control_period": 1e300}, "hinf.control_period: must be in [1e-09, 1000] [s], got 1e+300"),
    ],
)
def test_invalid_hinf_settings(paper_doc, hdoc, message):
    paper_doc["hinf"] = hdoc
    with pytest.raises(config.ConfigError) as e:
        config.parse(paper_doc, "paper_2link.toml")
    assert str(e.value).startswith("paper_2link.toml: " + message)


def test_r_is_designed_in_target_mode(paper_doc):
    paper_doc["controller"]["r"] = 1.0
    paper_doc["hinf"] = {"mode": "target_gamma", "target_gamma": 1e-3}
    with pytest.raises(config.ConfigError, match="controller.r: must not be set when hinf.mode = 'target_gamma'"):
        config.parse(paper_doc, "paper_2link.toml")


def test_grid_of_a_three_link_arm_is_limited_by_its_square():
    doc = config.tomllib.loads(open("design/arms/planar_3link.toml").read())
    doc["hinf"] = {"grid": 1000}
    assert config.parse(doc, "planar_3link.toml").hinf.grid == 1000
    doc["hinf"] = {"grid": 1001}
    with pytest.raises(
        config.ConfigError, match=r"^planar_3link.toml: hinf.grid: at most 1000 for n = 3 \(1000000 conf"
    ):
        config.parse(doc, "planar_3link.toml")


def test_grid_is_for_small_arms_only():
    doc = config.tomllib.loads(open("design/arms/planar_6link.toml").read())
    doc["hinf"] = {"grid": 100}
    with pytest.raises(config.ConfigError, match=r"hinf.grid: only used for n <= 3 \(this arm has n = 6\)"):
        config.parse(doc, "planar_6link.toml")


def _paper_with(hinf_table):
    import copy
    import tomllib

    doc = tomllib.loads((ROOT / "design/arms/paper_2link.toml").read_text())
    doc = copy.deepcopy(doc)
    doc["hinf"] = hinf_table
    return config.parse(doc, "design/arms/paper_2link.toml")


def test_control_period_within_the_limit_is_accepted():
    d = functions.build(_paper_with({"control_period": 0.05}))
    assert d.sampling.max_period >= 0.05


def test_control_period_beyond_the_limit_is_an_error():
    with pytest.raises(hinf.DesignError) as e:
        functions.build(_paper_with({"control_period": 0.2}))
    msg = str(e.value)
    assert msg.startswith(
        "design/arms/paper_2link.toml: controller.r, hinf.control_period: the designed loop (r = 1) is stable only"
    )
    assert "not 0.2 s" in msg
    assert msg.endswith(
        "even computed torque alone is unstable at it: lower controller.kp and controller.kv or sample faster"
    )


def test_control_period_limited_by_r_states_the_r_that_works():
    """The error gives the smallest r (two digits, rounded up) whose loop is stable at 1.25 × the
    period, and a design with that r is accepted with that margin."""
    cfg = _paper_with({"control_period": 0.01})
    small = dataclasses.replace(cfg, controller=dataclasses.replace(cfg.controller, r=1e-7, r_given=True))
    with pytest.raises(hinf.DesignError) as e:
        functions.build(small)
    msg = str(e.value)
    assert "the designed loop (r = 1e-07) is stable only for control periods <= " in msg, msg
    r_ok = float(msg.split("controller.r = ")[1].split(" ")[0])
    assert msg.endswith(
        f"controller.r = {r_ok:.2g} or more is stable at 1.25 × that period; or lower the gains, or sample faster"
    )
    ok = functions.build(dataclasses.replace(cfg, controller=dataclasses.replace(cfg.controller, r=r_ok, r_given=True)))
    assert ok.sampling.max_period >= 1.25 * 0.01


def test_target_gamma_infeasible_at_the_period_states_the_best_gamma():
    with pytest.raises(hinf.DesignError) as e:
        functions.build(_paper_with({"mode": "target_gamma", "target_gamma": 1e-3, "control_period": 0.01}))
    msg = str(e.value)
    assert "hinf.target_gamma, hinf.control_period: γ = 0.001 needs r = " in msg
    best = float(msg.split("γ* = ")[1].split(" ")[0])
    r_best = float(msg.split("(r = ")[1].rstrip(")"))
    assert 1e-3 < best < d_ctc_gamma()
    # The stated r is the smallest whose sampled loop allows the period, and it certifies the stated γ*.
    d = functions.build(_paper_with({"control_period": 0.01}))
    assert abs(hinf.gamma_star(r_best, d.certificate.beta_star) - best) <= 1e-5 * best


def d_ctc_gamma() -> float:
    return functions.build(_paper_with({})).certificate.gamma_ctc_star


def _paper_at(hinf_table, r=1e-5, q_scale=1.0):
    """The paper arm at r with Q = q_scale · Q_file and the given [hinf] table."""
    import copy
    import tomllib

    doc = copy.deepcopy(tomllib.loads((ROOT / "design/arms/paper_2link.toml").read_text()))
    doc["controller"]["r"] = r
    doc["controller"]["q"] = q_scale * doc["controller"]["q"]
    doc["hinf"] = hinf_table
    return config.parse(doc, "design/arms/paper_2link.toml")


def _paper_q_scale(hinf_table):
    """The paper arm at r = 1e-5 with Q = s · Q_file searched over s in [0.011, 50] (optimum 0.02)."""
    return _paper_at({"mode": "optimal_q_scale", "q_scale_min": 0.011, "q_scale_max": 50.0, **hinf_table})


def _period_at_scale(d, s, r):
    """The longest stable period of design d's arm with Q = s · Q_file at r, at d's configurations."""
    from design import control, sampling

    fns = {f.function.name(): f.function for f in d.functions}
    ctl = d.config.controller
    p = control.solve_lyapunov(d.a, s * ctl.q)
    return sampling.analyse(
        fns["mass_matrix"], fns["gravity"], ctl.kp, ctl.kv, p, r, [d.certificate.maximiser]
    ).max_period


def test_optimal_q_scale_keeps_to_the_control_period():
    """Without a period the optimum is s = 0.02 (test_optimal_q_scale_minimises_gamma), whose loop
    allows 0.0931 s; γ* falls towards s = 0.02, so at 0.094 s the search ends at the largest scale
    the period allows, and a scale 1 % above it is unstable at the period."""
    d = functions.build(_paper_q_scale({"control_period": 0.094}))
    s = d.certificate.q_scale
    assert 0.011 < s < 0.02
    assert d.sampling.max_period >= 0.094
    assert _period_at_scale(d, s * 1.01, 1e-5) < 0.094
    assert any("control_period = 0.094 s allows Q scales <= " in note for note in d.certificate.notes)


def test_optimal_q_scale_infeasible_at_the_period_states_the_best_gamma():
    """At 0.097 s no scale in [0.011, 50] is slow enough at r = 1e-5 (q_scale_min allows
    0.0958 s): one line naming the fields, and the best γ* with r free, which a design with the
    stated scale and r attains, stable at the period."""
    with pytest.raises(DesignError) as e:
        functions.build(_paper_q_scale({"control_period": 0.097}))
    msg = str(e.value)
    assert "\n" not in msg
    assert msg.startswith(
        "design/arms/paper_2link.toml: hinf.q_scale_min, hinf.q_scale_max, hinf.control_period: no Q scale in "
        "[0.011, 50] gives a loop stable at 0.097 s with r = 1e-05 (at q_scale_min it is stable only for control "
        "periods <= 0.0958"
    ), msg
    best = float(msg.split("γ* = ")[1].split(" ")[0])
    s_best = float(msg.split("(Q scale ")[1].split(",")[0])
    r_best = float(msg.split(", r = ")[-1].split(")")[0])
    assert 0.011 <= s_best <= 50.0
    # r is printed to 6 digits, which may round it below the stable end: 1e-5 above it.
    d = functions.build(_paper_at({"control_period": 0.097}, r=r_best * (1 + 1e-5), q_scale=s_best))  # else refused
    assert d.sampling.max_period >= 0.097
    # The stated γ* is from the search's grid of β; the design's refined β* is within 1e-4 of it.
    assert d.certificate.gamma_star == pytest.approx(best, rel=1e-4)


def test_the_design_search_shows_progress_unless_quiet(tmp_path):
    """A long β* search prints its progress on stderr (every step at interval 0); --quiet prints none."""
    import os
    import subprocess
    import sys

    env = {**os.environ, "HINFGEN_PROGRESS_INTERVAL": "0"}
    args = [sys.executable, "-m", "design", "build", "design/arms/planar_4link.toml", "--out", str(tmp_path / "ir")]
    loud = subprocess.run([*args, "--no-reference"], cwd=ROOT, env=env, capture_output=True, text=True, check=True)
    lines = [x for x in loud.stderr.splitlines() if x.startswith("  planar_4link: β* multistart, start ")]
    assert len(lines) >= 10, loud.stderr
    assert "best " in lines[-1] and lines[-1].endswith(" s)"), lines[-1]
    quiet = subprocess.run([*args, "--quiet"], cwd=ROOT, env=env, capture_output=True, text=True, check=True)
    assert quiet.stderr == ""


def test_a_loop_stable_at_no_period_is_refused_with_its_remedy():
    """A light arm with the default r: the H∞ input on a wrist of grams makes the loop so fast
    that no control period is stable; the design refuses it, naming the arm file, rather than
    write an IR that codegen rejects."""
    # (mass [kg], length [m], inertia [kg m²]) of each link, the wrist last
    links = [(0.12, 0.11, 1.2e-4), (0.09, 0.10, 7.5e-5), (0.05, 0.08, 2.7e-5), (0.02, 0.05, 4.2e-6)]
    links.append((0.004, 0.03, 3e-7))
    doc = {
        "name": "hobby5",
        "angles": "relative",
        "gravity": {"magnitude": 9.81, "reference": "horizontal"},
        "links": [{"mass": m, "length": ln, "com": ln / 2, "inertia": i} for m, ln, i in links],
        "controller": {"kp": 100.0, "kv": 20.0, "q": 50.0},
    }
    with pytest.raises(hinf.DesignError) as e:
        functions.build(config.parse(doc, "design/arms/hobby5.toml"))
    msg = str(e.value)
    head = "design/arms/hobby5.toml: controller.r: the designed loop (r = 1) is stable at no control period"
    assert msg.startswith(head), msg
    assert "set hinf.control_period" in msg
    # With the period set, the design states the r it needs.
    doc["hinf"] = {"control_period": 0.001}
    with pytest.raises(hinf.DesignError, match=r"controller\.r = [0-9.e+]+ or more is stable"):
        functions.build(config.parse(doc, "design/arms/hobby5.toml"))
