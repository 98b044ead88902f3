"""`make bench-cluster`: `hinfgen.sweep`'s shards on a local Ray cluster, into docs/bench-cluster.md.

Measures, on this machine: Ray's install time and size (a fresh venv under target/), the
overhead Ray adds per shard (the same samples as one direct call and as many Ray tasks on one
worker), the speed-up from one worker to two, and from the measured per-core rate the time of a
10⁶-plant UR5 sweep here and the cluster size that runs it in under 10 minutes.
"""

from __future__ import annotations

import logging
import subprocess
import sys
import time
from pathlib import Path

from tools import records

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / "docs/bench-cluster.md"
STUDY = ROOT / "benches/sweep/ur5.toml"
IR = ROOT / "design/ir"
RAY_PIN = "ray==2.61.0"
SAMPLES = 60  # of the UR5 bench sweep: 1 s at h = 1e-4 s, the H∞ law continuous
SHARDS = 12
TARGET_PLANTS = 1_000_000
TARGET_SECONDS = 600.0

HEADER = """# Sweeps on a Ray cluster

`hinfgen.sweep` runs a study's Monte Carlo sweep as Ray tasks of sample ranges (shards). The
workload is the UR5 sweep of `benches/sweep/ur5.toml`: one plant is a 1-s move of the continuous
H∞ law at h = 1e-4 s, 10⁴ RK4 steps. The cluster is local (127.0.0.1) and started by the
measurement, so these numbers say what Ray costs per shard and how the sweep scales across
workers on one machine, not what a network adds.
"""


def ray_install() -> tuple[float, float]:
    """Seconds and MiB of `pip install ray` into a fresh venv (the wheels may come from pip's cache)."""
    venv = ROOT / "target/ray-install-venv"
    subprocess.run(["rm", "-rf", str(venv)], check=True)
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    before = du_kib(venv)
    t0 = time.monotonic()
    subprocess.run([str(venv / "bin/pip"), "install", "--quiet", "--disable-pip-version-check", RAY_PIN], check=True)
    seconds = time.monotonic() - t0
    mib = (du_kib(venv) - before) / 1024.0
    subprocess.run(["rm", "-rf", str(venv)], check=True)
    return seconds, mib


def du_kib(path: Path) -> int:
    return int(subprocess.run(["du", "-sk", str(path)], capture_output=True, text=True, check=True).stdout.split()[0])


def direct(samples: int) -> float:
    """Seconds of the sweep's samples as one direct call on one thread (no Ray)."""
    import hinfgen

    t0 = time.monotonic()
    hinfgen.sweep_shard(str(STUDY), 0, samples, ir=str(IR), samples=samples, threads=1)
    return time.monotonic() - t0


def on_cluster(cpus: int, samples: int, shards: int) -> float:
    """Seconds for the sweep's samples as `shards` Ray tasks on a local cluster of `cpus` workers,
    from the first submission to the last result (after one warm-up task per worker)."""
    import ray
    from hinfgen import _sweep

    ray.init(
        num_cpus=cpus,
        _node_ip_address="127.0.0.1",
        include_dashboard=False,
        logging_level=logging.ERROR,
        log_to_driver=False,
    )
    try:
        task = ray.remote(num_cpus=1)(_sweep._run_shard)
        ray.get([task.remote(str(STUDY), str(IR), samples, 0, 1, 1, None) for _ in range(cpus)])  # start the workers
        ranges = _sweep.shard_ranges(samples, shards)
        t0 = time.monotonic()
        ray.get([task.remote(str(STUDY), str(IR), samples, a, b, 1, None) for a, b in ranges])
        return time.monotonic() - t0
    finally:
        ray.shutdown()


def main() -> int:
    install_s, install_mib = ray_install()
    t_direct = direct(SAMPLES)
    t_one = on_cluster(1, SAMPLES, SHARDS)
    t_two = on_cluster(2, SAMPLES, SHARDS)
    per_core = SAMPLES / t_direct  # plants/s on one core
    overhead = max(t_one - t_direct, 0.0) / SHARDS
    speedup = t_one / t_two
    efficiency = speedup / 2.0
    here = TARGET_PLANTS / (per_core * 2 * efficiency)
    # Shards of 1000 plants: each pays the measured overhead once.
    shard = 1000
    per_core_sharded = shard / (shard / per_core + overhead)
    cores = TARGET_PLANTS / (per_core_sharded * efficiency * TARGET_SECONDS)
    rows = [
        "| quantity | value |",
        "|---|---|",
        f"| `pip install {RAY_PIN}` into a fresh venv | {install_s:.0f} s, {install_mib:.0f} MiB |",
        f"| {SAMPLES} plants, one direct call, 1 thread | {t_direct:.2f} s ({per_core:.1f} plants/s per core) |",
        f"| the same as {SHARDS} Ray tasks, 1 worker | {t_one:.2f} s |",
        f"| the same as {SHARDS} Ray tasks, 2 workers | {t_two:.2f} s |",
        f"| Ray's overhead per shard | {1e3 * overhead:.0f} ms |",
        f"| speed-up from 1 to 2 workers | {speedup:.2f}× (efficiency {100 * efficiency:.0f} %) |",
        f"| 10⁶ UR5 plants on this machine (2 workers) | {here / 3600:.1f} h |",
        f"| cores for 10⁶ UR5 plants in under 10 min | {cores:.0f} (e.g. {int(-(-cores // 64))} nodes of 64 cores) |",
    ]
    assumptions = (
        "Assumptions of the last two rows: the per-core rate is the direct call's here, shards of 1000 plants "
        "each pay the overhead measured per shard, the workers scale with the efficiency measured from 1 to 2 "
        "workers, the cores of a cluster are as fast as these, and the driver's merge and report (seconds) are "
        "left out. The report's other runs and a network's transfer of the per-shard arrays (a 1000-plant shard "
        "returns about 0.1 MB) are small beside the sweep."
    )
    body = "\n".join(rows) + "\n\n" + assumptions
    if not DOC.exists():
        DOC.write_text(HEADER, encoding="utf-8")
    print(records.write(DOC, "bench-cluster", "make bench-cluster", body))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
