"""`make test-sweep` / `make sweep`: seeded random arms through the whole pipeline.

For each n it writes a random but physical arm file (tools.arms.random_arm), derives it with
`python -m design build`, renders a crate with hinfgen-codegen, and runs hinfgen-check's
cross-check and physics tests on it, exactly as `make ARM=` does for an arm in the tree. The
arms live in a scratch workspace under target/sweep (a copy of core/ and check/ beside the
generated crate), so the tree, design/ir and generated/ are never touched.

    python -m tools.sweep --seed 7 --n 2 5 8
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import tomli_w

from . import arms

ROOT = Path(__file__).resolve().parents[1]
CODEGEN = ROOT / "target" / "release" / "hinfgen-codegen"


def scratch_workspace(work: Path) -> None:
    """core/ and check/ copied beside the generated crate, under a workspace like hinfgen's."""
    for crate in ("core", "check"):
        shutil.copytree(ROOT / crate, work / crate, ignore=shutil.ignore_patterns("target"))
    root = tomllib.loads((ROOT / "Cargo.toml").read_text(encoding="utf-8"))
    workspace = {
        key: value for key, value in root["workspace"].items() if key.startswith(("package", "dependencies", "lints"))
    }
    workspace["members"] = ["core", "check", "generated"]
    workspace["resolver"] = root["workspace"]["resolver"]
    (work / "Cargo.toml").write_text(
        "# Scratch workspace of `python -m tools.sweep`.\n" + tomli_w.dumps({"workspace": workspace})
    )
    shutil.copy(ROOT / "Cargo.lock", work / "Cargo.lock")  # the same dependency versions, no resolution


def run(cmd: list[str], **kwargs: object) -> None:
    print("+ " + " ".join(str(c) for c in cmd), flush=True)
    subprocess.run(cmd, check=True, cwd=ROOT, **kwargs)  # type: ignore[call-overload]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tools.sweep", description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--n", type=int, nargs="+", required=True, help="numbers of links")
    parser.add_argument("--work", type=Path, default=ROOT / "target" / "sweep", help="scratch directory")
    args = parser.parse_args(argv)
    if not CODEGEN.exists():
        print(f"error: {CODEGEN} is missing: run `make {CODEGEN.relative_to(ROOT)}`", file=sys.stderr)
        return 1
    work: Path = args.work
    shutil.rmtree(work, ignore_errors=True)
    arm_dir, ir_dir = work / "design" / "arms", work / "design" / "ir"
    files = [arms.write(arms.random_arm(n, args.seed), arm_dir, f"tools.sweep --seed {args.seed}") for n in args.n]
    t0 = time.perf_counter()
    run([sys.executable, "-m", "design", "build", "--quiet", "--out", str(ir_dir), *map(str, files)])
    run([str(CODEGEN), "--ir", str(ir_dir), "--out", str(work / "generated"), "--arm-dir", str(arm_dir)])
    scratch_workspace(work)
    # A target folder of its own: the scratch crates have the main tree's names and relative
    # paths, so in the main target folder cargo would take their builds for the tree's.
    env = {**os.environ, "CARGO_TARGET_DIR": str(ROOT / "target" / "sweep-target"), "INSTA_UPDATE": "no"}
    run(
        ["cargo", "test", "--quiet", "--release", "--manifest-path", str(work / "Cargo.toml"), "-p", "hinfgen-check"],
        env=env,
    )
    names = ", ".join(f.stem for f in files)
    print(
        f"sweep: {len(files)} random arms ({names}) derived, generated and checked in {time.perf_counter() - t0:.1f} s"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
