"""The README check catches what it is for: unknown make verbs, bad arm-file examples, prose is not code."""

from __future__ import annotations

from pathlib import Path

from tools import readme_check


def test_code_takes_fenced_blocks_and_inline_spans_only() -> None:
    text = "hinfgen designs arms.\n\n```sh\nhinfgen run --arm x\n```\n\nThen `make study` or make sense.\n"
    code = readme_check.code(text)
    assert "hinfgen run --arm x" in code
    assert "make study" in code
    assert "designs" not in code and "make sense" not in code


def test_unknown_make_verb_is_named() -> None:
    problems = readme_check.check_make("Run `make design`, then `make no-such-verb`.")
    assert problems == ["README.md: `make no-such-verb`: no such make target"]


def test_arm_example_with_an_unknown_key_is_named(tmp_path: Path) -> None:
    good = 'name = "two"\nangles = "relative"\n[gravity]\nmagnitude = 9.81\nreference = "down"\n'
    good += "[[links]]\nmass = 1.0\nlength = 0.5\n[[links]]\nmass = 1.0\nlength = 0.5\n"
    good += "[controller]\nkp = 100.0\nkv = 20.0\nq = 10.0\n"
    assert readme_check.check_arm_blocks([("arm", good)], tmp_path) == []
    bad = good.replace("kv = 20.0", "kd = 20.0")
    (problem,) = readme_check.check_arm_blocks([("arm", bad)], tmp_path)
    assert "controller" in problem and "kd" in problem


def test_a_python_example_that_fails_is_named() -> None:
    block = "<!-- readme-check: python -->\n```python\n{}\n```\n"
    assert readme_check.check_python_blocks(block.format("x = 1 + 1")) == []
    (problem,) = readme_check.check_python_blocks(block.format("import hinfgen\nhinfgen.arm('no_such_arm')"))
    assert problem.startswith("README.md: Python example 1 does not run: ValueError: arm: unknown arm")
