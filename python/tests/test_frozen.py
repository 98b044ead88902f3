"""The frozen-configuration linear analysis against python-control: the same plant, feedback and
weights give the same σ curves, poles, disk margins, classical phase margins and zero-order-hold
discretisation; and on the nominal plant the frozen loop's H∞ norm stays under the certified γ*."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import control
import hinfgen
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent.parent
# The paper arm (continuous loop) and the UR5 (sampled at 500 Hz): both kinds of loop.
STUDIES = ("paper", "ur5")
# σ and margins are the same formulas evaluated by two codes: round-off of a 2n-state solve.
RTOL = 1e-9


@pytest.fixture(scope="module", params=STUDIES)
def analysis(request: pytest.FixtureRequest) -> list[dict[str, Any]]:
    study = ROOT / f"design/studies/{request.param}.toml"
    result: list[dict[str, Any]] = hinfgen.frozen_analysis(str(study), ir=str(ROOT / "design/ir"))
    assert result, f"{study}: no controller analysed"
    return result


def closed(p: dict[str, Any]) -> np.ndarray:
    return np.asarray(p["a"] + p["b"] @ p["k"])


def broken_at(a: np.ndarray, b: np.ndarray, k: np.ndarray, j: int, dt: float | None = None) -> Any:
    """Loop transfer L_j = −K_j (sI − A − B K₋ⱼ)⁻¹ B e_j, closed by negative feedback."""
    others = k.copy()
    others[j, :] = 0.0
    args = (a + b @ others, b[:, [j]], -k[[j], :], np.zeros((1, 1)))
    return control.ss(*args) if dt is None else control.ss(*args, dt)


def matched(ours: np.ndarray, theirs: np.ndarray, scale: float) -> float:
    """The largest distance from one of our poles to the nearest of theirs, over `scale`."""
    return float(max(np.min(np.abs(theirs - z)) for z in ours) / scale)


def test_sigma_matches_python_control(analysis: list[dict[str, Any]]) -> None:
    for entry in analysis:
        omega = entry["omega"]
        for p in entry["points"]:
            sys = control.ss(closed(p), p["b"], p["w"], np.zeros((p["w"].shape[0], p["b"].shape[1])))
            fresp = np.asarray(sys.frequency_response(omega).complex)
            sv = np.linalg.svd(np.moveaxis(fresp, -1, 0), compute_uv=False).max(axis=1)
            np.testing.assert_allclose(p["sigma"], sv, rtol=RTOL, err_msg=f"{entry['controller']} t={p['t']}")
            # The refined peak is at least the grid's, and python-control's response agrees there.
            norm, at = p["weighted_error"]
            assert norm >= sv.max() * (1 - RTOL)
            peak = np.asarray(sys.frequency_response([at]).complex)[..., 0]
            assert np.linalg.svd(peak, compute_uv=False).max() == pytest.approx(norm, rel=RTOL)


def test_poles_match_python_control(analysis: list[dict[str, Any]]) -> None:
    for entry in analysis:
        for p in entry["points"]:
            theirs = control.ss(closed(p), p["b"], p["w"], 0).poles()
            scale = float(np.max(np.abs(theirs)))
            # A double pole (computed torque's critically damped pairs) splits by √ε of its size.
            assert matched(p["poles"], theirs, scale) < 1e-6, f"{entry['controller']} t={p['t']}"
            assert matched(theirs, p["poles"], scale) < 1e-6


def test_disk_margins_match_python_control(analysis: list[dict[str, Any]]) -> None:
    for entry in analysis:
        for p in entry["points"]:
            m = p["margins"]
            for j in range(p["k"].shape[0]):
                loop = broken_at(p["a"], p["b"], p["k"], j)
                # python-control's minimum over a dense grid that holds our peak frequency.
                grid = np.unique(np.concatenate([np.logspace(-3, 5, 801), [m["omega"][j]]]))
                dm, dgm, dpm = control.disk_margins(loop, grid, skew=0.0)
                assert m["alpha"][j] == pytest.approx(dm, rel=1e-7), f"{entry['controller']} joint {j + 1}"
                assert 20 * np.log10(m["gain_high"][j]) == pytest.approx(dgm, rel=1e-6)
                assert m["phase_deg"][j] == pytest.approx(dpm, rel=1e-6)
                gm, pm, _, _, wgc, _ = control.stability_margins(loop)
                if np.isfinite(m["classical_phase_deg"][j]) and np.isfinite(pm):
                    assert m["classical_phase_deg"][j] == pytest.approx(pm, abs=1e-6)
                    assert m["crossover"][j] == pytest.approx(wgc, rel=1e-6)


def test_zero_order_hold_matches_python_control(analysis: list[dict[str, Any]]) -> None:
    sampled = [e for e in analysis if e["dt"] is not None]
    if not sampled:
        pytest.skip("this study has no control_period")
    for entry in sampled:
        dt = entry["dt"]
        for p in entry["points"]:
            n2 = p["a"].shape[0]
            d = control.c2d(control.ss(p["a"], p["b"], np.eye(n2), 0), dt, method="zoh")
            s = p["sampled"]
            np.testing.assert_allclose(s["phi"], d.A, rtol=1e-10, atol=1e-12 * np.abs(d.A).max())
            np.testing.assert_allclose(s["gamma"], d.B, rtol=1e-10, atol=1e-12 * np.abs(d.B).max())
            theirs = np.linalg.eigvals(d.A + d.B @ p["k"])
            assert matched(s["poles"], theirs, 1.0) < 1e-6
            assert all(np.abs(s["poles"]) < 1.0), f"{entry['controller']} t={p['t']}: the sampled loop is unstable"
            m = s["margins"]
            for j in range(p["k"].shape[0]):
                loop = broken_at(d.A, d.B, p["k"], j, dt)
                nyquist = np.pi / dt
                grid = np.unique(
                    np.concatenate([np.logspace(-3, np.log10(nyquist), 801)[:-1], [nyquist, m["omega"][j]]])
                )
                dm, _, _ = control.disk_margins(loop, grid, skew=0.0)
                assert m["alpha"][j] == pytest.approx(dm, rel=1e-7), f"{entry['controller']} joint {j + 1}"


def test_nominal_norm_is_within_gamma_star(analysis: list[dict[str, Any]]) -> None:
    """The certificate bounds ‖w → [W x; √r u]‖ on the nominal plant at every configuration."""
    for entry in analysis:
        if entry["plant"] != "nominal":
            continue
        for p in entry["points"]:
            norm = p["performance"][0]
            assert np.isfinite(norm), f"{entry['controller']} t={p['t']}: the frozen loop is unstable"
            assert norm <= entry["gamma"] * (1 + 1e-9), (
                f"{entry['controller']} t={p['t']}: {norm} > γ* {entry['gamma']}"
            )


def test_a_wrong_feedback_is_caught(analysis: list[dict[str, Any]]) -> None:
    """The comparison can fail: a 1e-6 change of one feedback gain moves σ beyond the tolerance."""
    p = analysis[0]["points"][0]
    k = p["k"].copy()
    k[0, 0] *= 1 + 1e-6
    sys = control.ss(p["a"] + p["b"] @ k, p["b"], p["w"], 0)
    fresp = np.asarray(sys.frequency_response(analysis[0]["omega"]).complex)
    sv = np.linalg.svd(np.moveaxis(fresp, -1, 0), compute_uv=False).max(axis=1)
    assert np.max(np.abs(sv - p["sigma"]) / p["sigma"]) > RTOL
