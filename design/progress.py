"""Progress of the design's long searches, on stderr: the β* multistart and grid, and the
bisections for r and the control period. A search that runs longer than `INTERVAL` seconds
prints a line every `INTERVAL` seconds (the environment variable HINFGEN_PROGRESS_INTERVAL sets
it; 0 prints every step), so `make` shows that a minutes-long design is moving. Quiet runs
(`--quiet`) print nothing.
"""

from __future__ import annotations

import os
import sys
import time

INTERVAL = float(os.environ.get("HINFGEN_PROGRESS_INTERVAL", "2.0"))
_state: dict[str, object] = {"label": None, "start": 0.0, "last": 0.0}


def start(label: str | None) -> None:
    """Report the searches of the arm `label` from now on; None: report nothing."""
    now = time.perf_counter()
    _state.update(label=label, start=now, last=now)


def step(what: str, done: int, total: int | None = None, best: float | None = None) -> None:
    """One step of a search: `what` (e.g. "β* multistart"), `done` of `total` steps, the best value so far."""
    label = _state["label"]
    if label is None:
        return
    now = time.perf_counter()
    if now - float(_state["last"]) < INTERVAL:  # type: ignore[arg-type]
        return
    _state["last"] = now
    count = f"{done}/{total}" if total is not None else f"{done}"
    shown = "" if best is None else f", best {best:.6g}"
    elapsed = now - float(_state["start"])  # type: ignore[arg-type]
    print(f"  {label}: {what} {count}{shown} ({elapsed:.0f} s)", file=sys.stderr, flush=True)
