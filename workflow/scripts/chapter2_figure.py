"""Draw one Chapter 2 figure from the cases' NetCDF files (rule ``chapter2_figure``).

``params.spec``: ``{name, kind, cases, title, labels, references, panels?}``; ``kind`` is one of
``deterministic`` (Figs 2.3, 2.4, 2.10, 2.11), ``std`` (2.5-2.9, 2.13), ``std_panels`` (2.12),
``mean`` (2.14), ``contact_force`` (2.15), ``mean_roads`` (2.16, 2.17), ``std_roads`` (2.18).
Deflections are positive downward, in mm.

Outside Snakemake (debugging; SPEC.json holds what the rule passes as ``params.spec``)::

    python workflow/scripts/chapter2_figure.py SPEC.json out.png out.pdf NC...
"""

from pathlib import Path

import numpy as np
from wfutil import figure_script_entry, load_results

from vbi.plotting import MM, STYLE, new_figure, plot_method_lines, save_figure

DEFL = "midspan deflection (mm, + down)"
STD = "std of midspan deflection (mm)"
MEAN = "mean midspan deflection (mm, + down)"
TIME = "time t since the vehicle entered the bridge (s)"
ROAD_COLOURS = {"smooth": "tab:blue", "rough": "tab:red"}


def _legend(fig, ax, ncols=2):
    """One legend below the axes (never over the curves)."""
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=ncols, frameon=False)


def _n_mc(ds) -> int:
    return int(ds.attrs.get("samples_mc", 0))


def _midspan_time(ds) -> float:
    return float(ds.attrs["x"]) / float(ds.attrs["speed"])


def _ref(results, spec, case):
    return results[case][Path(spec["references"][case]).stem]


def _random_curves(ax, res, quantity, *, legend=True, band=True):
    """RVFMM (1st, 2nd order) and MCSM (with a +-2 SE band) of ``quantity`` (mean or std)."""
    curves = {}
    mc = res["mcsm"]
    t = mc["time"].values
    se = mc[f"{quantity}_se"].values
    b = (mc[quantity].values - 2 * se, mc[quantity].values + 2 * se) if band else None
    curves[f"MCSM (n = {_n_mc(mc)})"] = ("mcsm", mc[quantity].values)
    curves["RVFMM, 1st order"] = ("rvfmm", res["rvfmm"][quantity].values)
    if "rvfmm2" in res:
        curves["RVFMM, 2nd order"] = ("rvfmm2", res["rvfmm2"][quantity].values)
    plot_method_lines(ax, t, curves, band=b, band_label="MCSM ± 2 SE" if band else None)
    ax.set_xlim(t[0], t[-1])
    if legend:
        _legend(ax.figure, ax)


def draw_deterministic(spec, results):
    (case,) = spec["cases"]
    dec = _ref(results, spec, case)
    cpl = results[case]["deterministic_coupled"]
    fig, ax = new_figure()
    t = dec["time"].values
    w = dec["deflection"].values
    ax.plot(t, MM * w, label="decoupled moving load (thesis model)", **STYLE["deterministic"])
    ax.plot(cpl["time"].values, MM * cpl["deflection"].values,
            label="coupled vehicle-bridge interaction", **STYLE["coupled"])
    k = int(np.argmax(w))
    ax.plot(t[k], MM * w[k], "o", color="black", ms=4,
            label=f"max {MM * w[k]:.3f} mm at t = {t[k]:.2f} s")
    ax.axvline(_midspan_time(dec), color="grey", lw=0.8, ls="-.",
               label=f"vehicle at midspan (t = {_midspan_time(dec):.2f} s)")
    ax.set(xlabel=TIME, ylabel=DEFL, xlim=(t[0], t[-1]))
    _legend(fig, ax)
    return fig


def draw_std(spec, results):
    (case,) = spec["cases"]
    fig, ax = new_figure()
    _random_curves(ax, results[case], "std")
    ax.set(xlabel=TIME, ylabel=STD)
    ax.set_ylim(bottom=0)
    return fig


def draw_mean(spec, results):
    (case,) = spec["cases"]
    fig, ax = new_figure()
    _random_curves(ax, results[case], "mean")
    ax.set(xlabel=TIME, ylabel=MEAN)
    return fig


def draw_std_panels(spec, results):
    n = len(spec["cases"])
    fig, axes = new_figure((n + 1) // 2, 2, width=8.0, height=2.3 * ((n + 1) // 2), sharex=True)
    axes = np.atleast_1d(axes).ravel()
    for i, (case, panel) in enumerate(zip(spec["cases"], spec["panels"], strict=True)):
        ax = axes[i]
        _random_curves(ax, results[case], "std", legend=(i == 0))
        ax.set_title(panel, fontsize=9, loc="left")
        ax.set_ylabel("std (mm)")
        ax.set_ylim(bottom=0)
    for ax in axes[n:]:
        ax.set_visible(False)
    for ax in axes[-2:]:
        ax.set_xlabel("t (s)")
    return fig


def _weight(spec, case) -> float:
    """Static weight of the vehicle, N (vbi.vehicles, g = 9.81 m/s^2)."""
    from vbi.vehicles import get_vehicle

    veh = dict(spec["vehicles"][case])
    model = veh.pop("model")
    veh.pop("contact", None)
    return float(get_vehicle(model).total_weight(veh))


def draw_contact_force(spec, results):
    (case,) = spec["cases"]
    dec = _ref(results, spec, case)
    cpl = results[case]["deterministic_coupled"]
    weight = _weight(spec, case)
    fig, (ax, ax2) = new_figure(2, 1, height=5.2, sharex=True)
    t = dec["time"].values
    tc = cpl["time"].values
    ax.plot(t, dec["contact_force"].values[0] / 1e3,
            label="Eq 2.32: (m_s + m_u) g + k_t r + c_t dr/dt (decoupled)", **STYLE["rvfmm"])
    for a in (ax, ax2):
        a.plot(tc, cpl["contact_force"].values[0] / 1e3, label="coupled VBI tyre force",
               color="tab:red", lw=0.9)
        a.axhline(weight / 1e3, color="grey", lw=0.8, ls=":",
                  label=f"static weight (m_s + m_u) g = {weight / 1e3:.2f} kN")
    ax.set(ylabel="force on deck (kN, + down)", xlim=(t[0], t[-1]))
    ax.set_title("Eq 2.32 force of the decoupled model vs the coupled tyre force", fontsize=9,
                 loc="left")
    ax2.set(xlabel=TIME, ylabel="force on deck (kN, + down)")
    ax2.set_title("coupled tyre force alone (zoom)", fontsize=9, loc="left")
    _legend(fig, ax, ncols=1)
    return fig


def _draw_roads(spec, results, quantity, ylabel):
    fig, ax = new_figure(width=7.0, height=4.4)
    for case in spec["cases"]:
        road = "rough" if case.endswith("rough") else "smooth"
        res = results[case]
        col = ROAD_COLOURS[road]
        mc = res["mcsm"]
        t = mc["time"].values
        se = mc[f"{quantity}_se"].values
        y = mc[quantity].values
        ax.fill_between(t, MM * (y - 2 * se), MM * (y + 2 * se), color=col, alpha=0.2, lw=0)
        ax.plot(t, MM * res["rvfmm"][quantity].values, color=col, lw=1.5,
                label=f"{road}: RVFMM (1st order)")
        ax.plot(t, MM * y, color=col, lw=1.0, ls="--",
                label=f"{road}: MCSM (n = {_n_mc(mc)}) ± 2 SE")
        if quantity == "mean" and "deterministic_coupled" in res:
            cpl = res["deterministic_coupled"]
            ax.plot(cpl["time"].values, MM * cpl["deflection"].values, color=col, lw=0.8,
                    ls=":", label=f"{road}: coupled VBI, nominal")
    ax.set(xlabel=TIME, ylabel=ylabel, xlim=(t[0], t[-1]))
    if quantity == "std":
        ax.set_ylim(bottom=0)
    _legend(fig, ax)
    return fig


def draw_mean_roads(spec, results):
    return _draw_roads(spec, results, "mean", MEAN)


def draw_std_roads(spec, results):
    return _draw_roads(spec, results, "std", STD)


DRAW = {
    "deterministic": draw_deterministic,
    "std": draw_std,
    "mean": draw_mean,
    "std_panels": draw_std_panels,
    "contact_force": draw_contact_force,
    "mean_roads": draw_mean_roads,
    "std_roads": draw_std_roads,
}


def make_figure(spec: dict, input_paths, png, pdf) -> None:
    results = load_results(input_paths)
    fig = DRAW[spec["kind"]](spec, results)
    fig.suptitle(spec["title"], fontsize=9)
    save_figure(fig, png, pdf, title=spec["title"])


figure_script_entry(globals(), make_figure, "chapter2_figure")
