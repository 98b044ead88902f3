"""The IR is written as one set: faults at every step of a commit leave the old set or the new one
(after the next run's recovery), with nothing stray; interrupts and a dead parent write nothing."""

from __future__ import annotations

import errno
import json
import os
import signal
import subprocess
import sys
import time
import tomllib
from pathlib import Path
from typing import Any

import pytest

from design import commit

ROOT = Path(__file__).resolve().parents[2]
OLD = {"a.json": "old a\n", "a.reference.json": "old ref\n", "a.report.md": "old report\n"}
NEW = {"a.json": "new a\n", "a.reference.json": "new ref\n", "a.report.md": "new report\n"}
# The protocol's conformance cases, which codegen/tests/commit.rs runs against codegen's commit.
CASES = tomllib.loads((ROOT / "docs/commit-protocol-cases.toml").read_text(encoding="utf-8"))
SET = CASES["set"]


def with_stamp(files: dict[str, str]) -> dict[str, str]:
    return {**files, "a.sha256": commit.stamp(files)}


def contents(out: Path) -> dict[str, str]:
    """Every entry of `out` (recursively), hidden ones included, by relative path."""
    return {p.relative_to(out).as_posix(): p.read_text() for p in sorted(out.rglob("*")) if p.is_file()}


def run_commit(
    out: Path, files: dict[str, str], fault: str, remove: list[str] | None = None
) -> subprocess.CompletedProcess[str]:
    """Commit `files` into `out` (removing `remove`) in a child process with HINFGEN_COMMIT_FAULT=fault."""
    code = (
        "import json, sys; from pathlib import Path; from design import commit; "
        "commit.commit(Path(sys.argv[1]), json.loads(sys.stdin.read()), tuple(json.loads(sys.argv[2])))"
    )
    env = {**os.environ, commit.FAULT_ENV: fault}
    args = [sys.executable, "-c", code, str(out), json.dumps(remove or [])]
    # The files go through stdin: a whole IR is longer than one argument may be.
    return subprocess.run(args, cwd=ROOT, env=env, input=json.dumps(files), capture_output=True, text=True)


@pytest.fixture
def old_set(tmp_path: Path) -> Path:
    out = tmp_path / "ir"
    commit.commit(out, with_stamp(OLD))
    assert contents(out) == with_stamp(OLD)
    assert commit.stamp_problems(out, "a.sha256") == []
    return out


@pytest.mark.parametrize("case", CASES["case"], ids=lambda c: c["fault"] or "none")
def test_protocol_case(tmp_path: Path, case: dict[str, Any]) -> None:
    """One case of docs/commit-protocol-cases.toml: the child's outcome, the set it leaves, and
    the new set after a recovery where the commit point was passed."""
    out = tmp_path / "out"
    commit.commit(out, SET["old"])
    final = {**{k: v for k, v in SET["old"].items() if k not in SET["remove"]}, **SET["new"]}
    res = run_commit(out, SET["new"], case["fault"], SET["remove"])
    outcome = case["outcome"]
    if outcome == "killed":
        assert res.returncode == -signal.SIGKILL, res.stderr
    elif outcome == "done":
        assert res.returncode == 0, res.stderr
    else:
        assert res.returncode == 1 and case["message"] in res.stderr, res.stderr
    if outcome in ("killed", "failed_after"):
        assert commit.pending(out)
        for i, name in enumerate(SET["steps"]):
            state = final if i < case["moved"] else SET["old"]
            assert (out / name).is_file() == (name in state), name
            if name in state:
                assert (out / name).read_text() == state[name], name
        assert commit.recover(out) is True
    expected = SET["old"] if outcome in ("failed_before", "refused") else final
    assert contents(out) == expected
    assert not commit.pending(out)


@pytest.mark.parametrize("case", CASES["stamp"])
def test_protocol_stamp(case: dict[str, Any]) -> None:
    assert commit.stamp(case["files"]) == case["text"]


def test_protocol_recovery_drops_an_unjournaled_staging(tmp_path: Path) -> None:
    out = tmp_path / "out"
    commit.commit(out, SET["old"])
    for name, text in CASES["recover_unjournaled"]["staged"].items():
        (out / commit.STAGING).mkdir(exist_ok=True)
        (out / commit.STAGING / name).write_text(text)
    assert commit.recover(out) is True
    assert contents(out) == SET["old"]


def test_a_failed_commit_into_a_new_folder_leaves_no_folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "new" / "deeper" / "ir"
    monkeypatch.setenv(commit.FAULT_ENV, "enospc:1")
    with pytest.raises(OSError) as err:
        commit.commit(out, {"a.txt": "a\n"})
    assert err.value.errno == errno.ENOSPC
    assert not (tmp_path / "new").exists(), "the folders the failed commit created are gone"
    monkeypatch.delenv(commit.FAULT_ENV)
    commit.commit(out, {"a.txt": "a\n"})
    assert (out / "a.txt").read_text() == "a\n"


def test_kill_before_the_commit_point_leaves_the_old_set(old_set: Path) -> None:
    code = (
        "import os, signal, sys; from pathlib import Path; from design import commit; "
        "commit.commit(Path(sys.argv[1]), {'a.json': 'new a'}, "
        "before_commit=lambda: os.kill(os.getpid(), signal.SIGKILL))"
    )
    res = subprocess.run([sys.executable, "-c", code, str(old_set)], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == -signal.SIGKILL
    assert {k: v for k, v in contents(old_set).items() if not k.startswith(".commit/")} == with_stamp(OLD)
    assert commit.recover(old_set) is True  # the staging without a journal is dropped
    assert contents(old_set) == with_stamp(OLD)


def test_a_commit_completes_a_journaled_one_first(old_set: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A rename fails with EIO: a CommitError that names the journal; the next commit completes
    the journaled set first, then writes its own."""
    monkeypatch.setenv(commit.FAULT_ENV, "eio:2")
    with pytest.raises(commit.CommitError) as err:
        commit.commit(old_set, with_stamp(NEW))
    assert err.value.errno == errno.EIO and ".commit" in str(err.value.strerror)
    monkeypatch.delenv(commit.FAULT_ENV)
    newer = {n: t.replace("new", "newer") for n, t in NEW.items()}
    assert commit.commit(old_set, with_stamp(newer)) is True
    assert contents(old_set) == with_stamp(newer)


def test_stamp_names_the_file_of_a_mixed_set(old_set: Path) -> None:
    (old_set / "a.report.md").write_text("new report\n")
    assert commit.stamp_problems(old_set, "a.sha256") == [
        f"{old_set / 'a.report.md'} is not the file its generation stamp {old_set / 'a.sha256'} lists"
    ]
    (old_set / "a.json").unlink()
    assert f"{old_set / 'a.json'} is missing" in commit.stamp_problems(old_set, "a.sha256")


# -- end to end: python -m design build ----------------------------------------------------------

LIGHT_ARM = """name = "{name}"
angles = "relative"
[gravity]
magnitude = 9.81
reference = "down"
{links}
[controller]
kp = 100.0
kv = 20.0
q = 100.0
[hinf]
starts = {starts}
"""
LINK = "[[links]]\nmass = 2.0\nlength = 0.4\ncom = 0.2\ninertia = 0.03\n"


def arm_file(tmp_path: Path, name: str, n: int, starts: int = 24) -> Path:
    path = tmp_path / f"{name}.toml"
    path.write_text(LIGHT_ARM.format(name=name, links=LINK * n, starts=starts))
    return path


def design(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "design", "build", "--quiet", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        env={**os.environ, **(env or {})},
    )


def test_build_killed_mid_switch_is_completed_by_the_next_build(tmp_path: Path) -> None:
    arm, out = arm_file(tmp_path, "two", 2), tmp_path / "ir"
    assert design(str(arm), "--out", str(out)).returncode == 0
    first = contents(out)
    assert sorted(first) == ["two.json", "two.reference.json", "two.report.md", "two.sha256"]
    assert commit.stamp_problems(out, "two.sha256") == []
    arm.write_text(arm.read_text().replace("mass = 2.0", "mass = 2.5", 1))
    res = design(str(arm), "--out", str(out), env={commit.FAULT_ENV: "kill:2"})
    assert res.returncode == -signal.SIGKILL
    assert commit.stamp_problems(out, "two.sha256") != []  # a mixed set, and the stamp says so
    check = design(str(arm), "--out", str(out), "--check")
    assert check.returncode == 1 and "interrupted commit" in check.stderr
    assert design(str(arm), "--out", str(out)).returncode == 0
    second = contents(out)
    assert sorted(second) == sorted(first) and second != first
    assert commit.stamp_problems(out, "two.sha256") == []
    assert design(str(arm), "--out", str(out), "--check").returncode == 0


def test_output_folder_that_is_a_file(tmp_path: Path) -> None:
    (tmp_path / "ir").write_text("not a folder")
    res = design(str(arm_file(tmp_path, "two", 2)), "--out", str(tmp_path / "ir"))
    assert res.returncode == 1
    assert res.stderr.strip().splitlines() == [
        f"error: {tmp_path / 'ir'}: cannot write the IR: File exists; nothing was changed"
    ]


def read_only(path: Path) -> None:
    """Make a folder unwritable, for root too (the immutable attribute), or skip."""
    if os.geteuid() != 0:
        path.chmod(0o555)
    elif subprocess.run(["chattr", "+i", str(path)], capture_output=True).returncode != 0:
        pytest.skip("chattr +i is not available here")


def writable(path: Path) -> None:
    if os.geteuid() != 0:
        path.chmod(0o755)
    else:
        subprocess.run(["chattr", "-i", str(path)], check=True)


def test_read_only_output_folder(tmp_path: Path) -> None:
    arm, out = arm_file(tmp_path, "two", 2), tmp_path / "ir"
    assert design(str(arm), "--out", str(out)).returncode == 0
    before = contents(out)
    read_only(out)
    try:
        arm.write_text(arm.read_text().replace("mass = 2.0", "mass = 2.5", 1))
        res = design(str(arm), "--out", str(out))
    finally:
        writable(out)
    assert res.returncode == 1
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {out}: cannot write the IR: ")
    assert lines[0].endswith("; nothing was changed")
    assert contents(out) == before


def test_full_output_folder(tmp_path: Path) -> None:
    """A real full file system (a 64 KiB tmpfs): one line, nothing written, no temp files."""
    out = tmp_path / "ir"
    out.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(out)], capture_output=True).returncode:
        pytest.skip("cannot mount a small tmpfs here")
    try:
        res = design(str(arm_file(tmp_path, "two", 2)), "--out", str(out))
        left = sorted(p.name for p in out.iterdir())
    finally:
        subprocess.run(["umount", str(out)], check=True)
    assert res.returncode == 1
    assert res.stderr.strip().splitlines() == [
        f"error: {out}: cannot write the IR: No space left on device; nothing was changed"
    ]
    assert left == []


# -- interrupts --------------------------------------------------------------------------------


def wait_for_ipopt(pid: int, timeout: float = 120.0) -> None:
    """Wait until the process has loaded CasADi's IPOPT plugin: it is in the multistart."""
    maps = Path(f"/proc/{pid}/maps")
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            if "ipopt" in maps.read_text():
                time.sleep(0.5)  # well inside the solves
                return
        except FileNotFoundError:
            break
        time.sleep(0.05)
    pytest.fail("the design never reached the IPOPT multistart")


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_sigint_during_the_multistart_stops_with_130_and_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "ir"
    arm = arm_file(tmp_path, "four", 4, starts=1000)
    proc = subprocess.Popen(
        [sys.executable, "-m", "design", "build", "--quiet", str(arm), "--out", str(out)],
        cwd=ROOT,
        stderr=subprocess.PIPE,
        text=True,
    )
    wait_for_ipopt(proc.pid)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    # CasADi prints its own warning for the solve it ended; the run's error is the last line.
    assert err.strip().splitlines()[-1] == f"error: interrupted by SIGINT; nothing was written to {out}"
    assert not out.exists()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_a_design_whose_parent_was_killed_writes_nothing(tmp_path: Path) -> None:
    """`kill -9` of the parent (make) mid-design: the child stops without writing."""
    out, pidfile = tmp_path / "ir", tmp_path / "child.pid"
    arm = arm_file(tmp_path, "four", 4, starts=1000)
    parent_code = (
        "import subprocess, sys; from pathlib import Path; "
        "p = subprocess.Popen([sys.executable, '-m', 'design', 'build', '--quiet', sys.argv[1], "
        "'--out', sys.argv[2]]); "
        "Path(sys.argv[3]).write_text(str(p.pid)); p.wait()"
    )
    parent = subprocess.Popen([sys.executable, "-c", parent_code, str(arm), str(out), str(pidfile)], cwd=ROOT)
    end = time.monotonic() + 60
    while not pidfile.exists() or not pidfile.read_text():
        assert time.monotonic() < end
        time.sleep(0.05)
    child = int(pidfile.read_text())
    wait_for_ipopt(child)
    parent.kill()
    parent.wait()
    end = time.monotonic() + 60
    while True:
        try:
            if "zombie" in Path(f"/proc/{child}/status").read_text():
                break
        except FileNotFoundError:
            break
        assert time.monotonic() < end, "the orphaned design went on running"
        time.sleep(0.05)
    assert not out.exists()


@pytest.mark.parametrize("fault", ["kill:0", "kill:1", "kill:2", "kill:3", "eio:1", "eio:2", "eio:3"])
def test_a_reader_refuses_the_ir_mid_commit_and_reads_it_after_recovery(tmp_path: Path, fault: str) -> None:
    """After a kill or an EIO at any step of the switch, `python -m design summary` (a reader of
    the IR directory) refuses with one line instead of reading a mix; after the next run's
    recovery it reads the new set."""
    ir = ROOT / "design/ir"
    old = {"a.json": (ir / "paper_2link.json").read_text(), "a.report.md": "old report\n"}
    new = {"a.json": (ir / "planar_3link.json").read_text(), "a.report.md": "new report\n"}
    out = tmp_path / "ir"
    commit.commit(out, with_stamp(old))
    res = run_commit(out, with_stamp(new), fault)
    assert res.returncode != 0 and commit.pending(out), res.stderr

    def summary() -> subprocess.CompletedProcess[str]:
        args = [sys.executable, "-m", "design", "summary", str(out / "a.json")]
        return subprocess.run(args, cwd=ROOT, capture_output=True, text=True)

    refused = summary()
    assert refused.returncode == 1, refused.stdout
    assert refused.stderr == f"error: {out}: holds an interrupted commit (.commit/); run `make design` to complete it\n"
    assert commit.recover(out) is True
    read = summary()
    assert read.returncode == 0 and "planar_3link" in read.stdout, read.stderr
