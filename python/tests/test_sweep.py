"""`hinfgen.sweep` on a local Ray cluster (127.0.0.1, 2 CPUs, started here): the report equals the
one of the sweep run locally by rayon at any shard count, through a worker killed mid-shard and
through an interrupted sweep resumed; bad inputs get one clear error each."""

from __future__ import annotations

import logging
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import hinfgen
import pytest

ROOT = Path(__file__).resolve().parent.parent.parent
STUDY = ROOT / "design/studies/paper_robustness.toml"
SAMPLES = 10  # small: the sweep's runs are 2 s at h = 1e-4 s
KW: dict[str, Any] = {"ir": ROOT / "design/ir", "battery": False, "samples": SAMPLES}


@pytest.fixture(scope="module")
def cluster() -> Iterator[str]:
    """A Ray cluster of this process on 127.0.0.1 with 2 CPUs; yields its address."""
    import ray

    ray.init(
        num_cpus=2,
        _node_ip_address="127.0.0.1",
        include_dashboard=False,
        logging_level=logging.ERROR,
        log_to_driver=False,
    )
    try:
        yield str(ray.get_runtime_context().gcs_address)
    finally:
        ray.shutdown()


@pytest.fixture(scope="module")
def local(tmp_path_factory: pytest.TempPathFactory) -> bytes:
    """The report of the sweep run here by rayon."""
    out = tmp_path_factory.mktemp("local") / "report"
    hinfgen.run_study(STUDY, out, uncertainty=True, **KW)
    return (out / "report.md").read_bytes()


def robustness_table(report: bytes) -> bytes:
    """The report's sweep section, where the percentile tables are."""
    text = report.decode()
    start = text.index("Robustness: Monte Carlo")
    return text[start:].encode()


@pytest.mark.parametrize("shards", [1, 2, 7])
def test_ray_equals_local_at_any_shard_count(cluster: str, local: bytes, tmp_path: Path, shards: int) -> None:
    done: list[tuple[int, int]] = []
    hinfgen.sweep(
        STUDY, tmp_path / "r", address=cluster, shards=shards, progress=lambda d, t, *_: done.append((d, t)), **KW
    )
    report = (tmp_path / "r/report.md").read_bytes()
    assert robustness_table(report) == robustness_table(local)
    assert report == local
    assert done[-1] == (shards, shards) and len(done) == shards
    assert len(list((tmp_path / "r.shards").glob("shard-*.npz"))) == shards


def test_a_worker_killed_mid_shard_is_retried(
    cluster: str, local: bytes, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("HINFGEN_SWEEP_FAIL_SHARD", "3")
    hinfgen.sweep(STUDY, tmp_path / "r", address=cluster, shards=5, progress=None, **KW)
    assert (tmp_path / "r.shards/.fail-shard-3").exists()  # its first attempt ran and exited
    assert (tmp_path / "r/report.md").read_bytes() == local


def test_an_interrupted_sweep_resumes(cluster: str, local: bytes, tmp_path: Path) -> None:
    def stop_after_two(done: int, total: int, rate: float, left: float) -> None:
        if done == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        hinfgen.sweep(STUDY, tmp_path / "r", address=cluster, shards=5, progress=stop_after_two, **KW)
    assert len(list((tmp_path / "r.shards").glob("shard-*.npz"))) == 2
    assert not (tmp_path / "r").exists()
    with pytest.raises(ValueError, match="pass resume=True to continue it"):
        hinfgen.sweep(STUDY, tmp_path / "r", address=cluster, shards=5, progress=None, **KW)
    done: list[int] = []
    hinfgen.sweep(
        STUDY, tmp_path / "r", address=cluster, shards=5, resume=True, progress=lambda d, *_: done.append(d), **KW
    )
    assert done == [3, 4, 5]  # the two finished shards were not run again
    assert (tmp_path / "r/report.md").read_bytes() == local


def test_errors_are_one_clear_line(cluster: str, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"^address '127\.0\.0\.1:1': no Ray cluster answers there \(.*\); start one"):
        hinfgen.sweep(STUDY, tmp_path / "a", address="127.0.0.1:1", shards=2, **KW)
    with pytest.raises(ValueError, match=r"paper\.toml: has no \[uncertainty\] table: there is no sweep to run$"):
        hinfgen.sweep(ROOT / "design/studies/paper.toml", tmp_path / "b", address=cluster, ir=ROOT / "design/ir")
    hinfgen.sweep(STUDY, tmp_path / "c", address=cluster, shards=2, progress=None, **KW)
    other = {**KW, "samples": SAMPLES - 2}
    with pytest.raises(
        ValueError,
        match=r"c\.shards: holds the shards of another sweep \(study .*paper_robustness\.toml, "
        r"10 samples in 2 shards\); choose another results folder or remove this one$",
    ):
        hinfgen.sweep(
            STUDY, tmp_path / "d", address=cluster, shards=2, results=tmp_path / "c.shards", resume=True, **other
        )
    for bad in (ValueError("shards: must be 1 to 10"),):
        with pytest.raises(ValueError, match=str(bad)):
            hinfgen.sweep(STUDY, tmp_path / "e", address=cluster, shards=11, **KW)
