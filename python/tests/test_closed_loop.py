"""The closed-loop functions from Python: the law, its saturation and the plant in one call,
returning (qdd, tau, u). Each output matches CasADi's reference values for every arm, a batch
equals the loop of single calls bit for bit, and `out=` holds the stacked outputs."""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import hinfgen
import numpy as np
import pytest

from .test_functions import from_flat

ROOT = Path(__file__).resolve().parent.parent.parent
LAWS = ("closed_loop_computed_torque", "closed_loop_hinf_torque")
DESIGN = ("kp", "kv", "p21", "p22", "r")
# The laws' and the forward dynamics' tolerance against CasADi (test_functions.py).
TOLERANCE = 1e-10


def split(arm: hinfgen.Arm, inputs: Mapping[str, Any]) -> tuple[list[Any], dict[str, Any], dict[str, Any]]:
    """Signals (positional), parameters and design (keywords) of a closed-loop call."""
    f = getattr(arm, LAWS[0])
    signals = [inputs[i] for i in f.inputs if i not in arm.param_names and i not in DESIGN]
    params = {i: inputs[i] for i in arm.param_names if i in inputs}
    design = {i: inputs[i] for i in DESIGN if i in inputs}
    return signals, params, design


@pytest.mark.parametrize("name", hinfgen.arms())
def test_closed_loop_matches_casadi(name: str) -> None:
    arm = hinfgen.arm(name)
    ref = json.loads((ROOT / f"design/ir/{name}.reference.json").read_text())
    assert set(LAWS) <= set(arm.functions)
    for law in LAWS:
        values = ref["functions"][law]
        for k in range(ref["samples"]):
            given = {i: from_flat(v[k], arm.n) for i, v in values["inputs"].items()}
            signals, params, design = split(arm, given)
            got = getattr(arm, law)(*signals, params, **design)
            assert isinstance(got, tuple) and len(got) == 3
            for out, value in zip(("qdd", "tau", "u"), got, strict=True):
                want = np.array(values["outputs"][out][k])
                assert value.shape == (arm.n,)
                err = float(np.max(np.abs(value - want)) / (1.0 + np.max(np.abs(want))))
                assert err <= TOLERANCE, f"{name}: {law} {out} at sample {k} differs from CasADi by {err:.3g}"


JACOBIAN = ("dqdd_dq", "dqdd_dqd", "dqdd_dtau", "dtau_dq", "dtau_dqd")


@pytest.mark.parametrize("name", hinfgen.arms())
def test_closed_loop_jacobians_match_casadi(name: str) -> None:
    """closed_loop_<law>_jacobian takes the closed loop's arguments and returns five n × n
    matrices, CasADi's values."""
    arm = hinfgen.arm(name)
    ref = json.loads((ROOT / f"design/ir/{name}.reference.json").read_text())
    for law in LAWS:
        f = getattr(arm, law + "_jacobian")
        assert list(f.inputs) == list(getattr(arm, law).inputs) and tuple(f.outputs) == JACOBIAN
        values = ref["functions"][law + "_jacobian"]
        for k in range(0, ref["samples"], 4):
            given = {i: from_flat(v[k], arm.n) for i, v in values["inputs"].items()}
            signals, params, design = split(arm, given)
            got = f(*signals, params, **design)
            assert isinstance(got, tuple) and len(got) == len(JACOBIAN)
            for out, value in zip(JACOBIAN, got, strict=True):
                want = from_flat(values["outputs"][out][k], arm.n)
                assert value.shape == (arm.n, arm.n)
                err = float(np.max(np.abs(value - want)) / (1.0 + np.max(np.abs(want))))
                assert err <= TOLERANCE, f"{name}: {law}_jacobian {out} at sample {k} differs from CasADi by {err:.3g}"
        stacked = np.empty((5, arm.n, arm.n))
        assert f(*signals, params, **design, out=stacked) is stacked
        assert np.array_equal(stacked, np.stack(got))


@pytest.mark.parametrize("name", ["paper_2link", "panda"])
def test_closed_loop_batch_equals_the_loop_and_out(name: str) -> None:
    arm = hinfgen.arm(name)
    rng = np.random.default_rng(11)
    n, states = arm.n, 50
    c = arm.constants
    lo, hi = np.maximum(c["Q_MIN"], -3.0), np.minimum(c["Q_MAX"], 3.0)
    signals = [
        rng.uniform(lo, hi, (states, n)),
        rng.normal(0.0, 2.0, (states, n)),
        rng.uniform(lo, hi, (states, n)),
        rng.normal(0.0, 2.0, (states, n)),
        rng.normal(0.0, 5.0, (states, n)),
        rng.normal(0.0, 5.0, (states, n)),
        np.tile(c["EFFORT"], (states, 1)),
    ]
    params = arm.nominal()
    for law in LAWS:
        f = getattr(arm, law)
        batched = f(*signals, params)
        loop = [f(*(x[i] for x in signals), params) for i in range(states)]
        for k, part in enumerate(batched):
            looped = np.array([one[k] for one in loop])
            assert part.shape == (states, n)
            assert np.array_equal(part.view(np.uint64), looped.view(np.uint64)), f"{name}: {law} output {k}"
        out = np.empty((states, 3, n))
        assert f(*signals, params, out=out) is out
        for k, part in enumerate(batched):
            assert np.array_equal(out[:, k, :], part)
