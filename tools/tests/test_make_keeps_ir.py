"""Every entry point leaves an arm's committed IR set as it was when the arm file is rejected:
the IR rule itself, `make design`, `make ARM=`, `make study` and `python -m design build`.

The IR rule is a grouped pattern rule under `.DELETE_ON_ERROR`; without `.PRECIOUS` on its
targets make would delete the arm's committed files when the derivation fails. The test runs the
project's Makefile in a scratch tree whose design/ links to the real package.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ARM = "paper_2link"


ENTRY_POINTS = {
    "the IR rule": ["make", "--no-print-directory", f"design/ir/{ARM}.json"],
    "make design": ["make", "--no-print-directory", "design"],
    "make ARM=": ["make", "--no-print-directory", f"ARM=design/arms/{ARM}.toml"],
    "make study": ["make", "--no-print-directory", "study"],
    "python -m design": [str(ROOT / ".venv/bin/python"), "-m", "design", "build", f"design/arms/{ARM}.toml"],
}


@pytest.mark.skipif(shutil.which("make") is None, reason="needs make")
@pytest.mark.parametrize("entry", ENTRY_POINTS)
def test_rejected_arm_file_keeps_its_committed_ir(tmp_path: Path, entry: str) -> None:
    for name in ("Makefile", "pyproject.toml", ".venv"):
        (tmp_path / name).symlink_to(ROOT / name)
    design = tmp_path / "design"
    design.mkdir()
    for item in (ROOT / "design").iterdir():
        if item.name not in ("arms", "ir", "tests", "__pycache__"):
            (design / item.name).symlink_to(item)
    (design / "ir").mkdir()
    committed = {}
    for suffix in (".json", ".reference.json", ".report.md", ".sha256"):
        src = ROOT / "design" / "ir" / f"{ARM}{suffix}"
        shutil.copy(src, design / "ir" / src.name)
        committed[src.name] = src.read_bytes()
    # The edited arm file is newer than its IR, so make derives it.
    (design / "arms").mkdir()
    arm = (ROOT / "design" / "arms" / f"{ARM}.toml").read_text(encoding="utf-8")
    (design / "arms" / f"{ARM}.toml").write_text(arm.replace("mass = 10.0", "mass = -1.0", 1), encoding="utf-8")
    r = subprocess.run(ENTRY_POINTS[entry], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode != 0
    assert f"design/arms/{ARM}.toml: links[0].mass: must be in [1e-06, 1e+06] [kg], got -1.0" in r.stderr, r.stderr
    assert {p.name: p.read_bytes() for p in (design / "ir").iterdir()} == committed
