"""A study's Monte Carlo sweep in shards of sample ranges on a Ray cluster: `hinfgen.sweep`.

Sample k of a sweep draws ChaCha8 stream k, so a shard (a range of samples) gives the outcomes
of those samples in the whole sweep whatever the shard size or the number of workers. Each shard
is a Ray task that calls the Rust sweep (`hinfgen.sweep_shard`, the GIL released) and returns
its per-sample metrics as arrays; the driver writes each finished shard to the results folder
before it takes the next, and merges them in sample order into the report `hinfgen.run_study`
writes (`hinfgen.report_sweep`). A sweep interrupted (Ctrl-C, a killed driver) continues from the
finished shards with `resume=True`; a worker killed mid-shard is retried by Ray (`max_retries`).

This file is embedded in the extension and run at its import as `hinfgen._sweep`, so it imports
`hinfgen` and Ray only inside its functions.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import socket
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

# The shard whose first attempt exits, to test that Ray's retry gives the same result.
FAIL_SHARD_ENV = "HINFGEN_SWEEP_FAIL_SHARD"
MANIFEST = "sweep.json"
# Bumped when the results folder's files change meaning.
RESULTS_VERSION = 1

Progress = Callable[[int, int, float, float], None]


def shard_ranges(samples: int, shards: int) -> list[tuple[int, int]]:
    """`shards` contiguous ranges covering 0..samples, their sizes differing by at most one."""
    base, extra = divmod(samples, shards)
    ranges, start = [], 0
    for i in range(shards):
        stop = start + base + (1 if i < extra else 0)
        ranges.append((start, stop))
        start = stop
    return ranges


def _shard_file(results: Path, index: int) -> Path:
    return results / f"shard-{index:05d}.npz"


def _identity(study: Path, plan: dict[str, Any], ranges: list[tuple[int, int]]) -> dict[str, Any]:
    """What a results folder's shards belong to: the study file's bytes, its arm's model and the
    sweep's samples and shards."""
    return {
        "version": RESULTS_VERSION,
        "study": str(study),
        "study_sha256": hashlib.sha256(study.read_bytes()).hexdigest(),
        "arm": plan["arm"],
        "model_hash": plan["model_hash"],
        "samples": plan["samples"],
        "runs": [list(r) for r in plan["runs"]],
        "shards": [list(r) for r in ranges],
    }


def _open_results(results: Path, identity: dict[str, Any], resume: bool) -> dict[int, dict[str, Any]]:
    """The finished shards of `results` (none for a new folder), after checking that they are this
    sweep's; the folder and its manifest are created when new."""
    manifest = results / MANIFEST
    if manifest.exists():
        old = json.loads(manifest.read_text())
        if old != identity:
            raise ValueError(
                f"results {results}: holds the shards of another sweep (study {old.get('study')}, "
                f"{old.get('samples')} samples in {len(old.get('shards', []))} shards); "
                "choose another results folder or remove this one"
            )
        if not resume:
            raise ValueError(
                f"results {results}: holds shards of this sweep already; pass resume=True to continue it, "
                "or remove the folder to start again"
            )
    elif results.exists() and any(results.iterdir()):
        raise ValueError(f"results {results}: exists and is not a sweep's results folder; choose another")
    else:
        results.mkdir(parents=True, exist_ok=True)
        tmp = manifest.with_suffix(".tmp")
        tmp.write_text(json.dumps(identity, indent=1, sort_keys=True) + "\n")
        os.replace(tmp, manifest)
    done = {}
    for index, (start, stop) in enumerate(identity["shards"]):
        path = _shard_file(results, index)
        if path.exists():
            done[index] = _read_shard(path, start, stop, len(identity["runs"]))
    return done


def _read_shard(path: Path, start: int, stop: int, runs: int) -> dict[str, Any]:
    import numpy as np

    with np.load(path, allow_pickle=False) as z:
        shard = {
            "start": int(z["start"]),
            "max_e": z["max_e"],
            "l2_e": z["l2_e"],
            "saturated": z["saturated"],
            "failures": [tuple(f) for f in json.loads(str(z["failures"]))],
        }
    if shard["start"] != start or shard["max_e"].shape[:2] != (stop - start, runs):
        raise ValueError(f"results {path}: does not hold samples {start}..{stop} of this sweep; remove the file")
    return shard


def _write_shard(path: Path, shard: dict[str, Any]) -> None:
    """Write a shard's arrays whole, or not at all (a temporary file renamed)."""
    import numpy as np

    tmp = path.with_suffix(".tmp")
    with open(tmp, "wb") as f:
        np.savez(
            f,
            start=np.int64(shard["start"]),
            max_e=shard["max_e"],
            l2_e=shard["l2_e"],
            saturated=shard["saturated"],
            failures=np.array(json.dumps([list(x) for x in shard["failures"]])),
        )
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _connect(address: str | None) -> Any:
    """Ray, connected to the cluster at `address` ("host:port" of its head), or to a local one
    started here when `address` is None."""
    import ray

    if address is None:
        if not ray.is_initialized():
            ray.init(include_dashboard=False, logging_level=logging.ERROR, log_to_driver=False)
        return ray
    host, _, port = address.rpartition(":")
    if not host or not port.isdigit():
        raise ValueError(
            f"address {address!r}: must be host:port of a Ray cluster's head (as `ray start --head` prints)"
        )
    if ray.is_initialized() and ray.get_runtime_context().gcs_address == address:
        return ray
    try:
        socket.create_connection((host, int(port)), timeout=3.0).close()
    except OSError as e:
        raise ValueError(
            f"address {address!r}: no Ray cluster answers there ({e.strerror or e}); start one with "
            "`ray start --head` and pass the address it prints"
        ) from None
    if ray.is_initialized():
        ray.shutdown()
    ray.init(address=address, logging_level=logging.ERROR, log_to_driver=False)
    return ray


def _run_shard(
    study: str, ir: str, samples: int | None, start: int, stop: int, threads: int, fail_marker: str | None
) -> dict[str, Any]:
    """One shard, on a worker: samples start..stop of the sweep. With `fail_marker`, the first
    attempt (the marker file not yet there) leaves the worker process at once."""
    if fail_marker is not None and not os.path.exists(fail_marker):
        Path(fail_marker).touch()
        os._exit(1)
    import hinfgen

    shard: dict[str, Any] = hinfgen.sweep_shard(study, start, stop, ir=ir, samples=samples, threads=threads)
    return shard


def _print_progress(done: int, total: int, plants_per_s: float, seconds_left: float) -> None:
    left = "?" if seconds_left != seconds_left else f"{seconds_left:.0f} s"
    print(f"sweep: {done}/{total} shards, {plants_per_s:.0f} plants/s, {left} left", file=sys.stderr, flush=True)


def sweep(
    study: str | os.PathLike[str],
    out: str | os.PathLike[str],
    *,
    address: str | None = None,
    shards: int | None = None,
    results: str | os.PathLike[str] | None = None,
    resume: bool = False,
    ir: str | os.PathLike[str] = "design/ir",
    samples: int | None = None,
    battery: bool = True,
    max_retries: int = 3,
    threads: int = 1,
    progress: Progress | None = _print_progress,
) -> list[str]:
    """Run study `study` with its sweep in `shards` Ray tasks and write the report folder `out`,
    the one `hinfgen.run_study(study, out)` writes. Returns the summary lines run_study returns.

    `address` is the head of a running cluster (host:port); None starts a local one. Finished
    shards go to `results` (default: `out` with `.shards` appended) before the merge, and
    `resume=True` continues a sweep from them. Each task runs its samples on `threads` threads
    and is retried `max_retries` times if its worker dies. `progress(shards done, shards,
    plants/s, seconds left)` is called after each shard (default: a line on stderr).
    """
    import hinfgen
    import numpy as np

    # The driver names the files as given, so that the report is the one run_study writes; the
    # workers get them absolute.
    study_path, out_path, ir_path = Path(study), Path(out), Path(ir)
    plan = hinfgen.sweep_plan(str(study_path), ir=str(ir_path), samples=samples)
    total = int(plan["samples"])
    count = shards if shards is not None else min(total, 64)
    if not 1 <= count <= total:
        raise ValueError(f"shards: must be 1 to {total} (the sweep's samples), got {count}")
    if max_retries < 0 or threads < 1:
        raise ValueError(f"max_retries must be >= 0 and threads >= 1, got {max_retries} and {threads}")
    ranges = shard_ranges(total, count)
    results_path = Path(results) if results is not None else out_path.with_name(out_path.name + ".shards")
    done = _open_results(results_path, _identity(study_path, plan, ranges), resume)
    todo = [i for i in range(count) if i not in done]
    if todo:
        ray = _connect(address)
        task = ray.remote(num_cpus=threads, max_retries=max_retries)(_run_shard)
        fail = os.environ.get(FAIL_SHARD_ENV)
        pending = {}
        for i in todo:
            marker = str(results_path / f".fail-shard-{i}") if fail == str(i) else None
            start, stop = ranges[i]
            ref = task.remote(str(study_path.resolve()), str(ir_path.resolve()), samples, start, stop, threads, marker)
            pending[ref] = i
        t0, plants = time.monotonic(), 0
        remaining = sum(b - a for i, (a, b) in enumerate(ranges) if i in todo)
        try:
            while pending:
                ready, _ = ray.wait(list(pending), num_returns=1)
                for ref in ready:
                    i = pending.pop(ref)
                    try:
                        shard = ray.get(ref)
                    except Exception as e:  # a task that failed on every attempt, or a Rust error
                        first = str(e).strip().splitlines()[-1] if str(e).strip() else type(e).__name__
                        raise RuntimeError(
                            f"shard {i} (samples {ranges[i][0]}..{ranges[i][1]}) failed: {first}"
                        ) from None
                    _write_shard(_shard_file(results_path, i), shard)
                    done[i] = shard
                    a, b = ranges[i]
                    plants += b - a
                    remaining -= b - a
                    rate = plants / max(time.monotonic() - t0, 1e-9)
                    if progress is not None:
                        progress(len(done), count, rate, remaining / rate if rate > 0 else float("nan"))
        finally:
            for ref in pending:
                ray.cancel(ref, force=True)
    order = sorted(done)
    max_e = np.concatenate([done[i]["max_e"] for i in order])
    l2_e = np.concatenate([done[i]["l2_e"] for i in order])
    saturated = np.concatenate([done[i]["saturated"] for i in order])
    failures = [(int(k), int(r), str(m)) for i in order for k, r, m in done[i]["failures"]]
    lines: list[str] = hinfgen.report_sweep(
        str(study_path),
        str(out_path),
        max_e,
        l2_e,
        saturated,
        failures,
        ir=str(ir_path),
        battery=battery,
        samples=samples,
    )
    return lines
