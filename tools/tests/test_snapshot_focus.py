"""Snapshots are focused: changing one gain of the paper arm changes exactly the snapshot of the
module's constants. The controllers take the design at run time, so neither they nor any
dynamics function change.

The test derives the edited arm into a scratch directory, has hinfgen-codegen cut its module
into the snapshot sections, and compares each with the committed snapshot.
"""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CODEGEN = ROOT / "target" / "release" / "hinfgen-codegen"
SNAPSHOTS = ROOT / "codegen" / "tests" / "snapshots"


def snapshot_body(path: Path) -> str:
    """An insta snapshot without its header (`---` … `---`)."""
    text = path.read_text(encoding="utf-8")
    _, _, body = text.split("---\n", 2)
    return body


def sections(tmp: Path, arm_text: str) -> dict[str, str]:
    arm = tmp / "paper_2link.toml"
    arm.write_text(arm_text, encoding="utf-8")
    ir_dir = tmp / "ir"
    subprocess.run(
        [sys.executable, "-m", "design", "build", "--quiet", "--no-reference", "--out", str(ir_dir), str(arm)],
        cwd=ROOT,
        check=True,
    )
    out = tmp / "sections"
    subprocess.run([str(CODEGEN), "--module", str(ir_dir / "paper_2link.json"), "--sections", str(out)], check=True)
    return {p.stem.split("__", 1)[1]: p.read_text(encoding="utf-8") for p in sorted(out.glob("*.rs"))}


@pytest.mark.skipif(not CODEGEN.exists(), reason="needs target/release/hinfgen-codegen (make test builds it)")
def test_one_gain_changes_exactly_the_affected_snapshots(tmp_path: Path) -> None:
    original = (ROOT / "design" / "arms" / "paper_2link.toml").read_text(encoding="utf-8")
    edited = original.replace("kp = 100.0 ", "kp = 120.0 ", 1)
    assert edited != original
    committed = {p.stem.split("__", 1)[1]: snapshot_body(p) for p in sorted(SNAPSHOTS.glob("paper_2link__*.snap"))}
    got = sections(tmp_path, edited)
    assert set(got) == set(committed), "the edit must not add or remove sections"
    changed = {name for name in got if got[name] != committed[name]}
    assert changed == {"constants"}


@pytest.mark.skipif(not CODEGEN.exists(), reason="needs target/release/hinfgen-codegen (make test builds it)")
def test_unedited_arm_changes_only_the_banner(tmp_path: Path) -> None:
    original = (ROOT / "design" / "arms" / "paper_2link.toml").read_text(encoding="utf-8")
    committed = {p.stem.split("__", 1)[1]: snapshot_body(p) for p in sorted(SNAPSHOTS.glob("paper_2link__*.snap"))}
    got = sections(tmp_path, original)
    changed = {name for name in got if got[name] != committed[name]}
    assert changed <= {"constants"}
    # Only the banner names the scratch paths.
    new, old = got["constants"].splitlines(), committed["constants"].splitlines()
    assert len(new) == len(old)
    assert all(a == b or a.startswith("//! ") for a, b in zip(new, old, strict=True))
