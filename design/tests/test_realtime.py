"""The real-time section of a design report: it quotes `make realtime`'s figures only for the model
they were measured on, and `refresh` rewrites a report in place to exactly what a build renders."""

from __future__ import annotations

import copy
import json
import shutil
from pathlib import Path

from design import commit, f32_error, measured, realtime

ROOT = Path(__file__).resolve().parents[2]
IR = ROOT / "design" / "ir"


def record_for(doc: dict, model_hash: str) -> dict:
    """A record of the shape tools/realtime.py writes, for the arm of `doc`, with figures no
    measurement gives (so that a quoted figure is known to come from this record)."""
    law = {"in_range": [1111, 1113], "beyond": [2222, 3333], "max": 3333, "stack": 4444}
    return {
        "stamp": "Written by `make realtime` on 2000-01-01, on a test machine (x86_64, 2 cores).",
        "tools": "`valgrind-0`, `rustc 0`",
        "states": 1000,
        "library_text": 5555,
        "arms": {
            doc["arm"]["name"]: {
                "model_hash": model_hash,
                "code_bytes": 6666,
                "update": {"bytes": 7777, "functions": 3, "panics": [], "indirect": 0, "abort_guard": True},
                "laws": {name: dict(law) for name in realtime.LAWS},
            }
        },
    }


def paper_doc() -> dict:
    return json.loads((IR / "paper_2link.json").read_text(encoding="utf-8"))


def test_the_section_quotes_a_record_of_this_model_only() -> None:
    doc = paper_doc()
    mine = realtime.section(doc, record_for(doc, doc["model_hash"]))
    assert "2000-01-01" in mine and "| hinf_torque | 1111–1113 (0.18%) | 2222–3333 | **3333** | 4444 |" in mine
    assert "6666 bytes" in mine and "not measured" not in mine
    other = realtime.section(doc, record_for(doc, "0" * 64))
    assert "not measured yet" in other and "3333" not in other and "2000-01-01" not in other
    assert realtime.section(doc, None) == other
    # The operation counts come from the IR, measured or not.
    ops = next(f["op_count"] for f in doc["functions"] if f["name"] == "hinf_torque")
    assert f"| hinf_torque | {ops} (" in mine and f"| hinf_torque | {ops} (" in other


def test_refresh_rewrites_the_section_and_the_stamp_as_a_build_renders_them(tmp_path: Path) -> None:
    for suffix in (".json", ".reference.json", ".report.md", ".sha256"):
        shutil.copy(IR / f"paper_2link{suffix}", tmp_path)
    doc = paper_doc()
    record = record_for(doc, doc["model_hash"])
    report = (tmp_path / "paper_2link.report.md").read_text(encoding="utf-8")
    head = report[: report.index(realtime.HEADING)]
    f32 = f32_error.load_record()
    assert measured.refresh(tmp_path, record, f32) == ["paper_2link"]
    assert (tmp_path / "paper_2link.report.md").read_text(encoding="utf-8") == head + measured.tail(doc, record, f32)
    assert commit.stamp_problems(tmp_path, "paper_2link.sha256") == []
    assert measured.refresh(tmp_path, record, f32) == []  # idempotent
    # A record of other code leaves the section saying so.
    stale = copy.deepcopy(record)
    stale["arms"]["paper_2link"]["model_hash"] = "f" * 64
    assert measured.refresh(tmp_path, stale, f32) == ["paper_2link"]
    assert "not measured yet" in (tmp_path / "paper_2link.report.md").read_text(encoding="utf-8")


def test_every_shipped_report_ends_with_the_section_then_the_f32_one() -> None:
    for path in sorted(IR.glob("*.report.md")):
        text = path.read_text(encoding="utf-8")
        assert text.count(realtime.HEADING) == 1, path
        name = path.name.removesuffix(".report.md")
        doc = json.loads((IR / f"{name}.json").read_text(encoding="utf-8"))
        assert text.endswith(measured.current(doc)), path
        assert text.index(realtime.HEADING) < text.index(f32_error.HEADING), path
