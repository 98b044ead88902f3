"""Seeded arm files for benchmarks, the scaling study and the random-arm sweep.

`general_arm(n)` is the benchmark family: uniform rods with a 20 % seeded spread of mass and
length, relative angles, gravity pointing against angle zero. `random_arm(n, seed)` varies
everything an arm file can: the angle convention, the direction of angle zero, point masses
off the rod's middle, and diagonal gains. Both are physical (positive masses and inertias).

    python -m tools.arms --out target/bench/arms --general 2 3 4 5 6 7 8
    python -m tools.arms --out DIR --random 4 --seed 11
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np
import tomli_w


def general_arm(n: int) -> dict[str, Any]:
    """The benchmark arm with n links (seed 1000 + n)."""
    rng = np.random.default_rng(1000 + n)
    links = []
    for _ in range(n):
        mass, length = float(rng.uniform(0.8, 1.2) * 2.0), float(rng.uniform(0.8, 1.2) * 0.4)
        links.append({"mass": mass, "length": length, "com": length / 2, "inertia": mass * length**2 / 12})
    return {
        "name": f"general_{n}link",
        "angles": "relative",
        "gravity": {"magnitude": 9.81, "reference": "up"},
        "links": links,
        "controller": {"kp": 100.0, "kv": 20.0, "q": 100.0},
    }


def random_arm(n: int, seed: int) -> dict[str, Any]:
    """A seeded random but physical arm with n links, named `random_<n>link_s<seed>`."""
    rng = np.random.default_rng([seed, n])
    links = []
    for _ in range(n):
        mass = float(rng.uniform(0.2, 12.0))  # [kg]
        length = float(rng.uniform(0.1, 1.0))  # [m]
        com = float(length * rng.uniform(0.1, 0.9))  # [m]
        inertia = float(mass * length**2 * rng.uniform(0.005, 0.1))  # [kg m^2]
        links.append({"mass": mass, "length": length, "com": com, "inertia": inertia})
    kp = [float(x) for x in rng.uniform(20.0, 200.0, n)]
    kv = [float(2.0 * np.sqrt(k) * rng.uniform(0.8, 1.5)) for k in kp]
    return {
        "name": f"random_{n}link_s{seed}",
        "angles": str(rng.choice(["absolute", "relative"])),
        "gravity": {"magnitude": 9.81, "reference": str(rng.choice(["up", "down", "horizontal"]))},
        "links": links,
        "controller": {"kp": kp, "kv": kv, "q": 100.0},
    }


def write(doc: dict[str, Any], out: Path, header: str) -> Path:
    """Write one arm file `out/<name>.toml` and return its path."""
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{doc['name']}.toml"
    path.write_text(f"# {header}\n" + tomli_w.dumps(doc), encoding="utf-8")
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tools.arms", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="directory for the arm files")
    parser.add_argument("--general", type=int, nargs="*", default=[], metavar="N", help="benchmark arms")
    parser.add_argument("--random", type=int, nargs="*", default=[], metavar="N", help="random arms")
    parser.add_argument("--seed", type=int, default=1, help="seed of the random arms")
    args = parser.parse_args(argv)
    for n in args.general:
        write(general_arm(n), args.out, f"Benchmark arm written by `python -m tools.arms --general {n}`.")
    for n in args.random:
        write(
            random_arm(n, args.seed),
            args.out,
            f"Random arm written by `python -m tools.arms --random {n} --seed {args.seed}`.",
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
