"""Multi-file commits that leave either the old set of files or the new one.

An arm's IR is a set of files (`<arm>.json`, `.reference.json`, `.report.md` and the stamp
`<arm>.sha256`) that belong together; renaming them one by one, a kill or an I/O error between
two renames would leave a new IR beside an old report. A commit therefore goes through a journal
in `<out>/.commit/`, under an exclusive lock (flock) on `<out>`: recover an interrupted commit,
stage the new files, write the journal (the commit point), switch.

The protocol, its files, its fault hook `HINFGEN_COMMIT_FAULT` and its errors are specified in
docs/commit-protocol.md. codegen implements the same protocol for generated/ (and completes this
one's interrupted commits); both implementations run the cases of docs/commit-protocol-cases.toml.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import json
import os
import shutil
import signal
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TypedDict

STAGING = ".commit"
JOURNAL = "JOURNAL"
FAULT_ENV = "HINFGEN_COMMIT_FAULT"


class Journal(TypedDict):
    replace: list[list[str]]  # [staged name, target relative to the output folder]
    remove: list[str]  # targets relative to the output folder


class CommitError(OSError):
    """A commit that failed after its commit point: the next run completes it."""


def _fault(kind: str) -> int | None:
    """The K of `HINFGEN_COMMIT_FAULT=<kind>:K`, if that fault is asked for."""
    spec = os.environ.get(FAULT_ENV, "")
    if not spec:
        return None
    name, _, k = spec.partition(":")
    if name not in ("kill", "eio", "enospc") or not k.isdigit() or int(k) < 1 and name != "kill":
        raise ValueError(f"{FAULT_ENV}={spec!r}: expected kill:K, eio:K or enospc:K with K a whole number")
    return int(k) if name == kind else None


def stamp(files: dict[str, str]) -> str:
    """The generation stamp of a set: `<sha256>  <name>` per file, sorted by name (`sha256sum -c` reads it)."""
    return "".join(f"{hashlib.sha256(files[n].encode()).hexdigest()}  {n}\n" for n in sorted(files))


def stamp_problems(out: Path, stamp_name: str) -> list[str]:
    """What is wrong with the set `out/<stamp_name>` describes: missing or changed files."""
    problems = []
    for line in (out / stamp_name).read_text(encoding="utf-8").splitlines():
        digest, _, name = line.partition("  ")
        path = out / name
        if not path.is_file():
            problems.append(f"{path} is missing")
        elif hashlib.sha256(path.read_bytes()).hexdigest() != digest:
            problems.append(f"{path} is not the file its generation stamp {out / stamp_name} lists")
    return problems


@contextlib.contextmanager
def _locked(out: Path) -> Iterator[None]:
    fd = os.open(out, os.O_RDONLY | os.O_DIRECTORY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _switch(out: Path, journal: Journal) -> None:
    """Rename the staged files into place and remove the removals; idempotent."""
    staging = out / STAGING
    kill_after, eio_at = _fault("kill"), _fault("eio")
    steps = 0

    def step() -> None:
        nonlocal steps
        steps += 1
        if eio_at == steps:
            raise OSError(errno.EIO, os.strerror(errno.EIO))

    def done() -> None:
        if kill_after == steps:
            os.kill(os.getpid(), signal.SIGKILL)

    if kill_after == 0:
        os.kill(os.getpid(), signal.SIGKILL)
    touched = {out}
    for staged, rel in journal["replace"]:
        source, target = staging / staged, out / rel
        if source.exists():  # else moved by the interrupted run
            step()
            target.parent.mkdir(parents=True, exist_ok=True)
            os.replace(source, target)
            touched.add(target.parent)
            done()
    for rel in journal["remove"]:
        if (out / rel).exists():
            step()
            (out / rel).unlink()
            done()
    for d in touched:
        _fsync_dir(d)
    (staging / JOURNAL).unlink()
    shutil.rmtree(staging)


def _recover(out: Path) -> bool:
    """Finish or drop what an interrupted commit left in `out`; True if there was anything."""
    staging = out / STAGING
    if not staging.exists():
        return False
    if (staging / JOURNAL).is_file():
        journal: Journal = json.loads((staging / JOURNAL).read_text(encoding="utf-8"))
        _switch(out, journal)
    else:
        shutil.rmtree(staging)
    return True


def recover(out: Path) -> bool:
    """Complete (roll forward) or drop an interrupted commit in `out`, under its lock."""
    if not (out / STAGING).exists():
        return False
    with _locked(out):
        return _recover(out)


def pending(out: Path) -> bool:
    """Whether `out` holds an interrupted commit (which the next write completes or drops)."""
    return (out / STAGING).exists()


def commit(
    out: Path,
    files: dict[str, str],
    remove: tuple[str, ...] = (),
    before_commit: Callable[[], None] = lambda: None,
) -> bool:
    """Write `files` (names relative to `out`) and remove `remove` as one set. `before_commit`
    runs just before the commit point and may raise to abandon the commit (nothing is changed).
    Returns True if an interrupted earlier commit was completed or dropped first. A failure before
    the commit point leaves the file system as it was: the staging, and any folder the commit
    created for `out`, are removed again."""
    enospc_at = _fault("enospc")
    created = []  # the folders `out.mkdir` creates, innermost first
    d = out
    while not d.exists():
        created.append(d)
        d = d.parent
    try:
        out.mkdir(parents=True, exist_ok=True)
        return _commit_into(out, files, remove, before_commit, enospc_at)
    except BaseException:
        if not (out / STAGING).exists():  # failed before the commit point: nothing was switched in
            for d in created:  # innermost first, each empty
                with contextlib.suppress(OSError):
                    d.rmdir()
        raise


def _commit_into(
    out: Path,
    files: dict[str, str],
    remove: tuple[str, ...],
    before_commit: Callable[[], None],
    enospc_at: int | None,
) -> bool:
    """`commit` into the existing folder `out`."""
    with _locked(out):
        recovered = _recover(out)
        staging = out / STAGING
        staging.mkdir()
        try:
            replace = []
            for k, (rel, text) in enumerate(sorted(files.items()), start=1):
                if enospc_at == k:
                    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
                with open(staging / str(k), "w", encoding="utf-8", newline="\n") as fh:
                    fh.write(text)
                    fh.flush()
                    os.fsync(fh.fileno())
                os.chmod(staging / str(k), 0o644)
                replace.append([str(k), rel])
            journal: Journal = {"replace": replace, "remove": sorted(remove)}
            with open(staging / (JOURNAL + ".tmp"), "w", encoding="utf-8") as fh:
                json.dump(journal, fh)
                fh.flush()
                os.fsync(fh.fileno())
            before_commit()
        except BaseException:
            shutil.rmtree(staging, ignore_errors=True)
            raise
        # The commit point: from here on the new set wins, now or in the next run. Interrupts
        # wait until the switch is done (the caller's handler then runs).
        blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM, signal.SIGHUP})
        try:
            os.replace(staging / (JOURNAL + ".tmp"), staging / JOURNAL)
            _fsync_dir(staging)
            try:
                _switch(out, journal)
            except OSError as err:
                raise CommitError(
                    err.errno,
                    f"{err.strerror or err}; the new files are journaled in {staging} and the next run completes them",
                ) from None
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
    return recovered
