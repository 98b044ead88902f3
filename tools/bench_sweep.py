"""`make bench-sweep`: the Monte Carlo sweep's speed per core, in one run, into docs/bench-sweep.md.

The sweeps of benches/sweep/<arm>.toml (the paper arm, the UR5, the Panda; the H∞ law run
continuously, so the simulator evaluates the law and the plant at every RK4 stage) are timed by
target/release/examples/bench_sweep with the law and the plant called apart (the simulator before
the fused closed-loop functions) and fused, on 1 thread and on every thread. Then perf records
where the time of the UR5's fused sweep on one thread goes, when perf is on the machine.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from tools import records

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "target/release/examples/bench_sweep"
LANES = ROOT / "target/release/examples/bench_lanes"
DOC = ROOT / "docs/bench-sweep.md"
# The goals the sweep's speed is held to: times the separate path's rate on one core, and RK4
# steps per second of a 7-dof sweep on the whole machine.
GOAL_SPEEDUP = 3.0
GOAL_STEPS = 3e6

HEADER = """# The sweep's speed per core

A Monte Carlo sweep's plants per second and RK4 steps per second, with the controller's law and the
plant's forward dynamics called one after the other ("separate": the generated `computed_torque`,
`hinf_auxiliary` and `forward_dynamics_param` per stage, the path of a controller that knows a payload) and in one
generated call ("fused": `closed_loop_hinf_torque`, the law, its saturation and the plant in one
CSE'd graph). The sweeps are `benches/sweep/<arm>.toml`: the H∞ law run continuously (the law at
every RK4 stage; a sampled law is evaluated once per control period and the plant alone at the
stages), 1 s at h = 1e-4 s, 10⁴ RK4 steps per plant, on plants with uncertain link masses. Best of
three; the machine is shared, so the numbers move by 10-20 % between runs.
"""


def measurements() -> list[dict[str, float | str]]:
    out = subprocess.run([str(BENCH)], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    return [json.loads(line) for line in out.splitlines() if line.startswith("{")]


SEPARATE = ("computed_torque", "hinf_auxiliary", "forward_dynamics_param")
FUSED = "closed_loop_hinf_torque"


def op_counts(arm: str) -> dict[str, int]:
    """Operations per call after CSE, from the arm's IR."""
    ir = json.loads((ROOT / "design/ir" / f"{arm}.json").read_text(encoding="utf-8"))
    return {f["name"]: int(f["op_count"]) for f in ir["functions"]}


def table(rows: list[dict[str, float | str]]) -> tuple[str, list[str]]:
    by = {(r["arm"], r["evaluation"], r["threads"]): r for r in rows}
    lines = [
        "| arm | n | threads | separate: plants/s | separate: RK4 steps/s | fused: plants/s | fused: RK4 steps/s "
        "| fused / separate | operations per RK4 step, separate / fused | fused: operations per second per thread |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    verdicts = []
    for arm, n, threads in sorted(
        {(str(r["arm"]), int(r["n"]), int(r["threads"])) for r in rows}, key=lambda k: (k[1], k[2])
    ):
        sep, fus = by[(arm, "separate", threads)], by[(arm, "fused", threads)]
        rate = {
            k: (float(v["samples"]) / float(v["seconds"]), float(v["steps"]) / float(v["seconds"]))
            for k, v in (("s", sep), ("f", fus))
        }
        speedup = rate["f"][1] / rate["s"][1]
        ops = op_counts(arm)
        # Four stages per RK4 step, each one law and one plant evaluation.
        step_ops = (4 * sum(ops[f] for f in SEPARATE), 4 * ops[FUSED])
        per_thread = step_ops[1] * rate["f"][1] / threads
        lines.append(
            f"| {arm} | {n} | {threads} | {rate['s'][0]:.0f} | {rate['s'][1]:.3g} | {rate['f'][0]:.0f} | "
            f"{rate['f'][1]:.3g} | {speedup:.2f}× | {step_ops[0]} / {step_ops[1]} | {per_thread / 1e9:.2f} G |"
        )
        if threads == 1 and arm in ("ur5", "panda"):
            verdicts.append(
                f"- {arm}, one core: {speedup:.2f}× the separate path's rate; the goal is {GOAL_SPEEDUP:g}×: "
                + ("met." if speedup >= GOAL_SPEEDUP else "not met.")
            )
        if threads == 1 and arm in ("ur5", "panda"):
            verdicts.append(
                f"  The fused graph has {step_ops[1] / step_ops[0]:.0%} of the separate calls' operations "
                f"({step_ops[1]} against {step_ops[0]} per step): the three calls share little beyond the "
                "sines and cosines, so fusing cannot give 3× on its own; the thread runs "
                f"{per_thread / 1e9:.2f} G generated operations per second."
            )
        if threads > 1 and n == 7:
            need = GOAL_STEPS * step_ops[1] / threads
            verdicts.append(
                f"- {arm} (7 dof) on {threads} threads: {rate['f'][1]:.3g} RK4 steps/s; the goal is {GOAL_STEPS:.0e}: "
                + (
                    "met."
                    if rate["f"][1] >= GOAL_STEPS
                    else f"not met ({GOAL_STEPS / rate['f'][1]:.1f}× short): at {step_ops[1]} operations per step it "
                    f"needs {need / 1e9:.1f} G operations per second per thread, against {per_thread / 1e9:.2f} G "
                    "measured: neither fusing (above) nor two plants per call in SIMD lanes (below) comes near it."
                )
            )
    return "\n".join(lines), verdicts


def lanes(share: float | None) -> str:
    """The closed-loop H∞ function on two plants per call (SIMD lanes) against one per call."""
    out = subprocess.run([str(LANES)], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    rows = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    lines = [
        "| arm | n | f64, one plant per call [ns per plant] | two lanes, two plants per call [ns per plant] "
        "| speed-up |",
        "|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['arm']} | {r['n']} | {r['f64_ns']:.0f} | {r['lanes_ns']:.0f} | {r['f64_ns'] / r['lanes_ns']:.2f}× |"
        )
    best = max(rows, key=lambda r: r["f64_ns"] / r["lanes_ns"])
    speedup = best["f64_ns"] / best["lanes_ns"]
    if share is None:
        estimate = f"At best ({best['arm']}) the function is {speedup:.2f}× faster in lanes"
    else:
        # Amdahl: only the fused function's share of the sweep's time (the profile below) speeds up.
        gain = 1.0 / (1.0 - share + share / speedup)
        estimate = (
            f"At best ({best['arm']}) the lanes would make the sweep about {gain:.2f}× faster (the function is "
            f"{share:.0%} of the UR5 sweep's time in the profile below)"
        )
    return "\n".join(
        [
            "Several plants per call (`make bench-sweep` runs `examples/bench_lanes.rs`): each arm crate's `lanes` "
            "module (cargo feature `lanes`, off by default) prints the closed-loop functions on two f64 lanes, one "
            "plant per lane, the same operations in the same order; the bench first checks every lane against the "
            "f64 function bit for bit at the reference samples, then times both on those samples (best of "
            "9 alternating rounds of 200000 plant evaluations each, the flat inputs loaded by both):",
            "",
            *lines,
            "",
            f"{estimate}; elsewhere they gain little or lose (the loads of two plants' inputs and the doubled work "
            "arrays eat the packed arithmetic's gain), so the simulator does not use them.",
        ]
    )


def profile() -> tuple[str, float | None]:
    """perf's flat profile of the UR5's fused sweep on one thread: the symbols over 0.5 %, and the
    share of the fused closed-loop function (None without perf)."""
    if shutil.which("perf") is None:
        return "perf is not on this machine: no profile.", None
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "perf.data"
        rec = subprocess.run(
            ["perf", "record", "-o", str(data), str(BENCH), "ur5", "fused", "1"], capture_output=True, text=True
        )
        if rec.returncode != 0:
            why = rec.stderr.strip().splitlines()[-1] if rec.stderr.strip() else rec.returncode
            return f"perf record failed here: {why}", None
        rep = subprocess.run(
            ["perf", "report", "-i", str(data), "--no-children", "--stdio", "--sort", "symbol"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    rows = ["| share | symbol |", "|---|---|"]
    fused = None
    for line in rep.splitlines():
        m = re.match(r"\s+([0-9.]+)%\s+\[\.\]\s+(.*)$", line)
        if m and float(m.group(1)) >= 0.5:
            symbol = m.group(2).strip().replace("|", "\\|")
            rows.append(f"| {float(m.group(1)):.1f} % | `{symbol[:110]}` |")
            if fused is None and "closed_loop_hinf_torque" in symbol:
                fused = float(m.group(1)) / 100.0
    return "\n".join(rows), fused


def main() -> int:
    rows = measurements()
    body, verdicts = table(rows)
    where, share = profile()
    text = "\n\n".join(
        [
            body,
            "\n".join(verdicts),
            lanes(share),
            "Where the time of the UR5's fused sweep on one thread goes (perf, flat, by symbol):",
            where,
        ]
    )
    if not DOC.exists():
        DOC.write_text(HEADER, encoding="utf-8")
    records.write(DOC, "bench-sweep", "make bench-sweep", text)
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
