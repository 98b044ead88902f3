"""Interrupts and a dead parent stop a design run before it writes anything.

CasADi's IPOPT interface takes the KeyboardInterrupt a Ctrl-C raises inside a solve, stops that
solve and returns normally, so an exception alone would not stop the multistart. The handlers
here also record the signal, and `check()` (called after every solve and before the commit
point) raises `Interrupted` from the record. A run whose parent (make) died must not write
either: on Linux the kernel sends SIGTERM when the parent exits (PR_SET_PDEATHSIG), and `check()`
also compares the parent with the one that started the run, for a parent that died before the
request was made and for systems without prctl.
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys
from types import FrameType

PR_SET_PDEATHSIG = 1
_signals = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
_state: dict[str, int | None] = {"signal": None, "parent": None}


class Interrupted(Exception):
    """The run was interrupted or orphaned; `status` is the exit status to report (128 + signal)."""

    def __init__(self, message: str, status: int):
        super().__init__(message)
        self.status = status


def _handler(signum: int, frame: FrameType | None) -> None:
    _state["signal"] = signum
    raise KeyboardInterrupt


def install() -> None:
    """Record the parent, ask for SIGTERM when it dies (Linux), and handle SIGINT, SIGTERM, SIGHUP."""
    _state["parent"] = os.getppid()
    if sys.platform.startswith("linux"):
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)
    for sig in _signals:
        signal.signal(sig, _handler)


def check() -> None:
    """Raise `Interrupted` if a signal arrived or the parent that started the run is gone."""
    signum = _state["signal"]
    if signum is not None:
        raise Interrupted(f"interrupted by {signal.Signals(signum).name}", 128 + signum)
    parent = _state["parent"]
    if parent is not None and os.getppid() != parent:
        raise Interrupted(f"the parent process {parent} that started this run has exited", 128 + signal.SIGTERM)


def interrupted(err: BaseException) -> Interrupted:
    """The `Interrupted` for a KeyboardInterrupt (raised by the handler or by Python's own)."""
    if isinstance(err, Interrupted):
        return err
    signum = _state["signal"] or int(signal.SIGINT)
    return Interrupted(f"interrupted by {signal.Signals(signum).name}", 128 + signum)
