"""CasADi evaluations of every generated function at seeded random states.

The Rust cross-check tests compare the generated code against these values, so `cargo test`
needs no Python. Values are stored column-major, one sample per row, as shortest round-trip
decimal strings of the doubles CasADi computed.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from . import hinf
from .functions import Design, nominal_parameters
from .ir import reach

SAMPLES = 20
SCHEMA_VERSION = 1


def seed_for(name: str) -> int:
    """A seed that depends only on the arm's name."""
    return int(hashlib.sha256(name.encode("utf-8")).hexdigest()[:8], 16)


@dataclass
class _Sampler:
    """How each input port is drawn for one arm: the arm's numbers, computed once."""

    design: Design

    def __post_init__(self) -> None:
        cfg = self.design.config
        self.n = cfg.n
        self.planar = cfg.chain is None
        self.nominal = nominal_parameters(cfg)
        self.torque_scale = self.nominal["mass"].sum() * max(cfg.gravity.magnitude, 1.0) * reach(cfg)
        self.lo, self.hi = hinf.ranges(cfg.limits)
        n, p = self.n, self.design.p
        # The design the laws take at run time: the designed one, its matrices scaled as a whole
        # per sample (K_p, K_v stay symmetric positive definite) and r scaled around its value.
        self.designed = {
            "kp": cfg.controller.kp,
            "kv": cfg.controller.kv,
            "p21": p[n:, :n],
            "p22": p[n:, n:],
            "r": np.array([[self.design.certificate.r]]),
        }

    def draw(self, rng: np.random.Generator, port_name: str, point: dict[str, np.ndarray]) -> np.ndarray:
        return np.asarray(self._sample(rng, port_name, point), dtype=float)

    def _sample(self, rng: np.random.Generator, port_name: str, point: dict[str, np.ndarray]) -> Any:
        n, nominal = self.n, self.nominal
        if port_name == "q":
            return rng.uniform(self.lo, self.hi, n)
        if port_name in ("qd", "ed"):
            return rng.uniform(-3.0, 3.0, n)
        if port_name in ("qdd", "qdd_ref"):
            return rng.uniform(-10.0, 10.0, n)
        if port_name in ("tau", "tau_ext"):
            return rng.uniform(-self.torque_scale, self.torque_scale, n)
        if port_name == "effort":  # some joints saturate, some do not
            return rng.uniform(0.05, 2.0, n) * self.torque_scale
        if port_name == "q_ref":
            return point["q"] + rng.uniform(-0.5, 0.5, n)
        if port_name == "qd_ref":
            return point["qd"] + rng.uniform(-1.0, 1.0, n)
        if port_name == "e":
            return rng.uniform(-0.5, 0.5, n)
        if port_name in self.designed:
            return self.designed[port_name] * rng.uniform(0.5, 2.0)
        # Parametric plants: a physical arm that differs from the nominal one.
        if port_name == "mass":
            return nominal["mass"] * rng.uniform(0.5, 1.5, (n, 1))
        if not self.planar:
            if port_name == "com":  # shifted by up to 2 cm per axis
                return nominal["com"] + rng.uniform(-0.02, 0.02, (n, 3))
            if port_name == "inertia":  # each tensor scaled as a whole, so it stays positive definite
                return nominal["inertia"] * rng.uniform(0.5, 1.5, (n, 1))
        else:
            length, com, inertia = nominal["length"], nominal["com"], nominal["inertia"]
            if port_name == "length":
                return length * rng.uniform(0.8, 1.2, (n, 1))
            if port_name == "com":
                return com * rng.uniform(0.8, 1.2, (n, 1))
            if port_name == "inertia":
                scaled = inertia * rng.uniform(0.5, 1.5, (n, 1))  # drawn first: the reference's order
                return scaled + rng.uniform(0.0, 0.1, (n, 1)) * nominal["mass"] * length**2 / 12.0
        if port_name == "armature":  # nonzero even where the nominal is 0, so the term is exercised
            if self.planar:
                scale = nominal["mass"] * nominal["length"] ** 2 / 12.0
            else:
                scale = nominal["inertia"][:, :3].mean(axis=1, keepdims=True)
            return nominal["armature"] * rng.uniform(0.5, 1.5, (n, 1)) + rng.uniform(0.0, 1.0, (n, 1)) * scale
        raise KeyError(f"no sampling rule for input {port_name!r}")


def evaluations(design: Design, samples: int = SAMPLES) -> dict[str, Any]:
    rng = np.random.default_rng(seed_for(design.config.name))
    sampler = _Sampler(design)
    functions = {}
    for spec in design.functions:
        f = spec.function
        ins: dict[str, list[list[float]]] = {p.name: [] for p in spec.inputs}
        outs: dict[str, list[list[float]]] = {p.name: [] for p in spec.outputs}
        for _ in range(samples):
            point: dict[str, np.ndarray] = {}
            for port in spec.inputs:
                point[port.name] = sampler.draw(rng, port.name, point)
            res = f.call({k: ca.DM(v) for k, v in point.items()})
            for port in spec.inputs:
                ins[port.name].append([float(x) for x in np.asarray(point[port.name]).ravel(order="F")])
            for port in spec.outputs:
                outs[port.name].append([float(x) + 0.0 for x in np.asarray(res[port.name]).ravel(order="F")])
        functions[f.name()] = {"inputs": ins, "outputs": outs}
    return {
        "schema_version": SCHEMA_VERSION,
        "arm": design.config.name,
        "seed": seed_for(design.config.name),
        "samples": samples,
        "functions": functions,
    }
