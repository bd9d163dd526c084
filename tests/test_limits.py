"""Resource predictions (vbi.limits) and streamed Monte Carlo samples (issue 10)."""

from __future__ import annotations

import tracemalloc
import warnings

import numpy as np
import pytest

from vbi import limits
from vbi.config import ConfigError, validate_case
from vbi.methods import run_method
from vbi.model import build_model
from vbi.uq import mcsm
from vbi.uq.interval import mcsm_interval
from vbi.uq.moments import StreamingMoments
from vbi.uq.sampling import (
    check_gaussian_range,
    gaussian_chunks,
    standard_normal,
    standard_normal_chunks,
)

QC = {"model": "quarter_car", "m_s": 1600.0, "m_u": 160.0, "k_s": 1.8e5, "c_s": 960.0,
      "k_t": 7.2e7, "c_t": 960.0}
HC = {"model": "half_car", "m1": 1000.0, "m2": 1500.0, "m_v": 17800.0, "I_v": 1.5e5,
      "k_s1": 2.5e6, "k_s2": 4.2e6, "k_t1": 5.2e6, "k_t2": 7.2e6, "c_s1": 9000.0,
      "c_s2": 9600.0, "c_t1": 920.0, "c_t2": 960.0, "a1": 0.52, "a2": 0.48, "S": 4.27}
BRIDGE = {"L": 40.0, "E": 3.2e10, "I": 0.15, "rho": 5200.0, "zeta": 0.05, "n_modes": 10}
BASE = {"vehicle": QC, "bridge": BRIDGE, "speed": 5.0, "dt": 0.004, "seed": 1}


# ---- streamed samples --------------------------------------------------------------------------
@pytest.mark.parametrize("sampler", ["mc", "sobol", "lhs"])
@pytest.mark.parametrize("chunk", [1, 7, 1000, 5000])
def test_chunks_reproduce_one_draw_bit_for_bit(sampler, chunk):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        whole = standard_normal(2345, 3, 9, sampler)
        parts = np.concatenate(list(standard_normal_chunks(2345, 3, 9, sampler, chunk)))
    assert parts.tobytes() == whole.tobytes()
    if sampler == "mc":  # and one draw is numpy's own single draw of (n, d)
        ref = np.random.default_rng([9, 2]).standard_normal((2345, 3))
        assert whole.tobytes() == ref.tobytes()


def _mcsm_all_at_once(model, sig, n, seed, batch=1000):
    """MCSM as it was before streaming: every sample drawn first, then batches."""
    z = np.random.default_rng([seed, 2]).standard_normal((n, len(sig)))
    th = {k: model.nominal[k] + sig[k] * z[:, i] for i, k in enumerate(sig)}
    acc = StreamingMoments(model.response()[0].real)
    for i in range(0, n, batch):
        acc.update(model.response({k: v[i:i + batch] for k, v in th.items()}))
    return acc


def test_streamed_mcsm_equals_the_all_at_once_mcsm_bit_for_bit():
    model = build_model(dict(BASE, dt=0.02))
    sig = {"m_s": 80.0, "E": 1.6e9}
    r = mcsm(model, sig, n=2500, seed=4)
    ref = _mcsm_all_at_once(model, sig, 2500, 4)
    for f in ("mean", "std", "mean_se", "std_se"):
        assert getattr(r, f).tobytes() == getattr(ref, f).tobytes(), f


def test_streamed_interval_mc_equals_one_draw():
    model = build_model(dict(BASE, dt=0.02))
    dy = {"m_s": 160.0, "E": 3.2e9}
    r = mcsm_interval(model, dy, n=2500, seed=4)
    u = np.random.default_rng([4, 4]).uniform(-1.0, 1.0, size=(2500, 2))
    W = model.response({k: model.nominal[k] + u[:, j] * dy[k] for j, k in enumerate(dy)})
    assert r.lower.tobytes() == W.min(0).tobytes() and r.upper.tobytes() == W.max(0).tobytes()


def test_a_negative_draw_is_refused_before_any_model_evaluation():
    class Counting:
        nominal = {"m": 1.0}
        calls = 0

        def response(self, theta=None):
            Counting.calls += 1
            return np.zeros((1, 3))

    with pytest.raises(ConfigError) as info:
        mcsm(Counting(), {"m": 0.3}, n=20_000, seed=1)  # cov 0.3: P(<= 0) = 4e-4 per draw
    assert info.value.key == "random.m.cov" and "<= 0" in info.value.rule
    assert Counting.calls == 0
    # the reported sample is the first non-positive one of the stream
    i = int(info.value.rule.split("sample ")[1].split(" ")[0])
    z = np.concatenate([b["m"] for b in gaussian_chunks({"m": 1.0}, {"m": 0.3}, 20_000, 1)])
    assert z[i] <= 0 and np.all(z[:i] > 0)
    check_gaussian_range({"m": 1.0}, {"m": 0.3}, i, 1)  # the samples before it pass


# ---- predictions --------------------------------------------------------------------------------
@pytest.mark.parametrize("vehicle, contact", [(QC, None), (HC, "axles"), (HC, "single_point")])
@pytest.mark.parametrize("speed, dt", [(5.0, 0.004), (17.0, 0.0137), (1.3, 0.05)])
def test_time_grid_size_is_the_models(vehicle, contact, speed, dt):
    veh = dict(vehicle, **({"contact": contact} if contact else {}))
    case = validate_case(dict(BASE, vehicle=veh, speed=speed, dt=dt))
    nt, t_end = limits.time_grid_size(case)
    t = build_model(case).time
    assert nt == t.size and t_end == pytest.approx(t[-1], rel=1e-12)


def test_work_is_samples_times_time_points():
    case = validate_case(dict(BASE, random={"m_s": {"cov": 0.05}}, samples={"mc": 1234}))
    nt, _ = limits.time_grid_size(case)
    work = sum(p.evaluations for p in limits.method_needs(case, "mcsm"))
    assert work == 1234 * nt


CAL = {  # quick cases of the dominant memory patterns
    "deterministic": (dict(BASE), "deterministic"),
    "rough": (dict(BASE, road={"A_r": 2e-6, "n_harmonics": 100}), "deterministic"),
    "coupled": (dict(BASE, dt=0.01, solver="coupled"), "deterministic"),
    "fe": (dict(BASE, dt=0.01, solver="coupled", bridge=dict(BRIDGE, n_elements=30)),
           "deterministic"),
    "mcsm_masses": (dict(BASE, random={"m_s": {"cov": 0.05}}, samples={"mc": 2000}), "mcsm"),
    "mcsm_bridge": (dict(BASE, random={"E": {"cov": 0.05}}, samples={"mc": 2000}), "mcsm"),
    "mcsm_lhs": (dict(BASE, random={"m_s": {"cov": 0.05}}, samples={"mc": 2000},
                      sampler="lhs"), "mcsm"),
    "rvfmm2": (dict(BASE, random={"m_s": {"cov": 0.05}, "E": {"cov": 0.05}}), "rvfmm2"),
    "vertex": (dict(BASE, vehicle=HC, interval={k: {"icr": 0.1} for k in ("m1", "m2", "E")}),
               "vertex"),
    "hsm": (dict(BASE, vehicle=HC, random={"E": {"cov": 0.05}},
                 interval={"m1": {"icr": 0.1}, "m2": {"icr": 0.1}},
                 samples={"hsm_outer": 2000, "hsm_inner": 2000}), "hsm"),
    "mcsm_interval": (dict(BASE, interval={"m_s": {"icr": 0.1}, "E": {"icr": 0.1}},
                           samples={"mc": 2000}), "mcsm_interval"),
}


@pytest.mark.parametrize("name", list(CAL))
def test_predicted_memory_is_an_upper_estimate_within_a_small_factor(name):
    """Predicted peak vs the traced peak (tracemalloc sees numpy's allocations): between 1x
    and 10x (measured 1.2x-5x when written). A first run beforehand imports what the method
    imports lazily (a module's own allocations are not the method's), then the decoupled
    solver's kept sin/cos tables are emptied so that the traced run builds them again."""
    from vbi.solvers import decoupled

    case, method = CAL[name]
    case = validate_case(dict(case, methods=[method]))
    predicted = sum(p.memory for p in limits.method_needs(case, method))
    run_method(case, method)
    decoupled._TRIG_CACHE.clear()
    tracemalloc.start()
    try:
        run_method(case, method)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak <= predicted <= 10 * peak, (predicted / 1e6, peak / 1e6)


def test_budget_parsing(monkeypatch):
    for text, value in (("8G", 8 * 2**30), ("500M", 500 * 2**20), ("1.5GiB", int(1.5 * 2**30)),
                        ("123", 123), ("2k", 2048)):
        monkeypatch.setenv("VBI_MEMORY_BUDGET", text)
        assert limits.memory_budget()[0] == value
    monkeypatch.setenv("VBI_MEMORY_BUDGET", "25%")
    assert limits.memory_budget()[0] == pytest.approx(0.25 * limits.physical_memory(), rel=1e-9)
    monkeypatch.delenv("VBI_MEMORY_BUDGET")
    assert limits.memory_budget()[0] == int(0.5 * limits.physical_memory())
    monkeypatch.setenv("VBI_MAX_EVALUATIONS", "0")
    with pytest.raises(ConfigError, match="VBI_MAX_EVALUATIONS: must be > 0"):
        limits.max_evaluations()


def test_a_registered_estimator_is_used(monkeypatch):
    case = validate_case(dict(BASE, random={"m_s": {"cov": 0.05}}))
    monkeypatch.setitem(limits.ESTIMATORS, "mcsm",
                        lambda c, d, s: [limits.Need("samples.mc", memory=1e30, what="test")])
    with pytest.raises(ConfigError) as info:
        limits.check_method(case, "mcsm")
    assert info.value.key == "case.samples.mc" and "test" in info.value.rule


def test_shipped_configs_fit_and_do_not_warn():
    """The thesis config and the quick overlay: no refusal, no warning (the Newmark rule
    judges the contributing modes, not mode 10 whose period is ~1.2 ms at dt = 1 ms)."""
    from pathlib import Path

    from vbi.config import ConfigWarning, load_configfiles, validate_config

    root = Path(__file__).resolve().parents[1]
    with warnings.catch_warnings():
        warnings.simplefilter("error", ConfigWarning)
        for files in (["config.yaml"], ["config.yaml", "quick.yaml"],
                      ["config.yaml", "examples/chapter5_hsm_24x2000.yaml"],
                      ["config.yaml", "examples/speed_sweep.yaml"]):
            validate_config(load_configfiles([root / "config" / f for f in files]))
