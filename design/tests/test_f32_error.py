"""The single-precision section of a design report: it quotes `make f32-error`'s figures only for
the model they were measured on, and `measured.refresh` rewrites it in place to exactly what a
build renders, after the real-time section."""

from __future__ import annotations

import copy
import json
import shutil
from pathlib import Path

from design import commit, f32_error, measured, realtime

ROOT = Path(__file__).resolve().parents[2]
IR = ROOT / "design" / "ir"


def record_for(doc: dict, model_hash: str) -> dict:
    """A record of the shape tools/f32_error.py writes, for the arm of `doc`, with figures no
    measurement gives (so that a quoted figure is known to come from this record)."""
    functions = [
        {"function": f["name"], "p50": 1.25e-11, "p99": 2.5e-11, "max": 5.0e-11, "bound": 7.5e-11}
        for f in doc["functions"]
    ]
    return {
        "stamp": "Written by `make f32-error` on 2000-01-01, on a test machine (x86_64, 2 cores).",
        "date": "2000-01-01",
        "machine": "a test machine (x86_64, 2 cores)",
        "states": 12345,
        "arms": {doc["arm"]["name"]: {"model_hash": model_hash, "functions": functions}},
    }


def paper_doc() -> dict:
    return json.loads((IR / "paper_2link.json").read_text(encoding="utf-8"))


def test_the_section_quotes_a_record_of_this_model_only() -> None:
    doc = paper_doc()
    mine = f32_error.section(doc, record_for(doc, doc["model_hash"]))
    assert mine.startswith(f32_error.HEADING + "\n")
    assert "2000-01-01" in mine and "12345 seeded states" in mine and "not measured" not in mine
    assert "| `hinf_torque` | 1.25e-11 | 2.50e-11 | 5.00e-11 | 7.50e-11 |" in mine
    other = f32_error.section(doc, record_for(doc, "0" * 64))
    assert "not measured yet: `make f32-error`" in other and "5.00e-11" not in other and "2000-01-01" not in other
    assert f32_error.section(doc, None) == other
    # A record of other arms only says nothing of this one.
    elsewhere = record_for(doc, doc["model_hash"])
    elsewhere["arms"] = {"ur5": elsewhere["arms"]["paper_2link"]}
    assert f32_error.section(doc, elsewhere) == other


def test_refresh_rewrites_both_sections_and_the_stamp_as_a_build_renders_them(tmp_path: Path) -> None:
    for suffix in (".json", ".reference.json", ".report.md", ".sha256"):
        shutil.copy(IR / f"paper_2link{suffix}", tmp_path)
    doc = paper_doc()
    rt, record = realtime.load_record(), record_for(doc, doc["model_hash"])
    report = (tmp_path / "paper_2link.report.md").read_text(encoding="utf-8")
    head = report[: report.index(realtime.HEADING)]
    assert measured.refresh(tmp_path, rt, record) == ["paper_2link"]
    text = (tmp_path / "paper_2link.report.md").read_text(encoding="utf-8")
    assert text == head + realtime.section(doc, rt) + "\n" + f32_error.section(doc, record)
    assert text.count(f32_error.HEADING) == 1 and "5.00e-11" in text
    assert commit.stamp_problems(tmp_path, "paper_2link.sha256") == []
    assert measured.refresh(tmp_path, rt, record) == []  # idempotent
    stale = copy.deepcopy(record)
    stale["arms"]["paper_2link"]["model_hash"] = "f" * 64
    assert measured.refresh(tmp_path, rt, stale) == ["paper_2link"]
    text = (tmp_path / "paper_2link.report.md").read_text(encoding="utf-8")
    assert "not measured yet: `make f32-error`" in text and "5.00e-11" not in text


def test_the_record_covers_every_shipped_arm() -> None:
    record = f32_error.load_record()
    assert record is not None, "docs/f32-error.json: run make f32-error"
    for path in sorted(IR.glob("*.json")):
        if path.name.endswith(".reference.json"):
            continue
        doc = json.loads(path.read_text(encoding="utf-8"))
        arm = record["arms"][doc["arm"]["name"]]
        if arm["model_hash"] != doc["model_hash"]:
            continue  # a model changed since: its report says that it is not measured
        names = [f["function"] for f in arm["functions"]]
        assert len(names) == len(set(names)) and names, path
        for f in arm["functions"]:
            assert 0 <= f["p50"] <= f["p99"] <= f["max"] <= f["bound"], (path, f)
