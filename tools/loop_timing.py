"""`make loop-timing`: the design loop's wall times in a fresh clone, into docs/loop-timing.md.

It clones the repository's HEAD into a temporary folder, runs `make` there once (the setup a new
user pays, reported but not a goal), then times the two loops an engineer lives in:

1. a gain change: the UR5's `kp` edited, then `make study STUDY=design/studies/ur5.toml`, its
   H∞ battery included (no compile: the laws take the design at run time);
2. a new arm: an arm file for a URDF arm the project does not ship, with a study of its own, then
   `make study STUDY=...` (derivation, code generation, the compile and the study).

The clone shares nothing with this tree but the files git tracks, so a step this tree has done
by hand cannot hide in the numbers.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from tools import records

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "docs" / "loop-timing.md"

# The new arm: the Unitree Z1's URDF (shipped under design/arms/urdf, but no arm file of ours).
NEW_ARM = """# Unitree Z1, from its URDF: the arm `make loop-timing` adds to time a new arm's first study.
name = "z1_timing"
urdf = "urdf/z1.urdf"
tip_link = "link06"
lock_off_chain = true  # the gripper joint, off the chain, at 0

[controller]
kp = 100.0
kv = 20.0
q = 50.0
r = 3100.0            # the smallest r stable sampled at 1.25 ms, as design/ suggests for r = 20

[hinf]
control_period = 1e-3 # [s]: 1 kHz
"""
NEW_STUDY = """# The first study of the arm `make loop-timing` adds.
arm = "z1_timing"
horizon = 2.0
step = 5e-4
integrator = "rk4"
control_period = 1e-3

[trajectory]
kind = "quintic"
q0_deg = [0.0, 30.0, -30.0, 0.0, 0.0, 0.0]
qf_deg = [30.0, 45.0, -45.0, 20.0, 10.0, 10.0]
tf = 1.5

[disturbance]
td = [0.5, 0.5, 0.5, 0.1, 0.1, 0.1]

[friction]
sigma0 = [10.0, 10.0, 10.0, 10.0, 10.0, 10.0]
sigma1 = [0.1, 0.1, 0.1, 0.1, 0.1, 0.1]
sigma2 = [0.1, 0.1, 0.1, 0.1, 0.1, 0.1]
fc = [0.2, 0.2, 0.2, 0.1, 0.1, 0.1]
fs = [0.3, 0.3, 0.3, 0.15, 0.15, 0.15]
vs = [0.01, 0.01, 0.01, 0.01, 0.01, 0.01]

[[controllers]]
name = "ctc"
label = "computed torque"
law = "ctc"

[[controllers]]
name = "hinf"
label = "H∞"
law = "hinf"

[[cases]]
name = "td"
label = "T_d"
td = true
friction = "none"

[battery]
r = [3100.0]
"""


def timed(cmd: list[str], cwd: Path) -> float:
    """Run `cmd` in `cwd` (its output to this process's stderr); its wall time in seconds."""
    t0 = time.perf_counter()
    res = subprocess.run(cmd, cwd=cwd, stdout=sys.stderr, stderr=sys.stderr)
    if res.returncode != 0:
        raise SystemExit(f"make loop-timing: `{' '.join(cmd)}` failed in {cwd} (exit {res.returncode})")
    return time.perf_counter() - t0


def main() -> int:
    base = Path(tempfile.mkdtemp(prefix="hinfgen-loop-"))
    try:
        clone = base / "hinfgen"
        subprocess.run(["git", "clone", "--quiet", str(ROOT), str(clone)], check=True)
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=clone, capture_output=True, text=True)
        setup = timed(["make"], clone)

        arm = clone / "design/arms/ur5.toml"
        text = arm.read_text(encoding="utf-8")
        edited = text.replace("kp = 100.0 ", "kp = 120.0 ", 1)
        if edited == text:
            raise SystemExit("make loop-timing: design/arms/ur5.toml has no `kp = 100.0` to edit")
        arm.write_text(edited, encoding="utf-8")
        gain = timed(["make", "study", "STUDY=design/studies/ur5.toml"], clone)
        report = (clone / "reports/ur5/report.md").read_text(encoding="utf-8")
        if "`[120, 0, 0, 0, 0, 0]`" not in report:
            raise SystemExit("make loop-timing: the UR5 report does not state the edited K_p")

        (clone / "design/arms/z1_timing.toml").write_text(NEW_ARM, encoding="utf-8")
        (clone / "design/studies/z1_timing.toml").write_text(NEW_STUDY, encoding="utf-8")
        new_arm = timed(["make", "study", "STUDY=design/studies/z1_timing.toml"], clone)
    finally:
        shutil.rmtree(base, ignore_errors=True)

    body = "\n".join(
        [
            f"In a fresh clone of `{head.stdout.strip()}`:",
            "",
            "| step | wall time [s] | goal [s] |",
            "|---|---|---|",
            f"| `make` (setup: venv, every arm derived, generated, compiled, the paper's study) | {setup:.1f} | – |",
            f"| UR5 `kp` 100 → 120, then `make study STUDY=design/studies/ur5.toml` (battery included) | {gain:.1f} "
            "| 15 |",
            f"| a new URDF arm (the Z1) and its study, then `make study STUDY=...` | {new_arm:.1f} | 90 |",
        ]
    )
    records.write(RECORD, "loop-timing", "make loop-timing", body)
    print(body)
    return 0


if __name__ == "__main__":
    sys.exit(main())
