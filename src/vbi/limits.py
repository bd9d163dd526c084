"""Resources a case and a method will need, predicted and refused before any computation.

Two budgets, checked by :func:`check_case` (the model alone) and :func:`check_method` (one
method on the case; :func:`vbi.config.check_method` calls it for every method a case lists, the
CLI for ``--method``, :func:`vbi.methods.run_method` before it starts):

* **memory**: the arrays the method will hold at its peak, at most :func:`memory_budget`
  bytes: ``VBI_MEMORY_BUDGET`` if set (bytes, with an optional ``K``/``M``/``G``/``T`` suffix,
  powers of 1024, or a percentage of the physical memory such as ``"30%"``), else
  :data:`MEMORY_FRACTION` of the physical memory (``os.sysconf``; the cgroup limit when lower);
* **work**: the response values the method computes (samples x time points), at most
  :func:`max_evaluations` (``VBI_MAX_EVALUATIONS`` or :data:`MAX_EVALUATIONS` = 1e11). This is
  not a time budget, only a bound on the absurd: measured here (2 shared cores), the decoupled
  model computes 1.7e7 (basis varying per sample) to 1e8 (masses only) response values per
  second and the coupled one ~2e5, so 1e11 is hours (decoupled) to days (coupled).

A prediction is a list of :class:`Need` parts, each attributed to the case key that asks for
it (``samples.mc``, ``bridge.n_modes``, ``dt``, ``speed``, ``road.n_harmonics``,
``bridge.n_elements``, ``interval``, ``samples.hsm_outer`` ...); parts add up, and a refusal
names the key of the largest part, so ``samples.mc: 1e12`` is refused as work named
``samples.mc``, ``dt: 1e-7`` as memory named ``dt``. The figures are order-of-magnitude models
of the dominant arrays of :mod:`vbi.solvers` and :mod:`vbi.uq` (coefficients in the
functions below), checked against measured peaks in ``tests/test_limits.py``; they only need to
be right within a small factor, since they guard against sizes 10^3-10^6 too large.

Monte Carlo (``mcsm``, ``mcsm_interval``) streams its samples in chunks of :data:`BATCH`, so its
memory does not grow with ``samples.mc``, except with ``sampler: lhs``: a Latin hypercube is
one joint design of all ``n`` points and is drawn at once (allowed up to the memory budget).

Extending: a new method registers its estimator, ``ESTIMATORS[name] = fn(case, dims, shards)
-> list[Need]`` (or the :func:`register` decorator, which can also register the size of its
output); a method without an estimator is predicted as one batch of :data:`BATCH` model
evaluations. A new case key adds its parts in :func:`model_parts` or
:data:`MODEL_ESTIMATORS`.

Output places: :func:`predict_output_bytes` (the NetCDF a method writes) and
:func:`check_output_space` (against the free space where it goes).
"""

from __future__ import annotations

import math
import os
import re
import shutil
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path

from vbi.config import ConfigError, _join

__all__ = [
    "MEMORY_FRACTION", "MAX_EVALUATIONS", "BATCH", "NESTED_BATCH", "Need", "Dims",
    "ESTIMATORS", "OUTPUTS",
    "MODEL_ESTIMATORS", "register", "memory_budget", "max_evaluations", "physical_memory",
    "case_dims", "time_grid_size", "shortest_road_wavelength", "model_parts", "method_needs",
    "check_case", "check_method", "predict_output_bytes", "check_output_space", "free_bytes",
]

#: Default memory budget, as a fraction of the physical memory.
MEMORY_FRACTION = 0.5
#: Default bound on the response values (samples x time points) one method may compute.
MAX_EVALUATIONS = 1e11
#: Samples per model call of the sampling methods (vbi.uq's default ``batch_size``).
BATCH = 1000
#: Samples per model call of HSM's nested loop (vbi.uq.hybrid.hsm without superposition):
#: a coupled run's per-step overhead is shared by its batch (Chapter 5's coupled FE half car
#: here: 705 ms for 2 runs, 8.2 ms a run in batches of 1,000, 6.2 ms in batches of 4,000).
NESTED_BATCH = 4000
#: A crossing longer than this (s) blames ``speed`` rather than ``dt`` for a long time grid.
_SLOW_CROSSING = 3600.0
_F8 = 8.0  # bytes per float64


# ------------------------------------------------------------------------------------------
# budgets
# ------------------------------------------------------------------------------------------
def physical_memory() -> int:
    """Physical memory in bytes (``os.sysconf``), or the cgroup memory limit when lower."""
    try:
        total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        total = 8 * 2**30
    for path in ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"):
        try:
            text = Path(path).read_text().strip()
        except OSError:
            continue
        if text.isdigit() and 0 < int(text) < total:
            total = int(text)
    return int(total)


_SUFFIX = {"": 1, "k": 2**10, "m": 2**20, "g": 2**30, "t": 2**40}


def _parse_bytes(text: str) -> int:
    t = text.strip().lower().removesuffix("b").removesuffix("i")
    if t.endswith("%"):
        return int(float(t[:-1]) / 100.0 * physical_memory())
    m = re.fullmatch(r"([0-9.]+(?:e[0-9]+)?)\s*([kmgt]?)", t)
    if not m:
        raise ValueError(text)
    return int(float(m[1]) * _SUFFIX[m[2]])


def memory_budget() -> tuple[int, str]:
    """``(bytes, where it comes from)``; see the module docstring."""
    env = os.environ.get("VBI_MEMORY_BUDGET")
    if env:
        try:
            value = _parse_bytes(env)
        except ValueError:
            raise ConfigError("VBI_MEMORY_BUDGET", "must be bytes (e.g. 8G, 500M) or a "
                              f"percentage such as 30% (got {env!r})") from None
        if value <= 0:
            raise ConfigError("VBI_MEMORY_BUDGET", f"must be > 0 (got {env!r})")
        return value, f"VBI_MEMORY_BUDGET={env}"
    return int(MEMORY_FRACTION * physical_memory()), (
        f"{MEMORY_FRACTION:.0%} of the physical memory; VBI_MEMORY_BUDGET changes it")


def max_evaluations() -> float:
    """The work bound (response values per method run); see the module docstring."""
    env = os.environ.get("VBI_MAX_EVALUATIONS")
    if env:
        try:
            value = float(env)
        except ValueError:
            raise ConfigError("VBI_MAX_EVALUATIONS", f"must be a number (got {env!r})") from None
        if not value > 0:
            raise ConfigError("VBI_MAX_EVALUATIONS", f"must be > 0 (got {env!r})")
        return value
    return MAX_EVALUATIONS


def _b(n: float) -> str:
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n:.0f} B"


# ------------------------------------------------------------------------------------------
# sizes of a case
# ------------------------------------------------------------------------------------------
def time_grid_size(case: Mapping) -> tuple[int, float]:
    """``(number of time points, last time)`` of the case's grid, as the model makes it
    (:meth:`vbi.traffic.Traffic.time_grid`: from the first vehicle's start to the last axle
    leaving), without building it."""
    from vbi.config import _traffic

    tr = _traffic(case)
    n = math.ceil((tr.t_end - tr.t0) / float(case["dt"]) - 1e-9)
    return n + 1, tr.t0 + n * float(case["dt"])


def shortest_road_wavelength(road: Mapping, L: float) -> float:
    """Shortest wavelength (m) of a harmonic road (:mod:`vbi.road`)."""
    if not ("A_r" in road or "class" in road):  # a deterministic profile (bump, file ...)
        return math.inf
    n = int(road.get("n_harmonics", 200))
    if "class" in road:  # ISO 8608 series up to 2.83 cycles/m
        return 1.0 / 2.83
    return 2.0 * L / max(n, 1)  # Eq 2.2: w_k = k 2 pi / L_c, L_c = 2 L


@dataclass(frozen=True)
class Dims:
    """The sizes that set a case's cost."""

    nt: int  # time points
    t_end: float  # s
    crossing: float  # L / speed, s
    n_modes: int
    n_elements: int  # 0: analytic modes
    n_axles: int
    n_dof: int  # vehicle degrees of freedom
    n_harmonics: int  # 0: smooth road
    solver: str
    n_random: int
    n_interval: int
    basis_random: bool  # a random parameter moves the decoupled unit responses
    basis_interval: bool  # an interval parameter does
    n_interval_basis: int = 0  # how many interval parameters move the unit responses
    geometry_random: bool = False  # a random parameter moves the contact geometry (L, S)
    geometry_interval: bool = False
    force_superposition: bool = False  # coupled, one moving force: linear in it

    @property
    def random_varies(self) -> bool:
        """Sampling the random parameters changes what the solver shares across samples."""
        return self.basis_random if self.solver == "decoupled" else self.geometry_random

    @property
    def interval_varies(self) -> bool:
        return self.basis_interval if self.solver == "decoupled" else self.geometry_interval

    @property
    def rough(self) -> bool:
        return self.n_harmonics > 0

    @property
    def n_coef(self) -> int:
        """Load coefficients of the decoupled superposition (P, and k_t, c_t on a rough road)."""
        return self.n_axles * (3 if self.rough else 1)

    @property
    def time_key(self) -> str:
        return "speed" if self.crossing > _SLOW_CROSSING else "dt"

    @property
    def superposition(self) -> bool:
        """HSM / RIMM superposition applies (:func:`vbi.uq.hybrid._linear_split`)."""
        return ((self.solver == "decoupled" or self.force_superposition)
                and not self.basis_interval and self.n_random > 0)


def case_dims(case: Mapping) -> Dims:
    """The :class:`Dims` of a validated case (every vehicle of a traffic event counted; the
    time axis counts every response point, a conservative size for memory and work)."""
    from vbi.bridge import BRIDGE_PARAMETERS
    from vbi.config import _length, _traffic

    tr = _traffic(case)
    axles = [a for q in tr.participants for a in q.axles(tr.nominal)]
    nt, t_end = time_grid_size(case)
    points = (case.get("response") or {}).get("x")
    nt *= max(1, len(points) if isinstance(points, list) else 1)
    road = case.get("road")
    basis = set(BRIDGE_PARAMETERS) | set(tr.geometry)
    geometry = {"L"} | set(tr.geometry)
    rnd, itv = set(case.get("random") or {}), set(case.get("interval") or {})
    n_dof = sum(0 if q.contact == "single_point" else q.vehicle.n_dof for q in tr.participants)
    return Dims(
        nt=nt, t_end=t_end,
        crossing=_length(case) / max(q.speed for q in tr.participants),
        n_modes=int(case["bridge"].get("n_modes", 10)),
        n_elements=int(case["bridge"].get("n_elements") or 0), n_axles=len(axles),
        n_dof=n_dof, n_harmonics=int(road.get("n_harmonics", 200) or 0) if road else 0,
        solver=case.get("solver", "decoupled"),
        n_random=len(case.get("random") or {}), n_interval=len(case.get("interval") or {}),
        basis_random=bool(rnd & basis), basis_interval=bool(itv & basis),
        n_interval_basis=len(itv & basis),
        geometry_random=bool(rnd & geometry), geometry_interval=bool(itv & geometry),
        force_superposition=(len(axles) == 1 and not (road or {}).get("random")
                             and all(q.contact == "single_point" or q.vehicle.n_dof == 0
                                     for q in tr.participants)),
    )


# ------------------------------------------------------------------------------------------
# predictions
# ------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Need:
    """One additive part of a prediction: ``memory`` bytes held, ``evaluations`` response
    values computed, attributed to the case key ``key`` (relative: ``samples.mc``)."""

    key: str
    memory: float = 0.0
    evaluations: float = 0.0
    what: str = ""


def _size_key(d: Dims, other_ratio: float, other_key: str) -> str:
    """Blame the time grid or another size for a product ``nt x other``: whichever is further
    above its typical value (``nt / 10^4`` against ``other_ratio`` = other / its typical)."""
    return d.time_key if d.nt / 1e4 >= other_ratio else other_key


def model_parts(d: Dims, batch: float, *, varies: bool, complex_step: bool = False,
                sensitivities: int = 0, pairs: int = 0, histories: bool = False,
                batch_key: str | None = None, distinct: float | None = None) -> list[Need]:
    """Memory of one model call on ``batch`` samples (:meth:`vbi.model.Model.response`,
    ``jacobian``, ``hessian``): ``varies`` = the unit responses (decoupled) or the geometry
    (coupled) differ per sample; ``complex_step``: complex arithmetic (decoupled
    sensitivities); ``sensitivities``/``pairs``: DDM directions (coupled). The parts that grow
    with the batch are attributed to ``batch_key`` when the method's batch grows with a key
    (vertices: ``interval``; swarms: ``samples.pso_particles``), else to the time grid or the
    modes like the rest. ``distinct``: how many of the batch's samples have distinct unit
    responses (decoupled: each distinct row of basis parameters is computed once, its
    per-mode histories with it, and repeated into the batch; default all of them).

    Decoupled (:mod:`vbi.solvers.decoupled`): unit responses ``(nbb, n_c, nt)``, the forced
    modal terms (~6 ``(n_modes, nt)`` arrays), the blocked free-vibration sums (~2 bytes per
    sample, mode and time point when the frequencies vary; ~5 complex ``(nbb, n_modes, nt)``
    arrays for a complex step), the rough-road modal histories (4 ``(nbb, n_modes, nt)``) and
    the road's ``(nt, n_harmonics)`` evaluation (3 arrays). Coupled
    (:mod:`vbi.solvers.coupled`): ``(nt, batch)`` histories per DDM level (plus contact forces
    and vehicle DOFs when kept), the shared geometry (~6 ``(nt, n_axles, n_modes)``), the
    dense kernel's blocks of 128 nodes of ``(3N)^2`` matrices for batches of at most 8
    (``N = n_modes + n_dof``).
    """
    nt, nm, na = float(d.nt), float(d.n_modes), float(d.n_axles)
    c = 2.0 if complex_step else 1.0
    mkey = _size_key(d, nm / 10.0, "bridge.n_modes")
    parts = []
    if d.solver == "decoupled":
        nbb = batch if varies else 1.0  # unit responses returned, one row per sample
        # computed: each distinct row once (their per-mode histories), then repeated
        nbd = min(nbb, distinct) if distinct is not None else nbb
        per = (0.25 * nm if varies else 0.0) + (4.0 * nm if d.rough else 0.0) + (
            5.0 * nm if complex_step else 0.0)
        parts.append(Need(batch_key or d.time_key,
                          c * _F8 * nt * (nbb * d.n_coef + 2.0 * batch),
                          what="unit responses and response histories"))
        parts.append(Need(mkey, c * _F8 * nt * 6.0 * nm, what="modal time histories"))
        parts.append(Need(batch_key or mkey, c * _F8 * nt * nbd * per,
                          what="modal time histories of every sample"))
    else:
        levels = 1.0 + sensitivities + pairs + ((na + d.n_dof) if histories else 0.0)
        parts.append(Need(batch_key or d.time_key, _F8 * nt * batch * levels,
                          what="time histories (with their DDM sensitivities)"))
        shared = 0.0 if varies else 6.0 * _F8 * nt * na * nm
        dense = 0.0
        if batch <= 8 and not varies:
            N = nm + d.n_dof
            dense = 3.0 * 128.0 * batch * (3.0 * N) ** 2 * _F8 * (1.0 + sensitivities + pairs)
        parts.append(Need(mkey, shared + dense, what="contact geometry and Newmark matrices"))
    if d.rough:
        hkey = _size_key(d, d.n_harmonics / 200.0, "road.n_harmonics")
        parts.append(Need(hkey, 3.0 * _F8 * nt * d.n_harmonics,
                          what="road profile at every time point"))
    if d.n_elements:
        nd = 2.0 * (d.n_elements + 1)
        parts.append(Need("bridge.n_elements", 6.0 * _F8 * nd**2,
                          what="finite-element matrices and their eigenproblem"))
        parts.append(Need(mkey, 16.0 * _F8 * nt * na * nm, what="finite-element mode shapes"))
    return parts


def _evals(key: str, n: float, d: Dims, what: str) -> Need:
    return Need(key, evaluations=float(n) * d.nt, what=what)


def _base(case: Mapping, d: Dims) -> list[Need]:
    """The model alone: one deterministic response with its histories."""
    parts = model_parts(d, 1.0, varies=False, histories=True)
    parts.append(Need(d.time_key, _F8 * d.nt * (4.0 + d.n_axles), what="time grid and outputs"))
    return parts


#: model-level estimators (the case alone), each ``fn(case, dims) -> list[Need]``
MODEL_ESTIMATORS: list[Callable[[Mapping, Dims], list[Need]]] = [_base]
#: ``{method: fn(case, dims, shards) -> list[Need]}``
ESTIMATORS: dict[str, Callable[[Mapping, Dims, int], list[Need]]] = {}
#: ``{method: fn(case, dims) -> bytes of the output variables}``
OUTPUTS: dict[str, Callable[[Mapping, Dims], float]] = {}


def register(method: str, output: Callable[[Mapping, Dims], float] | None = None):
    """Decorator registering ``fn(case, dims, shards) -> list[Need]`` for ``method`` (and the
    size of its output variables, if given)."""
    def deco(fn):
        ESTIMATORS[method] = fn
        if output is not None:
            OUTPUTS[method] = output
        return fn
    return deco


def _samples(case: Mapping, key: str, default: int) -> int:
    return int((case.get("samples") or {}).get(key, default))


def _rows(n):
    return lambda case, d: _F8 * d.nt * n


@register("deterministic", output=lambda case, d: _F8 * d.nt * (2 + d.n_axles))
def _deterministic(case, d, shards):
    return _base(case, d)


def _sampler_parts(case, d: Dims, n: int, k: int) -> list[Need]:
    if case.get("sampler", "mc") == "lhs":
        return [Need("samples.mc", 8.0 * _F8 * n * k,
                     what="the Latin hypercube (drawn at once: sampler lhs does not stream)")]
    return [Need("samples.mc", 4.0 * _F8 * min(n, BATCH) * k, what="one chunk of samples")]


@register("mcsm", output=_rows(5))
def _mcsm(case, d, shards):
    n = _samples(case, "mc", 10_000)
    b = float(min(n, BATCH))
    parts = model_parts(d, b, varies=d.random_varies)
    parts.append(Need(d.time_key, _F8 * d.nt * (16.0 + 4.0 * b), what="streaming moments"))
    parts += _sampler_parts(case, d, n, d.n_random)
    parts.append(_evals("samples.mc", n, d, f"{n:.3g} samples"))
    return parts


@register("mcsm_interval", output=_rows(4))
def _mcsm_interval(case, d, shards):
    n = _samples(case, "mc", 10_000)
    b = float(min(n, BATCH))
    parts = model_parts(d, b, varies=d.interval_varies)
    parts.append(Need(d.time_key, _F8 * d.nt * (4.0 + 2.0 * b), what="running bounds"))
    parts.append(Need("samples.mc", 3.0 * _F8 * b * d.n_interval, what="one chunk of samples"))
    parts.append(_evals("samples.mc", n, d, f"{n:.3g} samples"))
    return parts


def _jacobian_parts(d: Dims, k: int, key: str, *, batch: float = 1.0, varies: bool,
                    second: bool = False, distinct: float | None = None) -> list[Need]:
    """Exact first (and second) derivatives in ``k`` parameters at ``batch`` points; the
    batch-proportional memory is attributed to ``key``; ``distinct`` as in
    :func:`model_parts` for the ``batch * k`` complex-step rows."""
    if d.solver == "decoupled":  # complex step: a batch of k; second order: 2k of them
        # complex step: every parameter is a complex array, so the basis is per row
        parts = model_parts(d, batch * k, varies=True, complex_step=True, batch_key=key,
                            distinct=distinct)
        out = batch * k * (k if second else 1)
        parts.append(Need(key, 3.0 * _F8 * d.nt * out, what="derivative histories"))
        runs = batch * k * (1 + (2 * k if second else 0))
    else:
        pairs = k * (k + 1) // 2 if second else 0
        parts = model_parts(d, batch, varies=varies, sensitivities=k, pairs=pairs,
                            batch_key=key)
        parts.append(Need(key, 2.0 * _F8 * d.nt * batch * (k + (k * k if second else 0)),
                          what="derivative histories"))
        runs = batch * (1 + k + pairs)
    parts.append(_evals(key, runs, d, "sensitivity runs"))
    return parts


@register("rvfmm", output=lambda case, d: _F8 * d.nt * (3 + d.n_random))
def _rvfmm(case, d, shards):
    return _jacobian_parts(d, d.n_random, "random", varies=d.random_varies)


@register("rvfmm2", output=lambda case, d: _F8 * d.nt * (3 + d.n_random))
def _rvfmm2(case, d, shards):
    return _jacobian_parts(d, d.n_random, "random", varies=d.random_varies, second=True)


@register("iam", output=_rows(4))
def _iam(case, d, shards):
    return _jacobian_parts(d, d.n_interval, "interval", varies=d.interval_varies)


@register("vertex", output=_rows(4))
def _vertex(case, d, shards):
    V = 2.0 ** d.n_interval
    # decoupled: the vertices share 2^(interval bridge parameters) unit responses; of the
    # complex-step rows of the monotonicity check, those along a mass share them too
    Vb = 2.0 ** d.n_interval_basis
    parts = model_parts(d, V, varies=d.interval_varies, batch_key="interval", distinct=Vb)
    parts += _jacobian_parts(d, d.n_interval, "interval", batch=V, varies=d.interval_varies,
                             distinct=Vb + V * d.n_interval_basis)
    parts.append(Need("interval", 2.0 * _F8 * d.nt * V, what=f"{V:.3g} vertex responses"))
    parts.append(_evals("interval", V, d, f"2^{d.n_interval} vertices"))
    return parts


def _lhnpso_times(case, d: Dims) -> int:
    if case.get("times"):
        return len(case["times"])
    return max(0, math.ceil(d.t_end - 1.0))  # len(np.arange(1.0, t_end, 1.0))


def _pso_key(case) -> str:
    npart, nit = _samples(case, "pso_particles", 50), _samples(case, "pso_iterations", 200)
    return "samples.pso_iterations" if nit / 200 >= npart / 50 else "samples.pso_particles"


def _lhnpso_output(case, d):
    ns, nit = _lhnpso_times(case, d), _samples(case, "pso_iterations", 200)
    return _F8 * ns * (3 + 2 * (nit + 1))


@register("lhnpso", output=_lhnpso_output)
def _lhnpso(case, d, shards):
    ns = max(_lhnpso_times(case, d), 1)
    npart, nit = _samples(case, "pso_particles", 50), _samples(case, "pso_iterations", 200)
    b = float(ns * npart)
    parts = model_parts(d, b, varies=d.interval_varies, batch_key="samples.pso_particles")
    parts.append(Need("samples.pso_particles", 4.0 * _F8 * d.nt * b, what="swarm responses"))
    parts.append(Need(_pso_key(case), 2.0 * _F8 * (nit + 1) * ns + 8.0 * _F8 * b * d.n_interval,
                      what="swarm states and histories"))
    parts.append(_evals(_pso_key(case), 2.0 * (nit + 1) * npart * (ns + 1), d,
                        f"{npart} particles x {nit + 1} iterations x {ns + 1} swarms x 2"))
    return parts


def _rimm(case, d, shards):
    kr, ki = d.n_random, d.n_interval
    if d.superposition:
        parts = _jacobian_parts(d, kr, "random", varies=True)
    else:
        parts = _jacobian_parts(d, kr + ki, "interval",
                                varies=d.random_varies or d.interval_varies, second=True)
    V = 2.0 ** ki
    parts.append(Need("interval", _F8 * d.nt * (2.0 * V * kr + 6.0 * kr * ki),
                      what=f"the variance at 2^{ki} vertices"))
    parts.append(_evals("interval", 3.0 ** ki, d, f"3^{ki} least-squares faces"))
    return parts


def _optimised(order):
    def fn(case, d, shards):
        V = 2.0 ** d.n_interval
        parts = model_parts(d, V, varies=d.interval_varies, batch_key="interval")
        parts += _jacobian_parts(d, d.n_random, "interval", batch=V, varies=True,
                                 second=order == 2)
        return parts
    return fn


for _m in ("rimm", "ripm"):
    register(_m, output=_rows(5))(_rimm)
register("rimm_opt", output=_rows(5))(_optimised(1))
register("ripm2", output=_rows(5))(_optimised(2))


@register("hsm", output=_rows(5))
def _hsm(case, d, shards):
    """As :func:`vbi.uq.hybrid.hsm` is today: superposition (O(n_outer + n_inner)) when it
    applies, else the nested loop (outer mean and std kept per outer sample)."""
    no, ni = _samples(case, "hsm_outer", 10_000), _samples(case, "hsm_inner", 10_000)
    no = max(no, 2 ** d.n_interval)  # the vertices come first
    no_sh = math.ceil(no / max(shards, 1))
    kr, ki, nc = d.n_random, d.n_interval, d.n_coef
    parts = [Need("samples.hsm_outer", 3.0 * _F8 * no * ki, what="outer (interval) samples"),
             Need("samples.hsm_inner", 2.0 * _F8 * ni * kr, what="inner (random) samples")]
    b = float(min(ni, BATCH))
    if d.superposition:
        parts += model_parts(d, b, varies=True)
        parts.append(Need(d.time_key, _F8 * d.nt * (3.0 * b * nc + nc * nc + 6.0 * b),
                          what="inner unit responses and their covariance"))
        parts.append(Need("samples.hsm_outer", _F8 * no_sh * nc, what="outer coefficients"))
        parts.append(_evals("samples.hsm_inner", ni * nc, d, f"{ni} inner samples"))
        parts.append(_evals("samples.hsm_outer", no_sh * nc * nc, d, f"{no_sh} outer samples"))
    else:
        bi = min(ni, NESTED_BATCH)  # samples per model call: inner draws x outer samples
        bn = float(bi * max(1, min(no_sh, NESTED_BATCH // bi)))
        parts += model_parts(d, bn, varies=d.random_varies or d.interval_varies)
        parts.append(Need(d.time_key, _F8 * d.nt * 6.0 * bn, what="inner moments"))
        parts.append(Need("samples.hsm_outer", 2.0 * _F8 * d.nt * min(no_sh, BATCH),
                          what="inner mean and std of a chunk of outer samples"))
        key = "samples.hsm_outer" if no_sh >= ni else "samples.hsm_inner"
        parts.append(_evals(key, float(no_sh) * ni, d,
                            f"{no_sh} outer x {ni} inner samples (nested)"))
    return parts


def _default(case, d, shards):
    """A method without an estimator: one batch of model evaluations."""
    return model_parts(d, float(BATCH), varies=True)


def method_needs(case: Mapping, method: str, shards: int = 1) -> list[Need]:
    """The parts of a method run on a validated case (model parts included)."""
    d = case_dims(case)
    base = [p for fn in MODEL_ESTIMATORS for p in fn(case, d)]
    return base + ESTIMATORS.get(method, _default)(case, d, shards)


def _value(case: Mapping, key: str):
    cur = case
    for part in key.split("."):
        if not isinstance(cur, Mapping) or part not in cur:
            return None
        cur = cur[part]
    if isinstance(cur, Mapping):
        return f"{len(cur)} parameters" if key in ("random", "interval") else None
    return cur


def _refuse(case, parts: list[Need], where: str, context: str) -> None:
    budget, source = memory_budget()
    total = sum(p.memory for p in parts)
    if total > budget:
        worst = max(parts, key=lambda p: p.memory)
        got = _value(case, worst.key)
        raise ConfigError(_join(where, worst.key),
                          f"{context}needs about {_b(total)} of memory (mostly "
                          f"{worst.what}: {_b(worst.memory)}), more than the memory budget "
                          f"{_b(budget)} ({source})" + (f" (got {got!r})" if got is not None
                                                        else ""))
    limit = max_evaluations()
    work = sum(p.evaluations for p in parts)
    if work > limit:
        worst = max(parts, key=lambda p: p.evaluations)
        got = _value(case, worst.key)
        raise ConfigError(_join(where, worst.key),
                          f"{context}computes about {work:.3g} response values (samples x "
                          f"time points; {worst.what}), more than the limit {limit:.3g} "
                          f"(hours to days of work; VBI_MAX_EVALUATIONS raises it)"
                          + (f" (got {got!r})" if got is not None else ""))


def check_case(case: Mapping, where: str = "case") -> None:
    """Refuse a case whose model alone exceeds the budgets (:class:`ConfigError` naming the
    key: ``dt``/``speed`` for the time grid, ``bridge.n_modes``, ``road.n_harmonics``,
    ``bridge.n_elements``)."""
    d = case_dims(case)
    _refuse(case, [p for fn in MODEL_ESTIMATORS for p in fn(case, d)], where,
            f"the model ({d.nt:.3g} time points, {d.n_modes} modes) ")


def check_method(case: Mapping, method: str, where: str = "case", shards: int = 1) -> None:
    """Refuse ``method`` on ``case`` if its prediction exceeds a budget (module docstring)."""
    _refuse(case, method_needs(case, method, shards), where, f"{method} ")


# ------------------------------------------------------------------------------------------
# output
# ------------------------------------------------------------------------------------------
_NETCDF_OVERHEAD = 64 * 1024  # header, attributes, HDF5 structure (measured ~30 kB)


def predict_output_bytes(case: Mapping, method: str) -> int:
    """Size (bytes) of the NetCDF file ``method`` writes for ``case`` (an upper estimate:
    variables uncompressed, plus the attributes and ``case_json``)."""
    d = case_dims(case)
    data = OUTPUTS.get(method, _rows(8))(case, d) + _F8 * d.nt  # + the time coordinate
    from vbi.config import canonical_json

    return int(data + 2 * len(canonical_json(case)) + _NETCDF_OVERHEAD)


def free_bytes(directory: str | os.PathLike) -> int:
    """Bytes available to this user in the file system holding ``directory``."""
    return int(shutil.disk_usage(directory).free)


def check_output_space(path: str | os.PathLike, nbytes: int, key: str = "-o") -> None:
    """Refuse an output of ``nbytes`` where the file system of ``path``'s first existing
    ancestor has less free space (with 5 % + 1 MB to spare)."""
    p = Path(os.path.abspath(path)).parent
    while not p.exists() and p != p.parent:
        p = p.parent
    free = free_bytes(p)
    if nbytes * 1.05 + 2**20 > free:
        raise ConfigError(key, f"the result needs about {_b(nbytes)}, only {_b(free)} free at "
                               f"{p}")
