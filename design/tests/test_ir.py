"""The IR: bytes are deterministic across processes and hash seeds, op names are stable, and a
failing arm writes nothing. (That the committed IR is fresh is `make check`'s one job.)"""

import json
import os
import subprocess
import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from design import ir, reference, ssa

ROOT = Path(__file__).resolve().parents[2]
ARM_FILES = sorted((ROOT / "design" / "arms").glob("*.toml"))
KNOWN_OPS = {"input", "output", "const"} | set(ssa.UNARY.values()) | set(ssa.BINARY.values())


def build(out: Path, seed: str, *arms) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONHASHSEED": seed}
    return subprocess.run(
        [sys.executable, "-m", "design", "build", "--quiet", "--out", str(out), *arms],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
    )


def test_bytes_identical_in_new_processes_and_hash_seeds(tmp_path):
    arms = [str(p.relative_to(ROOT)) for p in ARM_FILES]
    for seed in ("0", "4242"):
        r = build(tmp_path / seed, seed, *arms)
        assert r.returncode == 0, r.stderr
    for a in sorted((tmp_path / "0").iterdir()):
        assert a.read_bytes() == (tmp_path / "4242" / a.name).read_bytes(), a.name


def test_ir_is_self_describing():
    doc = json.loads((ROOT / "design/ir/paper_2link.json").read_text())
    assert doc["schema_version"] == ir.SCHEMA_VERSION
    assert len(doc["input_hash"]) == 64

    def keys(x):
        if isinstance(x, dict):
            for k, v in x.items():
                yield k
                yield from keys(v)
        elif isinstance(x, list):
            for v in x:
                yield from keys(v)

    assert not [k for k in keys(doc) if "time" in k or "date" in k], "the IR must carry no timestamps"
    names = [f["name"] for f in doc["functions"]]
    assert names[:3] == ["mass_matrix", "coriolis_matrix", "coriolis_vector"]
    for f in doc["functions"]:
        assert all(i["op"] in KNOWN_OPS for i in f["instructions"]), f["name"]
        assert f["op_count"] == sum(f["op_counts"].values())
        assert all(p["name"] and p["shape"] and p["unit"] for p in f["inputs"] + f["outputs"])


def test_forward_dynamics_forms_no_inverse_and_cse_applied():
    doc = json.loads((ROOT / "design/ir/planar_6link.json").read_text())
    fd = next(f for f in doc["functions"] if f["name"] == "forward_dynamics")
    # An LDLᵀ solve of a 6x6 system inverts each pivot once: pivots 1-5 divide two or more
    # entries, so each becomes one reciprocal; the last divides once. A symbolic inverse would
    # need far more.
    assert (fd["op_counts"]["inv"], fd["op_counts"].get("div", 0)) == (5, 1)
    sins = fd["op_counts"]["sin"]
    assert sins == 6, "one sine per absolute angle: common subexpressions were not eliminated"


def test_a_shared_divisor_is_inverted_once():
    x, d = ca.SX.sym("x", 3), ca.SX.sym("d")
    exprs = [x[0] / d, (x[1] + 1) / d, 1 / d, x[2] / (d + 1), x[2] / d]
    f = ca.Function("f", [x, d], [ca.vertcat(*exprs)])
    instrs = ssa.instructions(f)
    counts = ssa.op_counts(instrs)
    # the graph's own 1/d is the one reciprocal; x2 / (d + 1) divides by another divisor once
    assert (counts["inv"], counts["div"], counts["mul"]) == (1, 1, 3)
    assert ssa.op_count(f) == sum(counts.values())
    assert [i["out"] for i in instrs if "out" in i] == list(range(sum(1 for i in instrs if "out" in i)))
    values = evaluate(instrs, [np.array([0.3, -1.7, 2.9]), np.array([0.7])])
    np.testing.assert_allclose(values, np.array(f(np.array([0.3, -1.7, 2.9]), 0.7)).ravel(), rtol=4e-16, atol=0)


def evaluate(instrs: list[dict], inputs: list[np.ndarray]) -> np.ndarray:
    """The instruction list run in NumPy: the few ops the reciprocal test uses."""
    t: dict[int, float] = {}
    out: dict[int, float] = {}
    binary = {"add": np.add, "sub": np.subtract, "mul": np.multiply, "div": np.divide}
    for i in instrs:
        op = i["op"]
        if op == "input":
            t[i["out"]] = float(inputs[i["input"]][i["nz"]])
        elif op == "const":
            t[i["out"]] = i["value"]
        elif op == "inv":
            t[i["out"]] = 1.0 / t[i["args"][0]]
        elif op in binary:
            t[i["out"]] = float(binary[op](t[i["args"][0]], t[i["args"][1]]))
        elif op == "output":
            out[i["nz"]] = t[i["arg"]]
        else:
            raise AssertionError(op)
    return np.array([out[k] for k in sorted(out)])


def test_failing_arm_leaves_output_untouched(tmp_path):
    bad = tmp_path / "bad_arm.toml"
    bad.write_text(
        (ROOT / "design/arms/paper_2link.toml")
        .read_text()
        .replace('name = "paper_2link"', 'name = "bad_arm"')
        .replace("mass = 10.0", "mass = -1.0", 1)
    )
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.json").write_text("{}")
    r = build(out, "0", "design/arms/paper_2link.toml", str(bad))
    assert r.returncode == 1
    assert "bad_arm.toml: links[0].mass: must be in [1e-06, 1e+06] [kg], got -1.0" in r.stderr
    assert sorted(p.name for p in out.iterdir()) == ["keep.json"]


def test_check_mode_reports_stale(tmp_path):
    r = build(tmp_path, "0", "design/arms/paper_2link.toml")
    assert r.returncode == 0
    (tmp_path / "paper_2link.json").write_text("{}\n")
    env = {**os.environ}
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "design",
            "build",
            "--check",
            "--quiet",
            "--out",
            str(tmp_path),
            "design/arms/paper_2link.toml",
        ],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 1
    assert "paper_2link.json differs" in r.stderr and "run `make design`" in r.stderr, r.stderr


@pytest.mark.parametrize("path", ARM_FILES, ids=lambda p: p.stem)
def test_reference_covers_every_function(path):
    doc = json.loads((ROOT / "design" / "ir" / f"{path.stem}.reference.json").read_text())
    arm_ir = json.loads((ROOT / "design" / "ir" / f"{path.stem}.json").read_text())
    assert doc["samples"] == reference.SAMPLES
    assert sorted(doc["functions"]) == sorted(f["name"] for f in arm_ir["functions"])
    for name, e in doc["functions"].items():
        assert all(len(rows) == reference.SAMPLES for rows in [*e["inputs"].values(), *e["outputs"].values()]), name


def test_names_meeting_after_case_conversion_are_refused_before_writing(tmp_path):
    other = tmp_path / "paper2link.toml"
    other.write_text(
        (ROOT / "design/arms/paper_2link.toml").read_text().replace('name = "paper_2link"', 'name = "paper2link"')
    )
    out = tmp_path / "out"
    r = build(out, "0", "design/arms/paper_2link.toml", str(other))
    assert r.returncode == 1
    assert (
        f"{other}: name: 'paper2link' and 'paper_2link' (design/arms/paper_2link.toml) both become the type Paper2link"
        in r.stderr
    )
    assert not out.exists() or not list(out.iterdir())


def test_another_file_with_an_arms_name_does_not_replace_its_ir(tmp_path):
    out = tmp_path / "out"
    assert build(out, "0", "design/arms/paper_2link.toml").returncode == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    other = tmp_path / "elsewhere" / "paper_2link.toml"
    other.parent.mkdir()
    other.write_text((ROOT / "design/arms/paper_2link.toml").read_text().replace("kp = 100.0 ", "kp = 300.0 ", 1))
    r = build(out, "0", str(other))
    assert r.returncode == 1
    assert r.stderr.strip().splitlines() == [
        f"error: {other}: name: {out / 'paper_2link.json'} is the IR of design/arms/paper_2link.toml; deriving this "
        "file would replace that arm's IR, reference values and design report. Give it another name, build it "
        "into another --out, or pass --replace"
    ]
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    # The arm's own file rebuilds in place, and --replace says the user means it.
    assert build(out, "0", "design/arms/paper_2link.toml").returncode == 0
    r = build(out, "0", "--replace", str(other))
    assert r.returncode == 0, r.stderr
    assert json.loads((out / "paper_2link.json").read_text())["source"] == str(other)


def test_summary_of_a_truncated_ir_is_one_line(tmp_path):
    bad = tmp_path / "paper_2link.json"
    bad.write_text((ROOT / "design/ir/paper_2link.json").read_text()[:1000])
    r = subprocess.run([sys.executable, "-m", "design", "summary", str(bad)], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 1
    assert r.stderr.startswith(f"error: {bad}: not a readable IR file (JSONDecodeError"), r.stderr
    assert r.stderr.count("\n") == 1


def test_output_folder_that_is_a_file(tmp_path):
    out = tmp_path / "out"
    out.write_text("")
    r = build(out, "0", "design/arms/paper_2link.toml")
    assert r.returncode == 1
    assert r.stderr.startswith(f"error: {out}: cannot write the IR: "), r.stderr
    assert "nothing was changed" in r.stderr


def test_masses_out_of_range_name_the_file(tmp_path):
    bad = tmp_path / "huge.toml"
    bad.write_text(
        (ROOT / "design/arms/paper_2link.toml")
        .read_text()
        .replace('name = "paper_2link"', 'name = "huge"')
        .replace("mass = 10.0", "mass = 1e308", 1)
    )
    r = build(tmp_path / "out", "0", str(bad))
    assert r.returncode == 1
    assert r.stderr.startswith(f"error: {bad}: "), r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize(("field", "value"), [("mass", "1e-300"), ("mass", "1e-200"), ("length", "1e200")])
def test_numbers_out_of_range_are_one_line(tmp_path, field, value):
    """A value that makes the numerics singular or overflow ends in one line naming the file and
    the links, never in a traceback or a wall of NumPy warnings, and writes nothing."""
    bad = tmp_path / "tiny.toml"
    bad.write_text(
        (ROOT / "design/arms/paper_2link.toml")
        .read_text()
        .replace('name = "paper_2link"', 'name = "tiny"')
        .replace(f"{field} = {'10.0' if field == 'mass' else '4.0'}", f"{field} = {value}", 1)
    )
    r = build(tmp_path / "out", "0", str(bad))
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and r.stderr.startswith(f"error: {bad}: links"), r.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("arm", [p.stem for p in ARM_FILES])
def test_exports_carry_the_numbers_the_sections_record(arm):
    """The module constants (`exports`, which codegen prints) are read off the IR's own sections."""
    doc = json.loads((ROOT / f"design/ir/{arm}.json").read_text())
    assert doc["exports"] == ir.exports_ir(doc)
    ex = {e["name"]: e for e in doc["exports"]}
    assert ex["BETA_STAR"]["value"] == doc["certificate"]["beta_star"]
    assert ex["P"]["value"] == doc["constants"]["p"] and ex["P"]["shape"] == [2 * doc["arm"]["n"]] * 2
    assert ex["MAX_CONTROL_PERIOD"]["value"] == doc["sampling"]["max_period"]
    trait = [e["name"] for e in doc["exports"] if "trait_doc" in e]
    assert trait[0] == "NAME" and "BETA_STAR" in trait and "GAMMA_STAR" in trait
    for e in doc["exports"]:
        assert e["doc"] and (not e["unit"] or any(f"unit {e['unit']}" in line for line in e["doc"])), e["name"]


def test_joint_limits_are_exported_with_infinities_where_none():
    """Q_MIN, Q_MAX and QD_MAX: the URDF's numbers, and -inf / null (+inf) where the arm gives none."""
    panda = {e["name"]: e for e in json.loads((ROOT / "design" / "ir" / "panda.json").read_text())["exports"]}
    assert panda["Q_MIN"]["value"][3] == -3.0718 and panda["Q_MAX"]["value"][3] == -0.0698
    assert panda["QD_MAX"]["value"][0] == 2.175 and "trait_doc" in panda["Q_MIN"]
    paper = {e["name"]: e for e in json.loads((ROOT / "design" / "ir" / "paper_2link.json").read_text())["exports"]}
    assert paper["Q_MIN"]["value"] == ["-inf", "-inf"]
    assert paper["Q_MAX"]["value"] == [None, None] and paper["QD_MAX"]["value"] == [None, None]
