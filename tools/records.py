"""Measurement records under docs/: each make verb that measures writes its own file's block.

A record is the part of a docs/ file between two HTML comment markers. The verb that measures
rewrites only that part, and every record begins with the verb, the date and the machine, so a
reader knows what produced each number and where.
"""

from __future__ import annotations

import datetime
import os
import platform
import re
import subprocess
from pathlib import Path

DOCS = Path("docs")


def tool_version(cmd: list[str]) -> str:
    """The first line `cmd` prints, or "unknown"."""
    try:
        return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.splitlines()[0]
    except (OSError, subprocess.CalledProcessError, IndexError):
        return "unknown"


def cpu() -> str:
    """The CPU's model name from /proc/cpuinfo, else the platform's processor string."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def stamp(verb: str) -> str:
    """The line every record starts with: which verb wrote it, when, and on what machine."""
    today = datetime.datetime.now(datetime.UTC).date().isoformat()
    return f"Written by `{verb}` on {today}, on {cpu()} ({platform.machine()}, {os.cpu_count()} cores)."


def markers(name: str) -> tuple[str, str]:
    """The start and end markers of the record `name`."""
    return f"<!-- {name}:start -->", f"<!-- {name}:end -->"


def write(path: Path, name: str, verb: str, body: str) -> str:
    """Replace the record `name` of `path` (append it if absent) by the stamp and `body`; return it."""
    start, end = markers(name)
    text = "\n".join([start, stamp(verb), "", body.strip("\n"), end])
    s = path.read_text(encoding="utf-8") if path.exists() else ""
    if start in s and end in s:
        s = re.sub(re.escape(start) + ".*?" + re.escape(end), lambda _: text, s, flags=re.S)
    else:
        s = s.rstrip("\n") + ("\n\n" if s else "") + text + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(s, encoding="utf-8")
    return text
