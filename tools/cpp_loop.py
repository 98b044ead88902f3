"""`make cpp-loop`: the UR5 controller in the C++ 1 kHz loop of examples/cpp_loop, into docs/cpp-loop.md.

Runs the example twice for 10^5 cycles (100 s each): with the default scheduler, then asking for
SCHED_FIFO and locked memory (`--fifo`, which the run reports it got or not). Records what it
prints: the update's compute time percentiles, the wake-up latency of `clock_nanosleep` on the
absolute deadline, the deadline misses and the tracking error, with the machine and the date.
"""

from __future__ import annotations

import argparse
import subprocess
from pathlib import Path

from tools import records

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "docs" / "cpp-loop.md"
CYCLES = 100_000
ROWS = [
    ("cycles", "cycles"),
    ("scheduler", "scheduler"),
    ("update compute time p50 / p99 / p99.9 / max [ns]", "update_ns_p50 update_ns_p99 update_ns_p999 update_ns_max"),
    (
        "wake-up latency after the deadline p50 / p99 / max [µs]",
        "wake_latency_us_p50 wake_latency_us_p99 wake_latency_us_max",
    ),
    ("deadline misses (work ending after the next deadline)", "deadline_misses"),
    ("failed updates", "failed_updates"),
    ("max tracking error [rad]", "max_tracking_error_rad"),
    ("max torque / effort limit", "max_torque_over_effort"),
]


def loadavg() -> str:
    path = Path("/proc/loadavg")
    return " ".join(path.read_text(encoding="utf-8").split()[:3]) if path.exists() else "unknown"


def run(binary: Path, cycles: int, extra: list[str]) -> dict[str, str]:
    load = loadavg()
    r = subprocess.run([str(binary), str(cycles), *extra], capture_output=True, text=True)
    print(r.stdout, end="", flush=True)
    if r.returncode != 0:
        raise SystemExit(f"error: {binary} {' '.join(extra)} exited with {r.returncode}: {r.stderr.strip()}")
    values = dict(line.split(": ", 1) for line in r.stdout.splitlines() if ": " in line)
    values["load"] = load
    return values


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--binary", type=Path, required=True)
    ap.add_argument("--cycles", type=int, default=CYCLES)
    args = ap.parse_args()
    runs = [run(args.binary, args.cycles, []), run(args.binary, args.cycles, ["--fifo"])]
    rows = ["| quantity | default scheduler | asking for SCHED_FIFO |", "|---|---|---|"]
    for label, keys in ROWS:
        cells = [" / ".join(v[k] for k in keys.split()) for v in runs]
        rows.append(f"| {label} | {cells[0]} | {cells[1]} |")
    rows.append(f"| load average before the run | {runs[0]['load']} | {runs[1]['load']} |")
    body = "\n".join(
        [
            f"`{records.tool_version(['g++', '--version'])}`, `-O2`; period {runs[0]['period_us']} µs; "
            "a shared machine, other builds running beside the loop.",
            "",
            *rows,
        ]
    )
    records.write(RECORD, "cpp-loop", "make cpp-loop", body)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
