"""`hinfgen.simulate` and `hinfgen.run_study` against the CLI: the same run, the same report."""

from __future__ import annotations

import filecmp
import subprocess
from pathlib import Path

import hinfgen
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent.parent
CLI = ROOT / "target/release/hinfgen"


def test_simulate_tracks_and_matches_the_cli() -> None:
    run = hinfgen.simulate("paper_2link", "hinf", q0=[0.1, 0.2], qf=[0.6, 0.5], tf=0.5, horizon=1.0, step=1e-3)
    n = 1001
    assert run["t"].shape == (n,) and run["t"][-1] == pytest.approx(1.0)
    for key in ("q", "qd", "q_ref", "e", "ed", "tau", "u", "w"):
        assert run[key].shape == (n, 2), key
    assert np.array_equal(run["e"], run["q_ref"] - run["q"])
    assert np.max(np.abs(run["e"])) < 1e-9  # the exact model and no disturbance: round-off
    m = run["metrics"]
    assert m["max_e"].shape == (2,) and m["steps"] == 1000
    # A constant disturbance: the H∞ law holds a smaller error than computed torque alone.
    td = [-10.0, 20.0]
    ctc = hinfgen.simulate("paper_2link", "ctc", td=td, r=None, horizon=2.0)
    hinf = hinfgen.simulate(hinfgen.arm("paper_2link"), "hinf", td=td, r=1e-6, horizon=2.0)
    assert np.all(hinf["metrics"]["max_e"] < ctc["metrics"]["max_e"])
    assert hinf["metrics"]["attenuation"] <= hinf["metrics"]["certified_gamma"]
    # The same run as `hinfgen run` (paper study's trajectory, T_d, no friction): its final state.
    out = subprocess.run(
        [str(CLI), "run", "--arm", "paper_2link", "--controller", "ctc", "--repeat", "1"],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    ).stdout
    final = [float(x) for x in out.split("final q: ")[1].split()[0].split(",")]
    deg = np.pi / 180.0
    same = hinfgen.simulate("paper_2link", "ctc", q0=[10 * deg, 15 * deg], qf=[75 * deg, 65 * deg], td=td)
    assert np.array_equal(same["q"][-1], np.array(final))


def test_simulate_a_heavier_plant() -> None:
    arm = hinfgen.arm("ur5")
    params = {"mass": 1.2 * arm.nominal()["mass"]}
    run = hinfgen.simulate(arm, "hinf", params=params, horizon=0.5, tf=0.5, step=1e-3, control_period=2e-3)
    assert np.max(np.abs(run["e"])) > 1e-6  # the model error shows
    assert np.all(np.isfinite(run["tau"]))


def test_run_study_writes_the_clis_report(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)  # the study reads the designs from design/ir, as the CLI does
    study = ROOT / "design/studies/paper.toml"
    cli, py = tmp_path / "cli", tmp_path / "py"
    subprocess.run([str(CLI), "study", str(study), "--out", str(cli)], check=True, cwd=ROOT, capture_output=True)
    lines = hinfgen.run_study(study, py)
    assert lines[-1] == f"wrote {py / 'report.md'}"
    assert (py / "report.md").read_bytes() == (cli / "report.md").read_bytes()
    csv = sorted(p.name for p in (cli / "csv").iterdir())
    assert csv and sorted(p.name for p in (py / "csv").iterdir()) == csv
    _, mismatch, errors = filecmp.cmpfiles(cli / "csv", py / "csv", csv, shallow=False)
    assert not mismatch and not errors


def test_run_study_errors_are_the_clis(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    bad = tmp_path / "bad.toml"
    text = (ROOT / "design/studies/paper.toml").read_text().replace('arm = "paper_2link"', 'arm = "nope"')
    bad.write_text(text)
    cli = subprocess.run(
        [str(CLI), "study", str(bad), "--out", str(tmp_path / "o")], capture_output=True, text=True, cwd=ROOT
    )
    assert cli.returncode == 1 and cli.stderr.startswith("error: ")
    message = cli.stderr.removeprefix("error: ").rstrip("\n")
    with pytest.raises(ValueError) as e:
        hinfgen.run_study(bad, tmp_path / "o")
    assert str(e.value) == message
    with pytest.raises(ValueError) as e:
        hinfgen.run_study(tmp_path / "missing.toml", tmp_path / "o")
    missing = subprocess.run(
        [str(CLI), "study", str(tmp_path / "missing.toml")], capture_output=True, text=True, cwd=ROOT
    )
    assert str(e.value) == missing.stderr.removeprefix("error: ").rstrip("\n")
