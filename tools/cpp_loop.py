"""`make cpp-loop`: the UR5 controller in the C++ 1 kHz loop of examples/cpp_loop, into docs/cpp-loop.md.

Runs the example for 10^5 cycles (100 s) and records what it prints: the update's compute time
percentiles, the wake-up latency of `clock_nanosleep` on the absolute deadline, the deadline
misses and the tracking error, with the machine and the date.
"""

from __future__ import annotations

import argparse
import subprocess
from pathlib import Path

from tools import records

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "docs" / "cpp-loop.md"
CYCLES = 100_000


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--binary", type=Path, required=True)
    ap.add_argument("--cycles", type=int, default=CYCLES)
    args = ap.parse_args()
    load = Path("/proc/loadavg").read_text(encoding="utf-8").split()[:3] if Path("/proc/loadavg").exists() else []
    r = subprocess.run([str(args.binary), str(args.cycles)], capture_output=True, text=True)
    print(r.stdout, end="")
    if r.returncode != 0:
        print(r.stderr, end="")
        return r.returncode
    values = dict(line.split(": ", 1) for line in r.stdout.splitlines() if ": " in line)
    rows = [
        "| quantity | value |",
        "|---|---|",
        f"| cycles at {values['period_us']} µs | {values['cycles']} |",
        f"| scheduler | {values['scheduler']} |",
        f"| update compute time p50 / p99 / p99.9 / max [ns] | {values['update_ns_p50']} / {values['update_ns_p99']} / "
        f"{values['update_ns_p999']} / {values['update_ns_max']} |",
        f"| wake-up latency after the deadline p50 / p99 / max [µs] | {values['wake_latency_us_p50']} / "
        f"{values['wake_latency_us_p99']} / {values['wake_latency_us_max']} |",
        f"| deadline misses (work ending after the next deadline) | {values['deadline_misses']} |",
        f"| failed updates | {values['failed_updates']} |",
        f"| max tracking error [rad] | {values['max_tracking_error_rad']} |",
        f"| max torque / effort limit | {values['max_torque_over_effort']} |",
    ]
    body = "\n".join(
        [
            f"`{records.tool_version(['g++', '--version'])}`, `-O2`; load average before the run "
            f"{' '.join(load) or 'unknown'} (a shared machine: other builds run beside it).",
            "",
            *rows,
        ]
    )
    records.write(RECORD, "cpp-loop", "make cpp-loop", body)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
