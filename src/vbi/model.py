"""The model interface every uncertainty method uses ("a model is a function").

A :class:`Model` binds one case (vehicles, bridge, road, response quantity and points, solver)
and exposes

* ``response(theta)`` -> ``(batch, n_out)``: the quantity at its points, flattened point-major
  (``n_out = n_points * n_time``; one point: ``n_out = n_time``, the deflection at ``x`` by
  default, positive downward);
* ``jacobian(names, theta)`` -> ``(batch, k, n_out)`` exact first derivatives;
* ``hessian(names, theta)`` -> ``(batch, k, k, n_out)`` second derivatives;
* ``static_response(theta)`` -> ``(batch, n_out)``: the same quantity at the same points under
  the static axle loads at the same positions (the denominator of a dynamic amplification
  factor, see :meth:`Model.static_response`);

where ``theta`` maps parameter names (thesis symbols: ``m_s``, ``rho``, ``E`` ...; ``<id>.<name>``
for the vehicles of a traffic event) to scalars or ``(batch,)`` arrays; parameters not given
take their nominal value. On a road with ``random: true`` the integer ``road_seed`` (``(batch,)``
int64) selects each sample's profile (:func:`vbi.road.road_batch`); it is no sensitivity
parameter. Methods in :mod:`vbi.uq` see nothing else. Output description: ``time``,
``points``, ``output_shape`` (``(n_time,)`` or ``(n_points, n_time)``), ``output_dims``,
``quantity``, ``units``, ``long_name`` (:mod:`vbi.responses`).

Sensitivities
-------------
decoupled solver: complex step on the closed form (exact to round-off); second derivatives by
central differences of complex-step gradients (truncation ~1e-8 relative).
coupled solver: direct differentiation of the Newmark recursion (DDM), first and second
order (exact for the discrete scheme).

The solver is an engine object chosen once (``Model.engine``, from :data:`ENGINES`); what a
model can do beyond ``response``/``jacobian``/``hessian`` is an attribute, e.g.
``model.superposition`` (``None`` or a :class:`Superposition`).
"""

from __future__ import annotations

import contextlib
import copy
from collections import OrderedDict
from collections.abc import Mapping, Sequence

import numpy as np

from vbi import complex_step
from vbi.bridge import ModalBeam, as_basis
from vbi.responses import (
    LONG_NAMES,
    UNITS,
    ResponseSpec,
    force_weights,
    modal_weights,
    support_indices,
)
from vbi.road import RoadProfile, make_profile, profile_with_seed, road_batch
from vbi.solvers import decoupled
from vbi.traffic import Participant, Traffic
from vbi.vehicles import Vehicle, vehicle_from_spec

BRIDGE_KEYS = ("L", "E", "I", "rho", "zeta")
_CS_STEP = 1e-30  # relative complex step
_FD_STEP = 1e-4  # relative step of the central difference of exact gradients (Hessian)
_HESSIAN_SIZE = 2_000_000  # complex-step rows (samples x shifts x directions) x outputs, stacked
ROAD_SEED = "road_seed"


class Model:
    """Deterministic VBI model of one case; see the module docstring.

    Parameters
    ----------
    vehicle, vehicle_params : one vehicle and its parameters (plain names), or ``None`` when
        ``vehicles`` is given.
    bridge_params : ``L, E, I, rho, zeta`` (``L`` the total length of a continuous beam).
    n_modes, n_elements, damping : the modal basis (analytic sine modes unless
        ``n_elements``: Hermite finite elements), ``spans``: span lengths of a continuous
        beam (finite elements only).
    speed, x, dt : the vehicle speed (default of every listed vehicle), the response point
        (default point of the spatial quantities) and the time step.
    solver : ``"decoupled"`` or ``"coupled"`` (chosen once: :data:`ENGINES`).
    road : a profile (or ``None``, smooth); ``random_road``: each sample draws its own profile
        from ``road_seed`` (``road`` gives the amplitudes, wavenumbers and the nominal seed
        ``road_seed_nominal``).
    contact : ``axles`` or ``single_point`` (half car) of the single vehicle.
    newmark : ``{beta, gamma}`` of the coupled solver.
    response : ``{quantity, x}`` (:mod:`vbi.responses`); default the deflection at ``x``.
    vehicles : ``[(Participant, params), ...]`` for a traffic event (params under the
        participant's own names); plain names for a single vehicle without an ``id``.
    approach : m before the bridge at which the vehicles start (:mod:`vbi.traffic`).
    """

    def __init__(self, vehicle: Vehicle | None, vehicle_params: Mapping[str, float] | None,
                 bridge_params: Mapping[str, float], *, n_modes: int = 10, speed: float,
                 x: float, dt: float, solver: str = "decoupled", road: RoadProfile | None = None,
                 contact: str = "axles", newmark: Mapping[str, float] | None = None,
                 n_elements: int | None = None, damping: str = "modal",
                 response: Mapping | ResponseSpec | None = None,
                 vehicles: Sequence[tuple[Participant, Mapping]] | None = None,
                 approach: float = 0.0, spans: Sequence[float] | None = None,
                 random_road: bool = False, road_seed_nominal: int = 0):
        if solver not in ENGINES:
            raise ValueError(f"solver: must be 'decoupled' or 'coupled', got {solver!r}")
        engine = ENGINES[solver]
        if spans is not None and len(spans) > 1 and n_elements is None:
            raise ValueError("bridge.spans: a continuous beam needs the finite-element beam "
                             "(n_elements)")
        if n_elements is not None:
            if not engine.finite_elements:
                raise ValueError("bridge.n_elements: the finite-element beam needs "
                                 "solver: coupled (the closed form is for sine modes)")
            from vbi.fe import FEBasis

            self.beam = FEBasis(int(n_modes), int(n_elements), damping=damping,
                                nominal={k: float(bridge_params[k]) for k in BRIDGE_KEYS},
                                spans=spans)
        else:
            if damping != "modal":
                raise ValueError("bridge.damping: rayleigh needs the finite-element beam "
                                 "(n_elements)")
            self.beam = ModalBeam(int(n_modes))
        self.basis = as_basis(self.beam)
        self.speed = float(speed)
        self.x = float(x)
        self.dt = float(dt)
        self.solver = solver  # a label (attributes, NetCDF); behaviour comes from the engine
        self.road = road
        self.random_road = bool(random_road) and road is not None
        self.road_seed_nominal = int(road_seed_nominal)
        self.contact = contact
        self.newmark = dict(newmark or {})
        self.approach = float(approach)
        self.nominal: dict[str, float] = {k: float(bridge_params[k]) for k in BRIDGE_KEYS}
        if vehicles is None:
            vehicles = [(Participant(vehicle, self.speed, contact=contact), vehicle_params)]
        for q, params in vehicles:
            self.nominal.update({q.prefix + k: float(params[k]) for k in q.vehicle.parameters})
        self.traffic = Traffic([q for q, _ in vehicles], self.nominal, self.approach)
        self.vehicle = vehicles[0][0].vehicle if len(vehicles) == 1 else self.traffic
        self.max_offset = float(max(q.max_offset(self.nominal) for q, _ in vehicles))
        self.time = self.traffic.time_grid(self.dt)
        if isinstance(response, ResponseSpec):
            self.spec = response
        else:
            response = dict(response or {})
            q = response.get("quantity", "deflection")
            pts = response.get("x")
            if pts is None and q in ("deflection", "velocity", "acceleration", "moment"):
                pts = [self.x]
            self.spec = ResponseSpec(q, None if pts is None else tuple(float(v) for v in
                                                                        np.atleast_1d(pts)))
        self._describe_points()
        self.engine = engine(self)
        self.superposition: Superposition | None = self.engine.superposition

    def _describe_points(self):
        spec, tr = self.spec, self.traffic
        p1 = {k: np.atleast_1d(v) for k, v in self.nominal.items()}
        if spec.quantity == "reaction":
            idx = support_indices(self.basis, p1, spec.points)
            self.points = np.real(self.basis.supports(p1))[0][idx]
            dim = "point"
        elif spec.quantity == "contact_force":
            self.points = np.array(tr.axle_labels())
            dim = "axle"
        elif spec.quantity == "body_acceleration":
            if any(d is None for d in tr.body_dofs):
                raise ValueError("response.quantity: body_acceleration needs vehicles with "
                                 "degrees of freedom (not a moving force)")
            self.points = np.array(tr.vehicle_labels())
            dim = "vehicle"
        else:
            self.points = np.asarray(spec.points, dtype=float)
            dim = "point"
        nt = self.time.size
        n = self.points.size
        self.output_shape = (nt,) if n == 1 else (n, nt)
        self.output_dims = ("time",) if n == 1 else (dim, "time")
        self.quantity = spec.quantity
        self.units = UNITS[spec.quantity]
        self.long_name = LONG_NAMES[spec.quantity]

    @property
    def legacy(self) -> bool:
        """The original output: the deflection at one point (its bit-exact code paths)."""
        return self.spec.quantity == "deflection" and self.points.size == 1

    # -- parameters ---------------------------------------------------------------------
    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.nominal)

    def _params(self, theta: Mapping | None):
        if isinstance(theta, tuple):  # already resolved (p, nb)
            return theta
        theta = dict(theta or {})
        seed = theta.pop(ROAD_SEED, None)
        if seed is not None and not self.random_road:
            raise KeyError(f"{ROAD_SEED}: this case's road is not random (road.random: true)")
        unknown = set(theta) - set(self.nominal)
        if unknown:
            raise KeyError(f"unknown parameter(s) {sorted(unknown)}; model has {self.names}")
        p = {k: theta.get(k, v) for k, v in self.nominal.items()}
        shapes = [np.shape(v) for v in p.values()]
        if seed is not None:
            seed = np.asarray(seed)
            if not np.issubdtype(seed.dtype, np.integer):
                if not np.all(np.mod(seed, 1) == 0):
                    raise ValueError(f"{ROAD_SEED}: must be integers")
                seed = seed.astype(np.int64)
            shapes.append(seed.shape)
        shape = np.broadcast_shapes(*shapes)
        if len(shape) > 1:
            raise ValueError(f"parameter arrays must be 1-D (batch,), got {shape}")
        nb = shape[0] if shape else 1
        if self.random_road:
            p[ROAD_SEED] = np.asarray(self.road_seed_nominal if seed is None else seed)
        return p, nb

    def road_for(self, p, nb):
        """The road of a parameter set: the fixed profile, or one per sample from
        ``road_seed`` (a single profile when every sample has the same seed)."""
        if not self.random_road:
            return self.road
        s = np.atleast_1d(p[ROAD_SEED])
        if s.size == 1 or np.all(s == s[0]):
            return profile_with_seed(self.road, int(s[0])) if s[0] != self.road_seed_nominal \
                else self.road
        return road_batch(self.road, np.broadcast_to(s, (nb,)))

    # -- responses ----------------------------------------------------------------------
    def response(self, theta: Mapping | None = None) -> np.ndarray:
        """The response quantity at its points, ``(batch, n_out)`` (module docstring)."""
        return self.engine.response(*self._params(theta))

    def at_times(self, times) -> Model | None:
        """This model with its outputs at ``times`` only (increasing, s), or None when its
        engine cannot evaluate a time without the ones before it.

        The decoupled solution on a smooth road is a closed form in time (each time point
        on its own, exact), so an optimiser that needs the response at a few times (LHNPSO,
        Eq 3.23, at given times) computes those alone; the rough-road and coupled responses
        come from a time-stepping recursion and need the whole history."""
        if not self.engine.pointwise_in_time or self.road is not None:
            return None
        m = copy.copy(self)
        m.time = np.asarray(times, dtype=float)
        m._describe_points()
        m.engine = type(self.engine)(m)
        m.superposition = m.engine.superposition
        return m

    def reuse_bases(self):
        """A context in which the decoupled unit responses computed are kept and served
        again for the same basis parameters (:meth:`Superposition.reuse`): for an optimiser
        or a sampler evaluating this model many times; nothing (a null context) for an engine
        without superposition or a non-decoupled one."""
        sp = self.superposition
        return sp.reuse() if isinstance(sp, Superposition) else contextlib.nullcontext()

    def contact_forces(self, theta: Mapping | None = None) -> np.ndarray:
        """Force each axle exerts on the deck (N, downward), ``(batch, n_axles, nt)``.

        Decoupled: Eq 2.32's ``P + k_t r + c_t r'`` while the axle is on the span; coupled:
        the true tyre force of the interacting system.
        """
        return self.engine.contact_forces(*self._params(theta))

    def response_and_contact_forces(self, theta: Mapping | None = None):
        """``(response(theta), contact_forces(theta))``; the coupled solver gives both from
        one run (the forces are its state), the decoupled one from the two calls."""
        p, nb = self._params(theta)
        both = getattr(self.engine, "response_and_contact_forces", None)
        if both is not None:
            return both(p, nb)
        return self.engine.response(p, nb), self.engine.contact_forces(p, nb)

    def static_response(self, theta: Mapping | None = None) -> np.ndarray:
        """The quasi-static response ``(batch, n_out)``: the same quantity at the same points
        under the static axle loads ``P_a`` at the positions ``x_a(t)`` of the dynamic run.

        Modal quantities use the same modal basis as the dynamic response, each mode at its
        static value ``q_j = sum_a P_a phi_j(x_a) / (m_j w_j^2)`` (the crawling-speed limit of
        the dynamic model, so a dynamic amplification factor compares like with like, with
        the same modal truncation); velocity and acceleration are the time derivatives of that
        moving static deflection; reactions the static influence lines ``sum_a g_s(x_a) P_a``
        (exact statics); contact forces ``P_a`` on the bridge; body accelerations zero.
        """
        p, nb = self._params(theta)
        p = {k: np.asarray(v, dtype=float) for k, v in p.items() if k != ROAD_SEED}
        return _static_response(self, p, nb)

    def _simulate(self, p, **kw):
        """The coupled Newmark solver on this case (coupled engine only)."""
        return self.engine.simulate(p, **kw)

    # -- superposition (decoupled solver): aliases of ``self.superposition`` -------------
    @property
    def basis_parameters(self) -> tuple[str, ...]:
        """Alias of ``superposition.parameters`` (kept for vbi.uq and workflow scripts)."""
        return self._superposition("basis_parameters").parameters

    def load_coefficients(self, theta: Mapping | None = None) -> np.ndarray:
        """Alias of ``superposition.coefficients``."""
        return self._superposition("load_coefficients").coefficients(theta)

    def load_basis(self, theta: Mapping | None = None) -> np.ndarray:
        """Alias of ``superposition.basis``."""
        return self._superposition("load_basis").basis(theta)

    def _superposition(self, what: str) -> Superposition:
        if self.superposition is None:
            raise ValueError(f"{what}: superposition needs the decoupled solver")
        return self.superposition

    # -- sensitivities ------------------------------------------------------------------
    def jacobian(self, names: Sequence[str], theta: Mapping | None = None) -> np.ndarray:
        """d response / d theta_k at ``theta`` (default nominal): ``(batch, k, n_out)``."""
        names = list(names)
        if ROAD_SEED in names:
            raise ValueError(f"{ROAD_SEED}: not a sensitivity parameter (an integer seed)")
        return self.engine.jacobian(names, *self._params(theta))

    def hessian(self, names: Sequence[str], theta: Mapping | None = None) -> np.ndarray:
        """Second derivatives ``(batch, k, k, n_out)``: coupled solver, exact second-order DDM of
        the Newmark recursion (:func:`vbi.solvers.coupled.simulate`, ``second_order=True``);
        decoupled, central differences of exact gradients."""
        names = list(names)
        if ROAD_SEED in names:
            raise ValueError(f"{ROAD_SEED}: not a sensitivity parameter (an integer seed)")
        return self.engine.hessian(names, *self._params(theta))

    def derivatives(self, names: Sequence[str], theta: Mapping | None = None,
                    second: bool | Sequence[tuple[str, str]] = False):
        """The response with its first and (``second``) second derivatives at ``theta``:
        ``(W (batch, n_out), J (batch, k, n_out), H)``, ``H`` ``None`` (``second=False``),
        the symmetric ``(batch, k, k, n_out)`` block (``True``) or ``(batch, n_pairs, n_out)``
        for a list of name pairs (e.g. the mixed random x interval block of Eq 4.4).

        The same numbers as :meth:`response`, :meth:`jacobian` and :meth:`hessian`; the
        coupled solver gets them from one Newmark run (the DDM levels are advanced beside
        the response, and only the asked pairs), the others from those three calls."""
        names = list(names)
        if ROAD_SEED in names:
            raise ValueError(f"{ROAD_SEED}: not a sensitivity parameter (an integer seed)")
        p, nb = self._params(theta)
        one_run = getattr(self.engine, "derivatives", None)
        if one_run is not None and names:
            return one_run(names, p, nb, second)
        W, J = self.engine.response(p, nb), self.engine.jacobian(names, p, nb)
        if second is False:
            return W, J, None
        H = self.engine.hessian(names, p, nb)
        return W, J, (H if second is True else select_pairs(H, names, second))


def select_pairs(H, names: Sequence[str], pairs) -> np.ndarray:
    """Entries ``(a, b)`` of a symmetric ``(batch, k, k, ...)`` block over ``names``:
    ``(batch, n_pairs, ...)`` in the order of ``pairs``."""
    idx = [(names.index(a), names.index(b)) for a, b in pairs]
    return np.stack([H[:, i, j] for i, j in idx], axis=1)


def _col(a):
    """Scalar or (nb,) array -> broadcastable against (nb, nt)."""
    a = np.asarray(a)
    return a[..., None] if a.ndim else a


def _real1(a) -> float:
    return float(np.real(np.ravel(a)[0]))


# ---------------------------------------------------------------------------------------------
# engines: one per solver, chosen once by Model / build_model
# ---------------------------------------------------------------------------------------------
class Superposition:
    """The decoupled response as ``W = sum_c c_c(theta) B_c(theta_b)``: load coefficients
    (the static axle loads of every vehicle and, on a rough road, each axle's ``k_t`` and
    ``c_t``, Eq 2.32) times unit responses that depend only on ``parameters`` (bridge, axle
    geometry and, on a random road, ``road_seed``).

    ``coefficients(theta) -> (nb, n_c)``; ``basis(theta) -> (nbb, n_c, n_out)`` with
    ``nbb = 1`` when the basis parameters do not vary over the batch.
    """

    def __init__(self, model: Model):
        self.model = model
        self._kept = None  #: basis rows by their exact parameters, within :meth:`reuse`

    @property
    def parameters(self) -> tuple[str, ...]:
        """Parameters the unit responses depend on; every other parameter enters only through
        the load coefficients, linearly."""
        m = self.model
        return BRIDGE_KEYS + m.traffic.geometry + ((ROAD_SEED,) if m.random_road else ())

    def _axles(self, p):
        """``(participant, axle)`` of every axle, in order."""
        return [(q, a) for q in self.model.traffic.participants for a in q.axles(p)]

    def coefficients(self, theta: Mapping | None = None) -> np.ndarray:
        m = self.model
        p, nb = m._params(theta)
        axles = [a for _, a in self._axles(p)]
        cols = [a.P for a in axles]
        if m.road is not None:
            cols += [a.k_t for a in axles] + [a.c_t for a in axles]
        cols = np.broadcast_arrays(*[np.asarray(c) for c in cols])
        return np.stack([np.atleast_1d(c) for c in cols], axis=-1)

    def basis(self, theta: Mapping | None = None) -> np.ndarray:
        p, nb = self.model._params(theta)
        if self._kept is not None and not np.any(np.asarray(p["zeta"]) == 0):
            return self._basis_kept(p, nb)  # (undamped: the batch chooses its closed form)
        return self._compute(p, nb)

    @contextlib.contextmanager
    def reuse(self, max_bytes: int = 64 * 2**20):
        """Within this context every basis row computed is kept (up to ``max_bytes``, the
        least recently used dropped first) and served again to a later call with the same
        basis parameters, bit for bit (imaginary parts and the real/complex arithmetic
        included): an optimiser whose particles return to the same bridge (the corners and
        faces of the box, the nominal bridge of mass-only intervals) evaluates it once. The
        model must not change meanwhile (the methods that open it only evaluate it)."""
        if self._kept is not None:  # nested: the outer context keeps them
            yield self
            return
        self._kept, self._kept_max, self._kept_bytes = OrderedDict(), int(max_bytes), 0
        try:
            yield self
        finally:
            self._kept = None

    def _basis_kept(self, p, nb):
        keys = self.parameters
        nbb = nb if _varies(p, keys) or any(
            np.iscomplexobj(p[k]) and np.ndim(p[k]) for k in keys) else 1
        # the arithmetic a row gets: real or complex, and alone (a batch sharing one bridge:
        # BLAS takes its matrix-vector kernels) or in a batch (matrix-matrix): the same
        # row is kept apart for each, so that it is served exactly as it would be computed
        tag = (b"c" if any(np.iscomplexobj(p[k]) for k in keys) else b"r") + (
            b"1" if nbb == 1 else b"b")
        bits = _row_bits(p, nb, keys)
        _, first, inv = np.unique(bits, axis=0, return_index=True, return_inverse=True)
        names = [tag + bits[i].tobytes() for i in first]
        kept = self._kept
        todo = np.sort(np.array([i for i, k in zip(first, names, strict=True)
                                 if k not in kept], dtype=int))
        if nbb == 1:
            todo = todo[:1]
        if todo.size:
            pad = todo if nbb == 1 or todo.size >= _MIN_BATCH else np.concatenate(
                [todo, np.full(_MIN_BATCH - todo.size, todo[-1])])  # a batch, as in it
            sub = {k: (np.asarray(v)[pad] if np.ndim(v) and np.shape(v)[0] == nb else v)
                   for k, v in p.items()}
            B = self._compute(sub, pad.size, distinct=False, batch=nbb > 1)
            B = np.broadcast_to(B, (pad.size,) + B.shape[1:])
            if pad.size > todo.size:  # keep the rows wanted, not the padding
                B = np.array(B[:todo.size])
            for r, i in enumerate(todo):
                row = B[r]
                row.setflags(write=False)
                kept[tag + bits[i].tobytes()] = row
                self._kept_bytes += row.nbytes
        rows = []
        for k in names:
            kept.move_to_end(k)
            rows.append(kept[k])
        while self._kept_bytes > self._kept_max and len(kept) > len(names):
            self._kept_bytes -= kept.popitem(last=False)[1].nbytes
        if nbb == 1:
            return rows[0][None]
        out = np.empty((nb,) + rows[0].shape, dtype=rows[0].dtype)
        for i, j in enumerate(np.ravel(inv)):
            out[i] = rows[j]
        return out

    def _compute(self, p, nb, distinct: bool = True, batch: bool = False) -> np.ndarray:
        m = self.model
        keys = self.parameters
        nbb = nb if batch or _varies(p, keys) or any(
            np.iscomplexobj(p[k]) and np.ndim(p[k]) for k in keys) else 1
        distinct = self._distinct(p, nb, keys) if nbb > 1 and distinct else None
        if distinct is not None:  # repeated rows (vertices, clipped particles): each once
            idx, inv = distinct
            sub = {k: (np.asarray(v)[idx] if np.ndim(v) and np.shape(v)[0] == nb else v)
                   for k, v in p.items()}
            return self._compute(sub, idx.size)[inv]
        grouped = self._by_geometry(p, nb, nbb)
        if grouped is not None:
            return grouped
        args = _bridge_args(p, nbb)
        road = m.road_for(p, nb) if m.road is not None else None
        if getattr(road, "batched", False) and road.size != nbb:
            road = road_batch(m.road, np.broadcast_to(np.atleast_1d(p[ROAD_SEED]), (nbb,)))
        if m.legacy and len(m.traffic.participants) == 1 and \
                m.traffic.participants[0].direction == 1 and m.traffic.participants[0].entry == 0:
            return self._basis_legacy(p, args, road)
        blocks = [[], [], []]  # per coefficient kind: P, k_t, c_t; each (nbb, n_out)
        for q in m.traffic.participants:
            axles = q.axles(p)
            offsets = [_real1(a.offset) for a in axles]
            U, R = self._unit(q, offsets, args, road, nbb, p)
            for i in range(len(axles)):
                blocks[0].append(U[:, i])
                if road is not None:
                    blocks[1].append(R[:, i, 0])
                    blocks[2].append(R[:, i, 1])
        cols = blocks[0] + (blocks[1] + blocks[2] if road is not None else [])
        return np.stack(cols, axis=1)

    @staticmethod
    def _distinct(p, nb, keys):
        """``(idx, inv)`` when some of the ``nb`` samples repeat the basis parameters of
        another (bit for bit, imaginary parts included): the rows ``idx`` (increasing) hold
        each distinct set once and ``idx[inv]`` is every sample's; ``None`` when all differ.

        The unit responses of a sample depend on its own basis parameters alone (every
        operation of the closed form is row by row), so computing each distinct row once and
        repeating it gives the same numbers as computing every row: the ``2^m`` vertices of a
        box over bridge and mass parameters share ``2^m_b`` bases, the complex-step rows of
        the mass directions share the unperturbed ones, clipped swarm particles share the
        box's faces."""
        varying = [k for k in keys if np.size(p[k]) > 1]
        if not varying:
            return None
        bits = _row_bits(p, nb, varying)
        _, first, inv = np.unique(bits, axis=0, return_index=True, return_inverse=True)
        if first.size == nb:
            return None
        order = np.argsort(first)  # the distinct rows in their original order
        rank = np.empty_like(order)
        rank[order] = np.arange(order.size)
        return first[order], rank[np.ravel(inv)]

    def _by_geometry(self, p, nb, nbb):
        """Samples whose axle positions differ (random axle spacings): the unit responses of
        each distinct geometry separately (the closed form takes one set of axle offsets)."""
        if nbb == 1:
            return None
        offs = np.stack([np.broadcast_to(np.real(np.asarray(a.offset)), (nb,))
                         for _, a in self._axles(p)], axis=-1)
        if not np.any(np.ptp(offs, axis=0)):
            return None
        uniq, inv = np.unique(offs, axis=0, return_inverse=True)
        out = None
        for g in range(uniq.shape[0]):
            idx = np.nonzero(inv.ravel() == g)[0]
            sub = {k: (np.asarray(v)[idx] if np.ndim(v) and np.shape(v)[0] == nb else v)
                   for k, v in p.items()}
            Bg = self._compute(sub, idx.size)
            if out is None:
                out = np.zeros((nb,) + Bg.shape[1:], dtype=Bg.dtype)
            out[idx] = Bg
        return out

    def _basis_legacy(self, p, args, road):
        """One vehicle, deflection at one point: the original unit responses, bit for bit."""
        m = self.model
        axles = m.vehicle.axles(p, m.contact)
        offsets = [float(np.real(np.ravel(a.offset)[0])) for a in axles]
        B = decoupled.unit_load_responses(m.beam, *args, offsets, m.speed, m.x,
                                          m.time)  # (nbb, n_ax, nt)
        if road is not None:
            R = decoupled.rough_unit_responses(m.beam, *args, offsets, m.speed, m.x,
                                               m.time, road)  # (nbb, n_ax, 2, nt)
            B = np.concatenate([B, R[:, :, 0], R[:, :, 1]], axis=1)
        return B

    def _unit(self, q, offsets, args, road, nbb, p):
        """Unit responses of one vehicle's axles: constant load ``(nbb, n_ax, n_out)`` and
        roughness ``(nbb, n_ax, 2, n_out)`` (per unit ``k_t``, ``c_t``), over the points."""
        m = self.model
        spec, t = m.spec, m.time
        beam, v, L = m.beam, q.speed, _real1(p["L"])
        nt = t.size
        pb = dict(zip(BRIDGE_KEYS, (np.atleast_1d(a) for a in args), strict=True))
        n_pts = m.points.size
        U = np.zeros((nbb, len(offsets), n_pts, nt), dtype=_dtype(args))
        R = np.zeros((nbb, len(offsets), 2, n_pts, nt), dtype=_dtype(args)) \
            if road is not None else None
        kw = dict(entry=q.entry, direction=q.direction)
        if spec.quantity == "contact_force":
            col = {a: i for i, a in enumerate(self._axle_slots(q))}
            for i, d in enumerate(offsets):
                xa, u = decoupled.axle_path(t, d, v, q.entry, q.direction, L)
                on = (xa >= 0) & (xa <= L)
                U[:, i, col[i]] = on
                if road is not None:
                    xc = np.clip(xa, 0.0, L)
                    r, rs = _road_at(road, xc)
                    R[:, i, 0, col[i]] = np.where(on, r, 0.0)
                    R[:, i, 1, col[i]] = np.where(on, u * rs, 0.0)
            return U.reshape(nbb, len(offsets), -1), (
                None if R is None else R.reshape(nbb, len(offsets), 2, -1))
        if spec.quantity == "body_acceleration":
            raise ValueError("response.quantity: body_acceleration needs solver: coupled (the "
                             "decoupled solver does not integrate the vehicles)")
        pts = support_indices(m.basis, pb, spec.points) if spec.quantity == "reaction" \
            else list(spec.points)
        for k, pt in enumerate(pts):
            wts = {o: wt[:, 0] for o, wt in modal_weights(m.basis, pb, spec, [pt]).items()}
            U[:, :, k] = decoupled.unit_load_responses(beam, *args, offsets, v, 0.0, t,
                                                       weights=wts, **kw)
            if road is not None:
                R[:, :, :, k] = decoupled.rough_unit_responses(beam, *args, offsets, v, 0.0,
                                                               t, road, weights=wts, **kw)
        if spec.quantity == "reaction":  # the applied loads through the influence lines
            for i, d in enumerate(offsets):
                xa, u = decoupled.axle_path(t, d, v, q.entry, q.direction, L)
                on = (xa >= 0) & (xa <= L)
                xc = np.clip(xa, 0.0, L)
                g = force_weights(m.basis, pb, spec, np.broadcast_to(xc, (nbb, nt))[..., None],
                                  pts)[..., 0]  # (nbb, nt, n_s)
                g = np.moveaxis(g, -1, 1) * on  # (nbb, n_s, nt)
                U[:, i] += g
                if road is not None:
                    r, rs = _road_at(road, xc)
                    R[:, i, 0] += g * np.where(on, r, 0.0)[..., None, :] \
                        if np.ndim(r) == 2 else g * np.where(on, r, 0.0)
                    R[:, i, 1] += g * np.where(on, u * rs, 0.0)[..., None, :] \
                        if np.ndim(rs) == 2 else g * np.where(on, u * rs, 0.0)
        return U.reshape(nbb, len(offsets), -1), (
            None if R is None else R.reshape(nbb, len(offsets), 2, -1))

    def _axle_slots(self, q):
        """Output slots (global axle indices) of participant ``q``'s axles."""
        i0 = 0
        tr = self.model.traffic
        for r, n in zip(tr.participants, tr.n_axles, strict=True):
            if r is q:
                return list(range(i0, i0 + n))
            i0 += n
        raise KeyError(q)


def _road_at(road, x):
    """Elevation and slope of a profile (or of a batch of them: ``(B, nt)``) at ``x (nt,)``."""
    if getattr(road, "batched", False):
        return road.elevation(x[None]), road.slope(x[None])
    return road.elevation(x), road.slope(x)


def _dtype(args):
    return np.result_type(*[np.asarray(a) for a in args], float)


#: rows computed for :meth:`Superposition.reuse` are computed at least this many at once
_MIN_BATCH = 8


def _row_bits(p, nb, keys) -> np.ndarray:
    """The parameters ``keys`` of each of ``nb`` samples as the bits of their values,
    ``(nb, n_cols)`` uint64 (a complex value: its real and imaginary parts), for exact
    comparison of samples."""
    cols = []
    for k in keys:
        v = np.broadcast_to(np.asarray(p[k]).reshape(-1) if np.ndim(p[k]) else p[k], (nb,))
        if np.iscomplexobj(v):
            cols += [np.ascontiguousarray(v.real, dtype=np.float64),
                     np.ascontiguousarray(v.imag, dtype=np.float64)]
        else:
            cols.append(np.ascontiguousarray(v, dtype=np.float64 if v.dtype.kind == "f"
                                             else np.int64))
    return np.stack([c.view(np.uint64) for c in cols], axis=1)


def _varies(p, keys) -> bool:
    return any(np.ndim(p[k]) > 0 and not np.all(np.asarray(p[k]) == np.asarray(p[k])[:1])
               for k in keys)


def _bridge_args(p, nb_bridge):
    if nb_bridge == 1:
        return [np.asarray(p[k]).ravel()[:1] if np.ndim(p[k]) else p[k] for k in BRIDGE_KEYS]
    return [p[k] for k in BRIDGE_KEYS]


class DecoupledEngine:
    """The decoupled moving-load solution (:mod:`vbi.solvers.decoupled`): superposition of
    closed-form unit responses; complex-step Jacobian, Hessian by central differences of
    exact gradients."""

    finite_elements = False
    pointwise_in_time = True  # a closed form in time (smooth road): Model.at_times

    def __init__(self, model: Model):
        self.model = model
        self.superposition = Superposition(model)
        if model.spec.quantity == "body_acceleration":
            raise ValueError("response.quantity: body_acceleration needs solver: coupled (the "
                             "decoupled solver does not integrate the vehicles)")

    def response(self, p, nb):
        sp = self.superposition
        coef = sp.coefficients((p, nb))  # (nb or 1, n_c)
        B = sp.basis((p, nb))  # (nbb, n_c, n_out)
        return np.broadcast_to(np.einsum("bc,bct->bt", coef, B), (nb, B.shape[-1]))

    def contact_forces(self, p, nb):
        m = self.model
        t = m.time
        road = m.road_for(p, nb) if m.road is not None else None
        rows = [(q, a) for q in m.traffic.participants for a in q.axles(p)]
        out = np.zeros((nb, len(rows), t.size))
        L = m.nominal["L"] if np.ndim(p["L"]) == 0 else float(np.ravel(p["L"])[0])
        for i, (q, a) in enumerate(rows):
            xa, u = decoupled.axle_path(t, float(np.ravel(a.offset)[0]), q.speed, q.entry,
                                        q.direction, L)
            on = (xa >= 0) & (xa <= L)
            f = _col(a.P) * np.ones_like(t)
            if road is not None:
                xc = np.clip(xa, 0.0, L)
                r, rs = _road_at(road, xc)
                f = f + _col(a.k_t) * r + _col(a.c_t) * (u * rs)
            out[:, i] = np.where(on, f, 0.0)
        return out

    def jacobian(self, names, p, nb):
        for n in names:
            if n in self.model.traffic.geometry:
                raise NotImplementedError(
                    f"sensitivities: {n!r} moves the axles (the on-span windows of the closed "
                    "form); not supported, use finite differences")
        seed = p.get(ROAD_SEED)
        pr = {k: v for k, v in p.items() if k != ROAD_SEED}
        k = len(names)
        sp = self.superposition
        if nb > 1 and seed is None and not _varies(p, sp.parameters):
            return self._jacobian_common_basis(names, pr, nb)

        def fun(q):
            if seed is not None:
                q = {**q, ROAD_SEED: np.repeat(np.broadcast_to(seed, (nb,)), k)}
            return self.response(q, nb * k)

        return complex_step.jacobian(fun, pr, names, nb, rel=_CS_STEP)

    def _jacobian_common_basis(self, names, p, nb):
        """``dW/dtheta`` of ``W = c(theta) B(theta_b)`` when the batch shares one basis
        (e.g. interval masses over a box at the nominal bridge): ``(dc/dtheta) B +
        c dB/dtheta_b``, the basis and its complex-step derivatives once (``k`` rows) instead
        of for every sample (``nb k`` rows); the same derivative, to round-off."""
        sp = self.superposition
        k = len(names)
        first = {n: (np.asarray(v).ravel()[:1] if np.ndim(v) else v) for n, v in p.items()}
        B = sp.basis((first, 1))[0]  # (n_c, n_out)
        Jc = complex_step.jacobian(lambda q: sp.coefficients((q, nb * k)), p, names, nb,
                                   rel=_CS_STEP)  # (nb, k, n_c)
        J = np.einsum("bkc,ct->bkt", Jc, B)
        on_basis = [n for n in names if n in sp.parameters]
        if on_basis:
            JB = complex_step.jacobian(lambda q: sp.basis((q, len(on_basis))), first,
                                       on_basis, 1, rel=_CS_STEP)[0]  # (kb, n_c, n_out)
            C = np.broadcast_to(sp.coefficients((p, nb)), (nb, B.shape[0]))
            for i, n in enumerate(names):
                if n in on_basis:
                    J[:, i] += C @ JB[on_basis.index(n)]
        return J

    def hessian(self, names, p, nb):
        k = len(names)
        out = np.zeros((nb, k, k, self.model.points.size * self.model.time.size))
        shifted = []  # (name, h, p + h e_name, p - h e_name)
        for n in names:
            base = np.broadcast_to(np.asarray(p[n], float), (nb,))
            h = _FD_STEP * np.maximum(np.abs(base), 1e-300)
            tp = dict(p)
            tm = dict(p)
            tp[n] = base + h
            tm[n] = base - h
            shifted.append((n, h, tp, tm))
        for j, J in enumerate(self._shifted_jacobians(names, p, nb, shifted)):
            Jp, Jm = J
            out[:, :, j] = (Jp - Jm) / (2 * shifted[j][1][:, None, None])
        return 0.5 * (out + out.transpose(0, 2, 1, 3))

    def _shifted_jacobians(self, names, p, nb, shifted):
        """``(J(p + h e_n), J(p - h e_n))`` for every shifted parameter set of
        :meth:`hessian`. On a rough road, when each of those ``2 k`` jacobians takes the
        per-sample complex-step path (a shifted basis parameter, or a basis or road that varies
        over the batch), they are one call on the ``2 k nb`` stacked samples, so the road's
        time-stepping is paid once instead of ``2 k`` times. Every row is computed by the same
        operations as alone; a few values of the constant-load unit response can still differ
        in the last bit with the batch's length (~1e-17 of the gradient, measured), which the
        central difference turns into ~1e-12 of a Hessian entry."""
        sp = self.superposition
        k = len(names)
        per_sample = (p.get(ROAD_SEED) is not None or _varies(p, sp.parameters)
                      or (nb == 1 and any(n in sp.parameters for n in names)))
        per_sample = per_sample and self.model.road is not None
        rows = 2 * k * nb
        out_size = self.model.points.size * self.model.time.size
        if not per_sample or rows * k * out_size > _HESSIAN_SIZE:
            return [(self.jacobian(names, tp, nb), self.jacobian(names, tm, nb))
                    for _, _, tp, tm in shifted]
        sets = [q for _, _, tp, tm in shifted for q in (tp, tm)]
        stacked = {key: np.concatenate([np.broadcast_to(np.asarray(q[key]), (nb,))
                                        for q in sets]) for key in p}
        J = self.jacobian(names, stacked, rows)
        return [(J[(2 * j) * nb:(2 * j + 1) * nb], J[(2 * j + 1) * nb:(2 * j + 2) * nb])
                for j in range(k)]


class ForceSuperposition:
    """The coupled response to one moving force ``P`` with the bridge at rest at ``t = 0``:
    ``W = P B(theta_b)``, linear in ``P`` (Eqs 5.40-5.43 without vehicle degrees of freedom),
    so HSM's superposition path applies to the coupled FE model too (the thesis's single-point
    reading, Eq 4.11): ``coefficients`` is ``P`` (from the vehicle masses), ``basis`` the
    response per unit force at the bridge parameters (one Newmark run per distinct bridge)."""

    def __init__(self, model: Model):
        self.model = model

    @property
    def parameters(self) -> tuple[str, ...]:
        return BRIDGE_KEYS + self.model.traffic.geometry

    def _P(self, p):
        return [a.P for q in self.model.traffic.participants for a in q.axles(p)][0]

    def coefficients(self, theta: Mapping | None = None) -> np.ndarray:
        p, nb = self.model._params(theta)
        P = np.atleast_1d(np.asarray(self._P(p)))  # complex input stays complex (RIMM's step)
        return np.broadcast_to(P if np.iscomplexobj(P) else P.astype(float), (nb,))[:, None]

    def basis(self, theta: Mapping | None = None) -> np.ndarray:
        m = self.model
        p, nb = m._params(theta)
        keys = self.parameters
        nbb = nb if _varies(p, keys) else 1
        q = dict(m.nominal)  # the vehicle at its nominal masses, the bridge of theta
        for k in keys:
            v = np.asarray(p[k])
            q[k] = v[:nbb] if v.ndim and nbb == 1 else v
        W = m.engine.response(q, nbb) / float(self._P(m.nominal))
        return np.asarray(W)[:, None, :]

    def basis_jacobian(self, names) -> np.ndarray:
        """``dB / d theta_k`` at the nominal point, ``(k, 1, n_c, n_out)``: the coupled solver's
        exact DDM sensitivities of ``W`` over ``P`` (the FE engine takes no complex input, so
        the complex step of the analytic superposition does not apply here)."""
        m = self.model
        J = m.jacobian(list(names))[0] / float(self._P(m.nominal))  # (k, n_out)
        return J[:, None, None, :]


class CoupledEngine:
    """The coupled Newmark solver (:mod:`vbi.solvers.coupled`); exact first- and second-order
    DDM sensitivities."""

    finite_elements = True
    pointwise_in_time = False

    def __init__(self, model: Model):
        self.model = model
        tr = model.traffic
        forces = all(q.contact == "single_point" or q.vehicle.n_dof == 0
                     for q in tr.participants)
        n_axles = sum(len(q.axles(tr.nominal)) for q in tr.participants)
        #: one moving force (a moving force, or the single-point reading of a vehicle): the
        #: response is that force times the unit-force response of the bridge
        self.superposition = ForceSuperposition(model) if (
            forces and n_axles == 1 and not model.random_road) else None

    def simulate(self, p, **kw):
        """The coupled Newmark solver on this case (every vehicle of the traffic; a
        single-point contact is a moving force)."""
        from vbi.solvers import coupled

        m = self.model
        nb = max([np.size(v) for v in p.values()] + [1])
        road = m.road_for(p, nb) if m.road is not None else None
        p = {k: v for k, v in p.items() if k != ROAD_SEED}
        if getattr(road, "batched", False) and road.size > 1:  # one profile per sample
            p = {k: np.broadcast_to(np.asarray(v), (road.size,)) for k, v in p.items()}
        tau = m.time - m.traffic.t0
        if not m.legacy:
            kw.setdefault("response", m.spec)
            kw.setdefault("body_dofs", m.traffic.body_dofs)
        window = m.traffic.road_window
        return coupled.simulate(m.beam, p, m.traffic, m.speed, m.x, tau, road=road,
                                window=None if window == (0.0, m.traffic.L) else window,
                                **m.newmark, **kw)

    def _flat(self, a, nb, lead=()):
        m = self.model
        return np.broadcast_to(a.reshape((a.shape[0],) + lead + (-1,)),
                               (nb,) + lead + (m.points.size * m.time.size,))

    def response(self, p, nb):
        res = self.simulate(p, histories=False)
        if self.model.legacy:
            return np.broadcast_to(res.deflection, (nb, self.model.time.size))
        return self._flat(res.response, nb)

    def contact_forces(self, p, nb):
        return self.simulate(p, response=None, body_dofs=None).contact_force

    def response_and_contact_forces(self, p, nb):
        res = self.simulate(p)  # histories kept: the contact forces
        W = (np.broadcast_to(res.deflection, (nb, self.model.time.size)) if self.model.legacy
             else self._flat(res.response, nb))
        return W, res.contact_force

    def jacobian(self, names, p, nb):
        res = self.simulate(p, sensitivities=names, histories=False)
        if self.model.legacy:
            return np.broadcast_to(res.d_deflection, (nb, len(names), self.model.time.size))
        return self._flat(res.d_response, nb, (len(names),))

    def hessian(self, names, p, nb):
        res = self.simulate(p, sensitivities=names, second_order=True, histories=False)
        if self.model.legacy:
            H = res.d2_deflection
            return H if H.shape[0] == nb else np.broadcast_to(H, (nb,) + H.shape[1:])
        k = len(names)
        return self._flat(res.d2_response, nb, (k, k))

    def derivatives(self, names, p, nb, second=False):
        """Response, DDM first and second derivatives from one run (Model.derivatives)."""
        pairs = second if second is True or second is False else [tuple(q) for q in second]
        res = self.simulate(p, sensitivities=names, second_order=pairs, histories=False)
        k = len(names)
        lead2 = None if second is False else (k, k) if second is True else (len(pairs),)
        if self.model.legacy:
            nt = self.model.time.size
            W = np.broadcast_to(res.deflection, (nb, nt))
            J = np.broadcast_to(res.d_deflection, (nb, k, nt))
            H = None if lead2 is None else np.broadcast_to(res.d2_deflection,
                                                            (nb,) + lead2 + (nt,))
            return W, J, H
        W = self._flat(res.response, nb)
        J = self._flat(res.d_response, nb, (k,))
        H = None if lead2 is None else self._flat(res.d2_response, nb, lead2)
        return W, J, H


ENGINES = {"decoupled": DecoupledEngine, "coupled": CoupledEngine}


# ---------------------------------------------------------------------------------------------
# quasi-static response (dynamic amplification factors)
# ---------------------------------------------------------------------------------------------
def _static_response(m: Model, p, nb):
    basis, spec, t = m.basis, m.spec, m.time
    rows = [(q, a) for q in m.traffic.participants for a in q.axles(p)]
    L = _real1(p["L"])
    nt = t.size
    X = np.zeros((nt, len(rows)))
    U = np.zeros(len(rows))
    for i, (q, a) in enumerate(rows):
        X[:, i], U[i] = decoupled.axle_path(t, _real1(a.offset), q.speed, q.entry,
                                            q.direction, L)
    on = (X >= 0) & (X <= L)
    P = np.stack([np.broadcast_to(np.asarray(a.P, float), (nb,)) for _, a in rows], -1)
    if spec.quantity == "contact_force":
        return (P[:, :, None] * on.T[None]).reshape(nb, -1)
    if spec.quantity == "body_acceleration":
        return np.zeros((nb, m.points.size * nt))
    pb = {k: np.broadcast_to(np.atleast_1d(v), (nb,)) for k, v in p.items()}
    if spec.quantity == "reaction":
        pts = support_indices(basis, pb, spec.points)
        g = force_weights(basis, pb, spec, np.broadcast_to(np.clip(X, 0, L), (nb, nt,
                                                                              len(rows))), pts)
        return np.einsum("btsa,ba,ta->bst", g, P, on).reshape(nb, -1)
    xc = np.broadcast_to(np.clip(X, 0.0, L), (nb, nt, len(rows)))
    stiff = basis.modal_mass(pb) * basis.omega(pb) ** 2  # (nb, nm)
    o = {"deflection": 0, "moment": 0, "velocity": 1, "acceleration": 2}[spec.quantity]
    shape_fn = (basis.shapes, basis.slopes, basis.curvatures)[o]
    phi = shape_fn(xc, pb) * on[None, :, :, None]  # (nb, nt, na, nm)
    Pu = P * U**o  # d^o/dt^o phi(x_a(t)) = u^o phi^(o)(x_a)
    qs = np.einsum("btaj,ba->bjt", phi, Pu) / stiff[..., None]  # (nb, nm, nt)
    W = modal_weights(basis, pb, ResponseSpec("moment" if spec.quantity == "moment"
                                              else "deflection", spec.points))[0]
    return np.einsum("bpj,bjt->bpt", W, qs).reshape(nb, -1)


# ---------------------------------------------------------------------------------------------
# from a case
# ---------------------------------------------------------------------------------------------
def _participant(spec: Mapping, case: Mapping, ident: str | None):
    vehicle, params = vehicle_from_spec(dict(spec))
    contact = spec.get("contact", "axles")
    speed = float(spec.get("speed", case["speed"]))
    entry = float(spec.get("entry", 0.0))
    direction = int(spec.get("direction", 1))
    return Participant(vehicle, speed, entry, direction, contact, ident), params


def build_model(case: Mapping, base_dir=None) -> Model:
    """Build a :class:`Model` from one (validated) case dict of the config.

    ``vehicle:`` (one vehicle, plain parameter names) or ``vehicles:`` (a list, each with an
    ``id``: names ``<id>.<parameter>``); ``bridge.L`` or ``bridge.spans``; ``response``;
    ``approach``; ``road`` (``random: true``: a random input, ``road_seed`` per sample).
    ``base_dir``: where a relative ``road.file`` is read from (default the working directory).

    The case is validated first (:func:`vbi.config.ensure_case`: a case already validated in
    this process is recognised by its content and not checked again), so a negative mass, an
    ``x`` beyond the span, a NaN modulus or a size beyond the memory budget raise
    :class:`vbi.config.ConfigError` (``case.<key>: <rule>``) before anything is computed.
    """
    from vbi.config import ensure_case

    case = ensure_case(case, where="case")
    bridge = dict(case["bridge"])
    n_modes = int(bridge.pop("n_modes", 10))
    n_elements = bridge.pop("n_elements", None)
    damping = bridge.pop("damping", "modal")
    spans = bridge.pop("spans", None)
    if spans is not None:
        bridge["L"] = float(sum(spans))
    road_spec = case.get("road")
    seed = int(case.get("seed", 0))
    road = make_profile(road_spec, float(bridge["L"]), seed, base_dir)
    random_road = bool(road_spec and road_spec.get("random", False))
    road_seed = int(road_spec.get("seed", seed)) if road_spec else 0
    kw = dict(n_modes=n_modes, speed=case["speed"], x=case.get("x", bridge["L"] / 2),
              dt=case["dt"], solver=case.get("solver", "decoupled"), road=road,
              newmark=case.get("newmark"), n_elements=n_elements, damping=damping,
              response=case.get("response"), approach=float(case.get("approach", 0.0)),
              spans=spans, random_road=random_road, road_seed_nominal=road_seed)
    if "vehicles" in case:
        parts = [_participant(v, case, str(v["id"])) for v in case["vehicles"]]
        return Model(None, None, bridge, vehicles=parts, **kw)
    q, params = _participant(case["vehicle"], case, None)
    return Model(q.vehicle, params, bridge, contact=q.contact, vehicles=[(q, params)], **kw)
