"""`make f32-error`: every arm's f32 functions against f64, with the derived bound, into docs/f32-error.md,
docs/f32-error.json and the design reports.

Runs check/tests/f32_error.rs (10^5 seeded states per function; it fails if any element's error
exceeds the bound the running error analysis derives from the IR at that state) with
HINFGEN_F32_RECORD=target/f32-error, then tabulates per arm and function the measured relative
error ||f32 - f64||inf / (1 + ||f64||inf) at p50, p99 and max, and the largest derived bound in
the same measure. `make embedded` reads the same files for the firmware's bounds.

The figures depend on the compiled code: docs/f32-error.json holds them as data with the machine,
the date and each arm's model hash, and the single-precision section of each design report
quotes its arm's figures for as long as its model hash is the one measured (design/f32_error.py).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import subprocess
from pathlib import Path

from design import f32_error, jsonrecord, measured, realtime
from tools import records

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "docs" / "f32-error.md"
OUT = ROOT / "target" / "f32-error"
JSON = f32_error.RECORD
IR = ROOT / "design" / "ir"


def table(arm: str, rows: list[dict[str, object]]) -> str:
    lines = [
        f"### {arm}",
        "",
        "| function | p50 | p99 | max | derived bound (max over the states) |",
        "|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| `{r['function']}` | {r['p50']:.2e} | {r['p99']:.2e} | {r['max']:.2e} | {r['bound']:.2e} |")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cargo", default="cargo")
    args = ap.parse_args()
    env = dict(os.environ, HINFGEN_F32_RECORD=str(OUT), INSTA_UPDATE="no")
    cmd = [args.cargo, "test", "--release", "-p", "hinfgen-check", "--test", "f32_error"]
    if subprocess.run(cmd, cwd=ROOT, env=env).returncode != 0:
        raise SystemExit(
            "error: the f32 error exceeds its derived bound (cargo test -p hinfgen-check --test f32_error)"
        )
    files = sorted(OUT.glob("*.json"))
    states = json.loads(files[0].read_text())[0]["states"] if files else 0
    body = [
        f"Every function of every arm at {states} seeded states (joint positions over the joint ranges,",
        "velocities, accelerations and torques within the arm's limits; gains and parameters from",
        "the arm's reference file), evaluated by the arm crate's `single` module (feature `f32`) and",
        "by the f64 functions: relative error ||f32 - f64||inf / (1 + ||f64||inf). The derived bound",
        "is the running error analysis of check/src/single.rs over the IR (every rounding of f32,",
        "u = 2^-24; divisions by the pivots of M's solve carry cond(M)); the test asserts every",
        "element's error under its own bound at every state. The column shows the largest bound",
        "over the states in the same relative measure.",
    ]
    parts = ["\n".join(body)]
    for f in files:
        parts.append(table(f.stem, json.loads(f.read_text())))
    print(records.write(RECORD, "f32-error", "make f32-error", "\n\n".join(parts)))
    record = {
        "stamp": records.stamp("make f32-error"),
        "date": datetime.datetime.now(datetime.UTC).date().isoformat(),
        "machine": f"{records.cpu()} ({platform.machine()}, {os.cpu_count()} cores)",
        "states": states,
        "measure": "||f32 - f64||inf / (1 + ||f64||inf)",
        "arms": {
            f.stem: {
                "model_hash": json.loads((IR / f"{f.stem}.json").read_text(encoding="utf-8"))["model_hash"],
                "functions": [
                    {k: r[k] for k in ("function", "p50", "p99", "max", "bound")} for r in json.loads(f.read_text())
                ],
            }
            for f in files
        },
    }
    JSON.write_text(jsonrecord.dumps(record), encoding="utf-8")
    changed = measured.refresh(IR, realtime.load_record(), record)
    print(
        f"make f32-error: {RECORD.relative_to(ROOT)}, {JSON.relative_to(ROOT)}; the single-precision section of "
        f"{len(changed)} design reports ({', '.join(changed) or 'none changed'})"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
