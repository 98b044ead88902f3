"""Arm description files (design/arms/*.toml): parsing into typed, validated dataclasses.

Every problem is reported as one ``ConfigError`` line of the form

    design/arms/x.toml: links[1].mass: must be in [1e-06, 1e+06] [kg], got -1.0

naming the file, the field and what is allowed.
"""

from __future__ import annotations

import dataclasses
import math
import re
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from . import bounds, facts, urdf
from .hinf import HinfSettings

ANGLE_CONVENTIONS = ("absolute", "relative")
# Direction that a link at angle 0 points to. Angles grow counter-clockwise for "horizontal";
# for "up"/"down" the link at angle θ has horizontal offset sin θ (the paper's convention).
REFERENCE_DIRECTIONS = ("up", "down", "horizontal")
# An arm's name becomes a Rust module of the generated crate and, in CamelCase, its type. The
# naming rules (the identifier pattern, Rust's keywords, the crate's reserved module and type
# names) and the spelling are facts shared with codegen: design/facts.toml.
NAME_PATTERN = facts.NAME_PATTERN
RUST_KEYWORDS = facts.RUST_KEYWORDS
RESERVED_MODULES = facts.RESERVED_MODULES
RESERVED_TYPES = facts.RESERVED_TYPES
type_name = facts.type_name

TOP_KEYS = {"name", "angles", "gravity", "links", "controller", "hinf"}
URDF_TOP_KEYS = {
    "name",
    "urdf",
    "base_link",
    "tip_link",
    "locked_joints",
    "lock_off_chain",
    "armature",
    "effort",
    "gravity",
    "controller",
    "hinf",
}
DEFAULT_GRAVITY = (0.0, 0.0, -9.81)  # URDF convention: z up
# The supported range, checked before any work starts (README "Supported range": measured derive
# time and memory of random arms, and of the grid and multistart at their limits).
MAX_LINKS = 32  # links of a planar arm or joints of a URDF chain
MAX_GRID_POINTS = 1_000_000  # configurations of the β* grid: grid for n = 2, grid² for n = 3
MAX_STARTS = 1000  # IPOPT starts of the β* multistart

HINF_KEYS = {"mode", "target_gamma", "r_min", "q_scale_min", "q_scale_max", "grid", "starts", "seed", "control_period"}
HINF_MODES = ("fixed_r", "target_gamma", "optimal_q_scale")
GRAVITY_KEYS = {"magnitude", "reference"}
LINK_KEYS = {"mass", "length", "com", "inertia", "effort", "armature"}
CONTROLLER_KEYS = {"kp", "kv", "q", "w", "r"}


class ConfigError(ValueError):
    """A bad arm description; the message names the file, the field and what is allowed."""


@dataclass(frozen=True)
class Link:
    """One planar revolute link."""

    mass: float  # [kg]
    length: float  # [m]
    com: float  # [m] distance of the centre of mass from the link's joint, along the link
    inertia: float  # [kg m^2] about the centre of mass, perpendicular to the plane
    effort: float | None = None  # [N m] torque limit of the link's joint; None: unlimited
    armature: float = 0.0  # [kg m^2] reflected rotor inertia of the link's joint, added to M's diagonal


@dataclass(frozen=True)
class Gravity:
    magnitude: float  # [m/s^2]
    reference: str  # direction of angle zero: one of REFERENCE_DIRECTIONS


@dataclass(frozen=True)
class Controller:
    kp: np.ndarray  # (n, n) SPD [1/s^2]
    kv: np.ndarray  # (n, n) SPD [1/s]
    q: np.ndarray  # (2n, 2n) SPD, Lyapunov weight
    w: np.ndarray  # (2n, 2n) performance weight on x = [e; ė]
    r: float  # > 0, weight of u in z = [W x; sqrt(r) u]; r = 1 is the paper's eq. (8)
    r_given: bool  # whether the file set r (otherwise the default 1)


@dataclass(frozen=True)
class ArmConfig:
    name: str
    angles: str
    gravity: Gravity
    links: tuple[Link, ...]  # planar arms; empty for URDF arms
    controller: Controller
    hinf: HinfSettings
    source: str  # path the config was read from, for messages
    raw: dict[str, Any]  # the parsed TOML document, hashed into the IR (with the URDF's bytes)
    chain: urdf.Chain | None = None  # URDF arms: the serial chain
    gravity_vector: tuple[float, float, float] = DEFAULT_GRAVITY  # URDF arms [m/s^2], base frame
    urdf_armature: tuple[float, ...] = ()  # URDF arms: per moving joint [kg m^2 or kg]

    @property
    def n(self) -> int:
        return len(self.chain.joints) if self.chain is not None else len(self.links)

    @property
    def model(self) -> str:
        """ "planar" (a TOML chain of links) or "spatial" (a URDF chain)."""
        return "spatial" if self.chain is not None else "planar"

    @property
    def efforts(self) -> list[float | None]:
        """Each joint's torque (or force) limit; None: unlimited."""
        if self.chain is not None:
            return [j.effort for j in self.chain.joints]
        return [lk.effort for lk in self.links]

    @property
    def armature(self) -> list[float]:
        """Each joint's reflected rotor inertia, added to M's diagonal [kg m^2, or kg for a prismatic joint]."""
        if self.chain is not None:
            return list(self.urdf_armature) if self.urdf_armature else [0.0] * self.n
        return [lk.armature for lk in self.links]

    @property
    def limits(self) -> list[tuple[float, float] | None]:
        """Each joint's position range; None: unlimited (a planar arm's joints are)."""
        if self.chain is not None:
            return [None if j.lower is None or j.upper is None else (j.lower, j.upper) for j in self.chain.joints]
        return [None] * self.n


class _Ctx:
    """Carries the file name so every error names it."""

    def __init__(self, source: str):
        self.source = source

    def fail(self, field: str, message: str) -> ConfigError:
        return ConfigError(f"{self.source}: {field}: {message}")

    def check_keys(self, table: Any, field: str, allowed: set[str], required: set[str]) -> dict[str, Any]:
        if not isinstance(table, dict):
            raise self.fail(field, f"must be a table, got {_type_name(table)}")
        unknown = sorted(set(table) - allowed)
        if unknown:
            where = f"{field}.{unknown[0]}" if field else unknown[0]
            raise self.fail(where, f"unknown key; allowed keys are {', '.join(sorted(allowed))}")
        missing = sorted(required - set(table))
        if missing:
            where = f"{field}.{missing[0]}" if field else missing[0]
            raise self.fail(where, "missing required key")
        return table

    def number(self, value: Any, field: str, unit: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(field, f"must be a number {unit}, got {_type_name(value)}")
        try:
            x = float(value)
        except OverflowError:
            raise self.fail(
                field, f"must be a finite number {unit}, got an integer of {len(str(value))} digits"
            ) from None
        if not math.isfinite(x):
            raise self.fail(field, f"must be finite {unit}, got {x}")
        return x

    def positive(self, value: Any, field: str, unit: str) -> float:
        x = self.number(value, field, unit)
        if x <= 0.0:
            raise self.fail(field, f"must be > 0 {unit}, got {x!r}")
        return x

    def ranged(self, value: Any, field: str, key: str) -> float:
        """A number within the working range of `key` (bounds.BOUNDS)."""
        x = self.number(value, field, bounds.BOUNDS[key].unit)
        bad = bounds.problem(x, key)
        if bad is not None:
            raise self.fail(field, bad)
        return x

    def eigen_ranged(self, m: np.ndarray, field: str, key: str) -> None:
        """The eigenvalues of the symmetric matrix `m` within the working range of `key`."""
        lam = np.linalg.eigvalsh(0.5 * (m + m.T))
        for x in (float(lam.min()), float(lam.max())):
            bad = bounds.problem(x, key)
            if bad is not None:
                rng = bounds.BOUNDS[key]
                raise self.fail(field, f"eigenvalues must be {rng.describe()}, got {x:.6g}")

    def nonnegative(self, value: Any, field: str, unit: str) -> float:
        x = self.number(value, field, unit)
        if x < 0.0:
            raise self.fail(field, f"must be >= 0 {unit}, got {x!r}")
        return x

    def integer(self, value: Any, field: str, lo: int) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(field, f"must be an integer >= {lo}, got {_type_name(value)}")
        if value < lo:
            raise self.fail(field, f"must be an integer >= {lo}, got {value}")
        return int(value)

    def choice(self, value: Any, field: str, allowed: tuple[str, ...]) -> str:
        if not isinstance(value, str) or value not in allowed:
            shown = repr(value) if isinstance(value, str) else _type_name(value)
            raise self.fail(field, f"must be one of {', '.join(map(repr, allowed))}, got {shown}")
        return value

    def matrix(self, value: Any, field: str, dim: int, unit: str) -> np.ndarray:
        """A scalar (times I), a list of `dim` numbers (a diagonal) or a dim x dim list of rows."""
        shape_help = f"a number, a list of {dim} numbers (diagonal) or {dim} rows of {dim} numbers"
        if isinstance(value, list):
            if all(not isinstance(v, list) for v in value):
                if len(value) != dim:
                    raise self.fail(field, f"must be {shape_help}; got a list of {len(value)}")
                return np.diag([self.number(v, f"{field}[{i}]", unit) for i, v in enumerate(value)])
            if len(value) != dim or not all(isinstance(row, list) and len(row) == dim for row in value):
                raise self.fail(field, f"must be {shape_help}")
            return np.array(
                [[self.number(v, f"{field}[{i}][{j}]", unit) for j, v in enumerate(row)] for i, row in enumerate(value)]
            )
        return self.number(value, field, unit) * np.eye(dim)

    def spd(self, value: Any, field: str, dim: int, unit: str) -> np.ndarray:
        m = self.matrix(value, field, dim, unit)
        check_spd(m, lambda msg: self.fail(field, msg))
        return m


def check_spd(m: np.ndarray, fail: Callable[[str], ConfigError]) -> None:
    """Raise fail(message) unless m is symmetric positive definite."""
    scale = max(1.0, float(np.max(np.abs(m))))
    if np.max(np.abs(m - m.T)) > 1e-12 * scale:
        raise fail("must be symmetric positive definite; it is not symmetric")
    lam = float(np.linalg.eigvalsh(m).min())
    if lam <= 0.0:
        raise fail(f"must be symmetric positive definite; smallest eigenvalue is {lam:.6g}")


def _type_name(value: Any) -> str:
    return {bool: "a boolean", str: "a string", list: "a list", dict: "a table"}.get(type(value), type(value).__name__)


def _with_line(message: str, text: str) -> str:
    """tomllib's message with the offending line quoted, so that e.g. a duplicated key is named."""
    m = re.search(r"at line (\d+), column \d+", message)
    lines = text.splitlines()
    if m is None or not 1 <= int(m.group(1)) <= len(lines):
        return message
    return f"{message}: `{lines[int(m.group(1)) - 1].strip()}`"


def load(path: str | Path) -> ArmConfig:
    """Read and validate an arm file. Raises ConfigError with a one-line message."""
    path = Path(path)
    source = str(path)
    if path.suffix != ".toml":
        raise ConfigError(f"{source}: arm files are named <name>.toml, where <name> is the arm's name")
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise ConfigError(f"{source}: cannot read file: {err.strerror}") from None
    except UnicodeDecodeError as err:
        raise ConfigError(f"{source}: not valid UTF-8 at byte offset {err.start}") from None
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise ConfigError(f"{source}: not valid TOML: {_with_line(str(err), text)}") from None
    return parse(doc, source)


def parse(doc: dict[str, Any], source: str) -> ArmConfig:
    """Validate a parsed TOML document: a planar arm (`links`) or a URDF arm (`urdf`)."""
    ctx = _Ctx(source)
    if isinstance(doc, dict) and "urdf" in doc:
        return _parse_urdf_arm(ctx, doc)
    ctx.check_keys(doc, "", TOP_KEYS, {"name", "angles", "gravity", "links", "controller"})
    name = _name(ctx, doc)
    angles = ctx.choice(doc["angles"], "angles", ANGLE_CONVENTIONS)

    gdoc = ctx.check_keys(doc["gravity"], "gravity", GRAVITY_KEYS, GRAVITY_KEYS)
    gravity = Gravity(
        magnitude=ctx.ranged(gdoc["magnitude"], "gravity.magnitude", "gravity"),
        reference=ctx.choice(gdoc["reference"], "gravity.reference", REFERENCE_DIRECTIONS),
    )

    links_doc = doc["links"]
    if not isinstance(links_doc, list):
        raise ctx.fail("links", f"must be an array of tables ([[links]]), got {_type_name(links_doc)}")
    if len(links_doc) == 0:
        raise ctx.fail("links", "must list at least one link (n >= 1), got none")
    if len(links_doc) > MAX_LINKS:
        raise ctx.fail("links", f"at most {MAX_LINKS} links are supported, got {len(links_doc)}")
    links = []
    for i, ldoc in enumerate(links_doc):
        f = f"links[{i}]"
        ctx.check_keys(ldoc, f, LINK_KEYS, {"mass", "length"})
        length = ctx.ranged(ldoc["length"], f"{f}.length", "length")
        com = ctx.ranged(ldoc.get("com", length), f"{f}.com", "com")
        links.append(
            Link(
                mass=ctx.ranged(ldoc["mass"], f"{f}.mass", "mass"),
                length=length,
                com=com,
                inertia=ctx.ranged(ldoc.get("inertia", 0.0), f"{f}.inertia", "inertia"),
                effort=ctx.ranged(ldoc["effort"], f"{f}.effort", "effort") if "effort" in ldoc else None,
                armature=ctx.ranged(ldoc.get("armature", 0.0), f"{f}.armature", "armature"),
            )
        )
    n = len(links)
    controller = _controller(ctx, doc, n)
    return ArmConfig(
        name=name,
        angles=angles,
        gravity=gravity,
        links=tuple(links),
        controller=controller,
        hinf=_hinf(ctx, doc.get("hinf", {}), controller.r_given, n),
        source=source,
        raw=doc,
    )


def _name(ctx: _Ctx, doc: dict[str, Any]) -> str:
    name = doc["name"]
    source = ctx.source
    if not isinstance(name, str) or not NAME_PATTERN.match(name):
        pattern = facts.IDENTIFIER
        raise ctx.fail("name", f"must be a lower-case identifier matching {pattern} (it names the Rust module)")
    if name in RUST_KEYWORDS:
        raise ctx.fail("name", f"{name!r} is a Rust keyword; the name becomes a Rust module")
    if name in RESERVED_MODULES:
        reserved = ", ".join(sorted(RESERVED_MODULES))
        raise ctx.fail("name", f"{name!r} is reserved by the generated crate ({reserved}); choose another name")
    if type_name(name) in RESERVED_TYPES:
        reserved = ", ".join(sorted(RESERVED_TYPES))
        raise ctx.fail(
            "name", f"{name!r} becomes the type {type_name(name)}, which the generated crate uses ({reserved})"
        )
    if Path(source).suffix == ".toml" and Path(source).stem != name:
        raise ctx.fail("name", f"must equal the file name stem {Path(source).stem!r}, got {name!r}")
    return name


def _controller(ctx: _Ctx, doc: dict[str, Any], n: int) -> Controller:
    cdoc = ctx.check_keys(doc["controller"], "controller", CONTROLLER_KEYS, {"kp", "kv", "q"})
    kp = ctx.spd(cdoc["kp"], "controller.kp", n, "[1/s^2]")
    kv = ctx.spd(cdoc["kv"], "controller.kv", n, "[1/s]")
    q = ctx.spd(cdoc["q"], "controller.q", 2 * n, "[-]")
    for m, key in ((kp, "kp"), (kv, "kv"), (q, "q")):
        ctx.eigen_ranged(m, f"controller.{key}", key)
    _check_error_modes(ctx, kp, kv)
    w = ctx.matrix(cdoc.get("w", 1.0), "controller.w", 2 * n, "[-]")
    worst = float(np.max(np.abs(w)))
    if bounds.problem(worst, "w") is not None:
        raise ctx.fail("controller.w", f"entries must be {bounds.BOUNDS['w'].describe()} in magnitude, got {worst:.6g}")
    r = ctx.ranged(cdoc.get("r", 1.0), "controller.r", "r")
    qw = q - w.T @ w
    lam = float(np.linalg.eigvalsh(0.5 * (qw + qw.T)).min())
    if lam <= 0.0:
        raise ctx.fail(
            "controller.q, controller.w",
            f"Q - W^T W must be positive definite for the H-infinity certificate; smallest eigenvalue is {lam:.6g}",
        )
    return Controller(kp=kp, kv=kv, q=q, w=w, r=r, r_given="r" in cdoc)


# The error dynamics' slowest decay rate over their fastest mode: below this the Lyapunov
# equation for P has eigenvalue pairs λᵢ + λⱼ that cancel to working precision.
MIN_MODE_SPREAD = 1e-10


def _check_error_modes(ctx: _Ctx, kp: np.ndarray, kv: np.ndarray) -> None:
    """K_p and K_v each in range can still give error dynamics ë = −K_p e − K_v ė whose modes are
    too far apart (far under- or overdamped) for P to be solved in double precision."""
    n = kp.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-kp, -kv]])
    lam = np.linalg.eigvals(a)
    slowest, fastest = float(np.min(-lam.real)), float(np.max(np.abs(lam)))
    if slowest >= MIN_MODE_SPREAD * fastest:
        return
    raise ctx.fail(
        "controller.kp, controller.kv",
        f"the error dynamics ë = −K_p e − K_v ė decay as slowly as {max(slowest, 0.0) + 0.0:.3g} 1/s beside a mode of "
        f"{fastest:.3g} 1/s (ratio below {MIN_MODE_SPREAD:g}), too far apart to solve for P in double precision; "
        "bring K_v nearer 2 √K_p (critical damping)",
    )


def _parse_urdf_arm(ctx: _Ctx, doc: dict[str, Any]) -> ArmConfig:
    """An arm whose kinematics and inertias come from a URDF: `urdf` (relative to the arm file),
    optional `base_link`, `tip_link`, `locked_joints` and `gravity` (a 3-vector, default URDF's −9.81 z)."""
    ctx.check_keys(doc, "", URDF_TOP_KEYS, {"name", "urdf", "controller"})
    name = _name(ctx, doc)
    path_text = doc["urdf"]
    if not isinstance(path_text, str) or not path_text:
        raise ctx.fail("urdf", f"must be a path to a URDF file, relative to the arm file, got {_type_name(path_text)}")
    path = Path(ctx.source).parent / path_text
    links: dict[str, str | None] = {}
    for key in ("base_link", "tip_link"):
        value = doc.get(key)
        if value is not None and (not isinstance(value, str) or not value):
            raise ctx.fail(key, f"must be the name of a URDF link, got {_type_name(value)}")
        links[key] = value
    ldoc = doc.get("locked_joints", {})
    if not isinstance(ldoc, dict):
        raise ctx.fail("locked_joints", f"must be a table of joint = value [rad or m], got {_type_name(ldoc)}")
    locked = {k: ctx.number(v, f"locked_joints.{k}", "[rad or m]") for k, v in ldoc.items()}
    lock_off_chain = doc.get("lock_off_chain", False)
    if not isinstance(lock_off_chain, bool):
        raise ctx.fail("lock_off_chain", f"must be true or false, got {_type_name(lock_off_chain)}")
    gravity_vector = DEFAULT_GRAVITY
    if "gravity" in doc:
        g = doc["gravity"]
        if not isinstance(g, list) or len(g) != 3:
            raise ctx.fail("gravity", "must be a list of 3 numbers [m/s^2], the gravity vector in the base frame")
        gravity_vector = (
            ctx.number(g[0], "gravity[0]", "[m/s^2]"),
            ctx.number(g[1], "gravity[1]", "[m/s^2]"),
            ctx.number(g[2], "gravity[2]", "[m/s^2]"),
        )
        norm = math.sqrt(sum(x * x for x in gravity_vector))
        if bounds.problem(norm, "gravity") is not None:
            raise ctx.fail("gravity", f"its magnitude must be {bounds.BOUNDS['gravity'].describe()}, got {norm:.6g}")
    try:
        chain = urdf.load(path, str(path), links["base_link"], links["tip_link"], locked, lock_off_chain)
    except urdf.UrdfError as err:
        raise ConfigError(f"{ctx.source}: urdf: {err}") from None
    n = len(chain.joints)
    if n > MAX_LINKS:
        raise ctx.fail("urdf", f"the chain has {n} moving joints; at most {MAX_LINKS} are supported")
    armature = _per_joint(ctx, "armature", doc.get("armature"), chain, "[kg m^2]", ctx.nonnegative)
    if "effort" in doc:  # the arm's drives, replacing the URDF's effort limits
        efforts = _per_joint(ctx, "effort", doc["effort"], chain, "[N m]", ctx.positive)
        given = doc["effort"] if isinstance(doc["effort"], dict) else {j.name: 0 for j in chain.joints}
        chain = dataclasses.replace(
            chain,
            joints=tuple(
                dataclasses.replace(j, effort=e) if j.name in given else j
                for j, e in zip(chain.joints, efforts, strict=True)
            ),
        )
    controller = _controller(ctx, doc, n)
    # The URDF is an input: its bytes are hashed into the IR with the arm file.
    raw = {**doc, "urdf_sha256": chain.sha256}
    magnitude = math.sqrt(sum(x * x for x in gravity_vector))
    return ArmConfig(
        name=name,
        angles="relative",
        gravity=Gravity(magnitude=magnitude, reference="up"),
        links=(),
        controller=controller,
        hinf=_hinf(ctx, doc.get("hinf", {}), controller.r_given, n),
        source=ctx.source,
        raw=raw,
        chain=chain,
        gravity_vector=gravity_vector,
        urdf_armature=armature,
    )


def _per_joint(
    ctx: _Ctx, key: str, value: Any, chain: urdf.Chain, unit: str, check: Callable[[Any, str, str], float]
) -> tuple[float, ...]:
    """A per-joint value of a URDF arm (`armature`, `effort`): a table of moving joint = value
    (joints it does not name get 0), or a list of one value per moving joint of the chain."""
    names = [j.name for j in chain.joints]
    if value is None:
        return ()
    if isinstance(value, list):
        if len(value) != len(names):
            raise ctx.fail(
                key,
                f"must list {len(names)} values, one per moving joint of the chain ({', '.join(names)}), "
                f"got {len(value)}",
            )
        return tuple(check(v, f"{key}[{i}]", unit) for i, v in enumerate(value))
    if not isinstance(value, dict):
        raise ctx.fail(
            key, f"must be a table of joint = value {unit} or a list of {len(names)} values, got {_type_name(value)}"
        )
    for k in value:
        if k not in names:
            raise ctx.fail(f"{key}.{k}", f"not a moving joint of the chain; its joints are {', '.join(names)}")
    return tuple(check(value[k], f"{key}.{k}", unit) if k in value else 0.0 for k in names)


def _hinf(ctx: _Ctx, hdoc: Any, r_given: bool, n: int) -> HinfSettings:
    """The optional [hinf] table: how β* is computed and which inverse design mode runs."""
    ctx.check_keys(hdoc, "hinf", HINF_KEYS, set())
    mode = ctx.choice(hdoc.get("mode", "fixed_r"), "hinf.mode", HINF_MODES)
    kw: dict[str, Any] = {"mode": mode}
    if mode == "target_gamma":
        if "target_gamma" not in hdoc:
            raise ctx.fail("hinf.target_gamma", "missing required key (mode = 'target_gamma')")
        if r_given:
            raise ctx.fail("controller.r", "must not be set when hinf.mode = 'target_gamma': r is designed")
        kw["target_gamma"] = ctx.ranged(hdoc["target_gamma"], "hinf.target_gamma", "gamma")
        kw["r_min"] = ctx.ranged(hdoc.get("r_min", 1e-12), "hinf.r_min", "r")
    elif "target_gamma" in hdoc or "r_min" in hdoc:
        key = "target_gamma" if "target_gamma" in hdoc else "r_min"
        raise ctx.fail(f"hinf.{key}", "only allowed with mode = 'target_gamma'")
    if mode == "optimal_q_scale":
        for key in ("q_scale_min", "q_scale_max"):
            if key not in hdoc:
                raise ctx.fail(f"hinf.{key}", "missing required key (mode = 'optimal_q_scale')")
        lo = ctx.ranged(hdoc["q_scale_min"], "hinf.q_scale_min", "q_scale")
        hi = ctx.ranged(hdoc["q_scale_max"], "hinf.q_scale_max", "q_scale")
        if hi < lo:
            raise ctx.fail("hinf.q_scale_max", f"must be >= hinf.q_scale_min = {lo!r}, got {hi!r}")
        kw["q_scale_min"], kw["q_scale_max"] = lo, hi
    elif "q_scale_min" in hdoc or "q_scale_max" in hdoc:
        key = "q_scale_min" if "q_scale_min" in hdoc else "q_scale_max"
        raise ctx.fail(f"hinf.{key}", "only allowed with mode = 'optimal_q_scale'")
    if "grid" in hdoc:
        if n > 3:
            raise ctx.fail("hinf.grid", f"only used for n <= 3 (this arm has n = {n}); set hinf.starts instead")
        kw["grid"] = ctx.integer(hdoc["grid"], "hinf.grid", 16)
        top = round(MAX_GRID_POINTS ** (1 / max(n - 1, 1)))
        if kw["grid"] > top:
            raise ctx.fail(
                "hinf.grid",
                f"at most {top} for n = {n} ({MAX_GRID_POINTS} configurations), got {kw['grid']}",
            )
    if "starts" in hdoc:
        kw["starts"] = ctx.integer(hdoc["starts"], "hinf.starts", 1)
        if kw["starts"] > MAX_STARTS:
            raise ctx.fail("hinf.starts", f"at most {MAX_STARTS}, got {kw['starts']}")
    if "seed" in hdoc:
        kw["seed"] = ctx.integer(hdoc["seed"], "hinf.seed", 0)
    if "control_period" in hdoc:
        kw["control_period"] = ctx.ranged(hdoc["control_period"], "hinf.control_period", "period")
    return HinfSettings(**kw)
