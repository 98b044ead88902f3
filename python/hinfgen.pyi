"""hinfgen from Python: the generated arms' dynamics and controllers on NumPy arrays, one
closed-loop run of the simulator, and a study into its report folder.

Arrays: every argument has a core shape, a scalar ``()``, a vector ``(n,)``, a matrix
``(n, n)`` or a parameter block ``(n, k)``, optionally after leading batch dimensions; the
arguments that have batch dimensions must all have the same ones, and one without them is
used for every state. float64 is used as it is; int, uint and float32/float16 arrays and
lists are converted (exactly); bool, complex and other dtypes raise TypeError. Non-finite
values (NaN, inf) raise ValueError naming the argument and the index. Matrices are row-major
NumPy arrays. The laws take the controller design as keywords ``kp, kv, p21, p22`` ((n, n))
and ``r`` (in [1e-12, 1e12]), each defaulting to the arm's designed value (``arm.design()``).
The ``*_param`` twins take ``params``, a dict of some of ``arm.param_names`` to arrays of
shape (n,) or (n, k) (batched or not), the rest nominal (``arm.nominal()``). Every function
takes ``out=``, a writeable C-contiguous float64 array of the result's shape to write into
(and return) instead of a new array. Batched calls run in Rust with the GIL released; a batch of
4096 states or more is split over every core (rayon's pool, whose size ``RAYON_NUM_THREADS``
sets), or over ``threads=k`` threads (``threads=1``: the calling thread only). The result is the
same bit for bit whatever the number of threads.
"""

from collections.abc import Callable, Mapping, Sequence
from os import PathLike
from typing import Any

import numpy as np
import numpy.typing as npt

_Array = npt.ArrayLike
_Result = Any  # a float for one state of a scalar function, else an ndarray of float64
_Params = Mapping[str, _Array] | None
_Out = npt.NDArray[np.float64] | None

class Function:
    """A generated function of an arm, bound to it: ``arm.mass_matrix``."""

    @property
    def name(self) -> str: ...
    @property
    def inputs(self) -> list[str]: ...
    @property
    def outputs(self) -> list[str]: ...
    def __call__(self, *args: Any, **kwargs: Any) -> _Result: ...

class Arm:
    """A generated arm: ``hinfgen.arm("panda")``."""

    @property
    def name(self) -> str: ...
    @property
    def n(self) -> int: ...
    @property
    def joints(self) -> list[str]: ...
    @property
    def functions(self) -> list[str]: ...
    @property
    def param_names(self) -> list[str]: ...
    @property
    def constants(self) -> dict[str, Any]: ...
    def nominal(self) -> dict[str, npt.NDArray[np.float64]]: ...
    def design(self) -> dict[str, Any]: ...
    def mass_matrix(self, q: _Array, *, out: _Out = None, threads: int | None = None) -> _Result: ...
    def coriolis_matrix(self, q: _Array, qd: _Array, *, out: _Out = None, threads: int | None = None) -> _Result: ...
    def coriolis_vector(self, q: _Array, qd: _Array, *, out: _Out = None, threads: int | None = None) -> _Result: ...
    def gravity(self, q: _Array, *, out: _Out = None, threads: int | None = None) -> _Result: ...
    def inverse_dynamics(
        self, q: _Array, qd: _Array, qdd: _Array, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def forward_dynamics(
        self, q: _Array, qd: _Array, tau: _Array, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def kinetic_energy(self, q: _Array, qd: _Array, *, out: _Out = None, threads: int | None = None) -> _Result: ...
    def potential_energy(self, q: _Array, *, out: _Out = None, threads: int | None = None) -> _Result: ...
    def computed_torque(
        self,
        q: _Array,
        qd: _Array,
        q_ref: _Array,
        qd_ref: _Array,
        qdd_ref: _Array,
        *,
        kp: _Array | None = None,
        kv: _Array | None = None,
        p21: _Array | None = None,
        p22: _Array | None = None,
        r: _Array | None = None,
        out: _Out = None,
        threads: int | None = None,
    ) -> _Result: ...
    def hinf_auxiliary(
        self,
        q: _Array,
        e: _Array,
        ed: _Array,
        *,
        kp: _Array | None = None,
        kv: _Array | None = None,
        p21: _Array | None = None,
        p22: _Array | None = None,
        r: _Array | None = None,
        out: _Out = None,
        threads: int | None = None,
    ) -> _Result: ...
    def hinf_torque(
        self,
        q: _Array,
        qd: _Array,
        q_ref: _Array,
        qd_ref: _Array,
        qdd_ref: _Array,
        *,
        kp: _Array | None = None,
        kv: _Array | None = None,
        p21: _Array | None = None,
        p22: _Array | None = None,
        r: _Array | None = None,
        out: _Out = None,
        threads: int | None = None,
    ) -> _Result: ...
    def mass_matrix_param(
        self, q: _Array, params: _Params = None, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def coriolis_matrix_param(
        self, q: _Array, qd: _Array, params: _Params = None, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def coriolis_vector_param(
        self, q: _Array, qd: _Array, params: _Params = None, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def gravity_param(
        self, q: _Array, params: _Params = None, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def inverse_dynamics_param(
        self,
        q: _Array,
        qd: _Array,
        qdd: _Array,
        params: _Params = None,
        *,
        out: _Out = None,
        threads: int | None = None,
    ) -> _Result: ...
    def forward_dynamics_param(
        self,
        q: _Array,
        qd: _Array,
        tau: _Array,
        params: _Params = None,
        *,
        out: _Out = None,
        threads: int | None = None,
    ) -> _Result: ...
    def kinetic_energy_param(
        self, q: _Array, qd: _Array, params: _Params = None, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def potential_energy_param(
        self, q: _Array, params: _Params = None, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def closed_loop_computed_torque(
        self,
        q: _Array,
        qd: _Array,
        q_ref: _Array,
        qd_ref: _Array,
        qdd_ref: _Array,
        tau_ext: _Array,
        effort: _Array,
        params: _Params = None,
        *,
        kp: _Array | None = None,
        kv: _Array | None = None,
        p21: _Array | None = None,
        p22: _Array | None = None,
        r: _Array | None = None,
        out: _Out = None,
        threads: int | None = None,
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def closed_loop_hinf_torque(
        self,
        q: _Array,
        qd: _Array,
        q_ref: _Array,
        qd_ref: _Array,
        qdd_ref: _Array,
        tau_ext: _Array,
        effort: _Array,
        params: _Params = None,
        *,
        kp: _Array | None = None,
        kv: _Array | None = None,
        p21: _Array | None = None,
        p22: _Array | None = None,
        r: _Array | None = None,
        out: _Out = None,
        threads: int | None = None,
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def inverse_dynamics_dq(
        self, q: _Array, qd: _Array, qdd: _Array, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def inverse_dynamics_dqd(
        self, q: _Array, qd: _Array, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def forward_dynamics_dq(
        self, q: _Array, qd: _Array, tau: _Array, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def forward_dynamics_dqd(
        self, q: _Array, qd: _Array, tau: _Array, *, out: _Out = None, threads: int | None = None
    ) -> _Result: ...
    def mass_matrix_inverse(self, q: _Array, *, out: _Out = None, threads: int | None = None) -> _Result: ...
    def inverse_dynamics_derivatives(
        self, q: _Array, qd: _Array, qdd: _Array, *, out: _Out = None, threads: int | None = None
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def forward_dynamics_derivatives(
        self, q: _Array, qd: _Array, tau: _Array, *, out: _Out = None, threads: int | None = None
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def closed_loop_computed_torque_jacobian(
        self,
        q: _Array,
        qd: _Array,
        q_ref: _Array,
        qd_ref: _Array,
        qdd_ref: _Array,
        tau_ext: _Array,
        effort: _Array,
        params: _Params = None,
        *,
        kp: _Array | None = None,
        kv: _Array | None = None,
        p21: _Array | None = None,
        p22: _Array | None = None,
        r: _Array | None = None,
        out: _Out = None,
        threads: int | None = None,
    ) -> tuple[
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
    ]: ...
    def closed_loop_hinf_torque_jacobian(
        self,
        q: _Array,
        qd: _Array,
        q_ref: _Array,
        qd_ref: _Array,
        qdd_ref: _Array,
        tau_ext: _Array,
        effort: _Array,
        params: _Params = None,
        *,
        kp: _Array | None = None,
        kv: _Array | None = None,
        p21: _Array | None = None,
        p22: _Array | None = None,
        r: _Array | None = None,
        out: _Out = None,
        threads: int | None = None,
    ) -> tuple[
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
    ]: ...
    def __getattr__(self, name: str) -> Function: ...

def arm(name: str) -> Arm:
    """The compiled arm called ``name``; ValueError listing the arms otherwise."""

def arms() -> list[str]:
    """The compiled arms' names."""

def simulate(
    arm: str | Arm,
    law: str = "hinf",
    *,
    r: float | None = None,
    trajectory: str = "cubic",
    q0: Sequence[float] | _Array | None = None,
    qf: Sequence[float] | _Array | None = None,
    tf: float = 1.0,
    horizon: float = 2.0,
    step: float = 1e-4,
    integrator: str = "rk4",
    control_period: float | None = None,
    td: _Array | None = None,
    effort: _Array | None = None,
    initial_error: _Array | None = None,
    params: _Params = None,
) -> dict[str, Any]:
    """One closed-loop run of ``arm`` under ``law`` ("ctc" or "hinf", at weight ``r``, default
    the designed r) with the arm's compiled design, on a ``trajectory`` ("cubic" or "quintic")
    from ``q0`` to ``qf`` [rad] in ``tf`` [s] (default: inside the joint ranges, 0.5 rad apart,
    as ``hinfgen run``), for ``horizon`` [s] at ``step`` [s] with ``integrator`` ("rk4" or
    "dormand_prince"), sampled every ``control_period`` [s] (default continuous), a constant
    disturbance ``td`` [N m], torque limits ``effort`` (default the arm's), an initial error
    ``initial_error`` [rad], no friction and the plant ``params`` (default nominal).

    Returns ``t`` (S,) and ``q, qd, q_ref, e, ed, tau, u, w`` (S, n) as float64 arrays, and
    ``metrics``: ``max_e, max_ed, l2_e, rms_e, peak_tau, saturated, outside_range,
    over_velocity`` (n,) and ``z_l2, w_l2, attenuation, certified_gamma, steps``."""

def run_study(
    path: str | PathLike[str],
    out: str | PathLike[str] = "report",
    *,
    ir: str | PathLike[str] = "design/ir",
    battery: bool = True,
    uncertainty: bool = True,
    samples: int | None = None,
) -> list[str]:
    """``hinfgen study PATH --out OUT`` (with ``--ir``, ``--no-battery``, ``--no-uncertainty``,
    ``--samples``): the same report folder through the same library call. Returns the summary
    lines the CLI prints; a study's error is a ValueError with the CLI's message."""

def time_rust(arm: str | Arm, function: str, q: _Array, qd: _Array, tau: _Array, rounds: int = 5) -> list[float]:
    """The Rust ns per call of ``function`` ("mass_matrix" or "forward_dynamics") over the states
    of ``q``, ``qd``, ``tau`` ((S, n) each), called directly on fixed-size arrays in a Rust loop,
    once per round: the baseline ``make bench-python`` sets the batched calls beside."""

def sweep(
    study: str | PathLike[str],
    out: str | PathLike[str],
    *,
    address: str | None = None,
    shards: int | None = None,
    results: str | PathLike[str] | None = None,
    resume: bool = False,
    ir: str | PathLike[str] = "design/ir",
    samples: int | None = None,
    battery: bool = True,
    max_retries: int = 3,
    threads: int = 1,
    progress: Callable[[int, int, float, float], None] | None = ...,
) -> list[str]:
    """The study with its Monte Carlo sweep in ``shards`` Ray tasks of sample ranges (default
    min(samples, 64)), on the cluster whose head is at ``address`` (host:port; None: a local one
    started here), into the report folder ``out``: the report ``run_study(study, out)`` writes,
    byte for byte. Each finished shard is written to ``results`` (default: ``out`` + ".shards")
    before the merge; ``resume=True`` continues an interrupted sweep from them. A task whose
    worker dies is retried ``max_retries`` times; each runs on ``threads`` threads.
    ``progress(shards done, shards, plants/s, seconds left)`` follows each shard (default: a line
    on stderr). Needs Ray (the ``ray`` extra). Errors: ValueError, one line."""

def sweep_plan(
    path: str | PathLike[str], *, ir: str | PathLike[str] = "design/ir", samples: int | None = None
) -> dict[str, Any]:
    """The study's sweep: ``arm``, ``n``, ``samples``, ``runs`` ((controller, case) pairs) and
    ``model_hash``; a ValueError for a study without ``[uncertainty]``."""

def sweep_shard(
    path: str | PathLike[str],
    start: int,
    stop: int,
    *,
    ir: str | PathLike[str] = "design/ir",
    samples: int | None = None,
    threads: int = 1,
) -> dict[str, Any]:
    """Samples ``start..stop`` of the study's sweep, run in Rust on ``threads`` threads with the
    GIL released: ``start``, ``max_e`` and ``l2_e`` ((stop - start, runs, n) float64, NaN where a
    run failed), ``saturated`` ((stop - start, runs) bool) and ``failures`` ((sample, run,
    message) for each failed run)."""

def frozen_analysis(path: str | PathLike[str], *, ir: str | PathLike[str] = "design/ir") -> list[dict[str, Any]]:
    """The frozen-configuration linear analysis of study `path`, the data of its report's section
    "Linear analysis at frozen configurations": one dict per controller and plant (`controller`,
    `plant` ("nominal" or "plant"), `gamma`, `generated`, `dt`, `omega`, `points`); each point a
    dict of `t`, `q`, the plant's `a` and `b`, the feedback `k` (δτ = K δx), `w`, `ku`, `r`,
    `poles`, `weighted_error` and `performance` ((H∞ norm, ω)), `sigma` (σ_max of w → W x over
    `omega`), `margins` (per-joint arrays `alpha`, `gain_low`, `gain_high`, `phase_deg`, `omega`,
    `classical_phase_deg`, `crossover`) and, under `control_period`, `sampled` (`phi`, `gamma`,
    `poles`, `margins`). Errors are the CLI's one-line messages, as `ValueError`."""

def report_sweep(
    path: str | PathLike[str],
    out: str | PathLike[str],
    max_e: _Array,
    l2_e: _Array,
    saturated: _Array,
    failures: Sequence[tuple[int, int, str]],
    *,
    ir: str | PathLike[str] = "design/ir",
    battery: bool = True,
    samples: int | None = None,
) -> list[str]:
    """``run_study(path, out)`` with the sweep's outcomes given (every sample's, as the shards of
    ``sweep_shard`` give them, concatenated in sample order) instead of run here."""
