"""Draw one Chapter 3 figure from its cases' NetCDF files (rule ``chapter3_figure``).

``params.spec``: ``{name, kind, title, cases: {id: {label, contact, param, icr, group}},
thesis_midpoint}``; ``kind`` is one of

* ``midpoint`` (Fig 3.3): the nominal (midpoint) response and the midpoint at the two
  evaluation times vs ICR, by IAM (the nominal, Eq 3.5) and by the vertex method
  ((lower + upper) / 2 of the exact range);
* ``width`` (Fig 3.4): the interval width vs ICR, (a) vehicle and (b) bridge parameters;
  "interval width" is the half-width ``dW = (upper - lower) / 2`` of Eqs 3.1b and 3.6;
* ``mc`` (Fig 3.5): IAM vs uniform Monte Carlo (and the vertex method) over time;
* ``convergence`` (Figs 3.6-3.12): LHNPSO best bound per iteration at the two times;
* ``bounds_vs_icr`` (Fig 3.13): bounds by IAM and LHNPSO vs ICR, relative to the midpoint,
  with the thesis's Tables 3.4-3.10 relative to its printed midpoint.

Evaluation rules (a) nominal peak and (b) nominal = 6.03800e-3 m: see chapter3_solve.py.
Deflections in mm, positive downward.

Outside Snakemake (SPEC.json holds what the rule passes as ``params.spec``)::

    python workflow/scripts/chapter3_figure.py SPEC.json out.png out.pdf NC...
"""


import numpy as np
from wfutil import figure_script_entry, load_results

from vbi.plotting import MM, new_figure, save_figure
from vbi.report import thesis_bounds

TIME = "time t since the vehicle entered the bridge (s)"
ICR = "ICR = half-width / midpoint"
PARAM_COLOURS = {"m1": "tab:blue", "m2": "tab:orange", "m_v": "tab:green", "rho": "tab:red",
                 "E": "tab:purple", "I": "tab:brown", "all": "black"}
PARAM_NAMES = {"m1": "m1", "m2": "m2", "m_v": "m_v", "rho": "rho", "E": "E", "I": "I",
               "all": "all six"}
THESIS_TABLE = {"m1": "3.4", "m2": "3.5", "m_v": "3.6", "rho": "3.7", "E": "3.8", "I": "3.9",
                "all": "3.10"}
VEHICLE = ("m1", "m2", "m_v")
BRIDGE = ("rho", "E", "I")
RULE_TEXT = {"a": "rule (a): nominal peak", "b": "rule (b): nominal = 6.038e-3 m"}


def _legend(fig, ax, ncols=3):
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=ncols, frameon=False)


def _k(ds, t):
    return int(np.argmin(np.abs(ds["time"].values - t)))


def _rule_time(ds, rule):
    return float(ds.attrs[f"rule_{rule}_time_s"])


def _by_param(spec, results):
    """``{param: [(icr, {method: ds}), ...]}`` sorted by ICR."""
    out = {}
    for c, info in spec["cases"].items():
        out.setdefault(info["param"], []).append((float(info["icr"]), results[c]))
    return {p: sorted(v, key=lambda x: x[0]) for p, v in out.items()}


def draw_midpoint(spec, results):
    groups = _by_param(spec, results)
    fig, axes = new_figure(1, 3, width=10.0, height=3.6)
    any_ds = next(iter(groups.values()))[0][1]["iam"]
    t = any_ds["time"].values
    ax = axes[0]
    ax.plot(t, MM * any_ds["midpoint"].values, color="black", lw=1.3,
            label="midpoint W^c(t) = nominal response (IAM, Eq 3.5)")
    for rule, ls in (("a", "--"), ("b", ":")):
        tr = _rule_time(any_ds, rule)
        ax.axvline(tr, color="grey", ls=ls, lw=0.9, label=f"{RULE_TEXT[rule]}, t = {tr:.3f} s")
    ax.axhline(MM * spec["thesis_midpoint"], color="tab:red", lw=0.8, ls="-.",
               label="thesis's printed midpoint 6.038e-3 m")
    ax.set(xlabel=TIME, ylabel="midpoint of deflection (mm, + down)", xlim=(t[0], t[-1]))
    ax.set_title("(a) midpoint over time", fontsize=9, loc="left")
    for ax, rule, tag in ((axes[1], "a", "(b)"), (axes[2], "b", "(c)")):
        for p, rows in groups.items():
            icr = [0.0] + [r[0] for r in rows]
            ds0 = rows[0][1]["iam"]
            w0 = float(ds0["midpoint"].values[_k(ds0, _rule_time(ds0, rule))])
            vm = [w0]
            for _, r in rows:
                v = r["vertex"]
                k = _k(v, _rule_time(r["iam"], rule))
                vm.append(0.5 * (float(v["lower"].values[k]) + float(v["upper"].values[k])))
            ax.plot(icr, MM * np.array(vm), "o-", ms=3, color=PARAM_COLOURS[p], lw=1.0,
                    label=f"vertex (exact range), {PARAM_NAMES[p]}")
        ax.axhline(MM * w0, color="black", lw=1.3, label="IAM midpoint (= nominal, any ICR)")
        ax.set(xlabel=ICR, ylabel="midpoint (mm, + down)", xlim=(0, None))
        ax.set_title(f"{tag} at {RULE_TEXT[rule]}", fontsize=9, loc="left")
    h1, l1 = axes[0].get_legend_handles_labels()
    h2, l2 = axes[1].get_legend_handles_labels()
    fig.legend(h1 + h2, l1 + l2, loc="outside lower center", ncols=3, frameon=False)
    return fig


def _thesis_halfwidth(p):
    th = thesis_bounds(THESIS_TABLE[p])
    icr = sorted(th)
    return icr, [0.5 * (th[i]["IAM"]["upper"] - th[i]["IAM"]["lower"]) for i in icr]


def draw_width(spec, results):
    groups = _by_param(spec, results)
    fig, axes = new_figure(2, 2, width=8.6, height=6.4)
    for row, (params, tag) in enumerate(((VEHICLE, "(a) vehicle parameters"),
                                         (BRIDGE, "(b) bridge parameters"))):
        for col, rule in enumerate(("a", "b")):
            ax = axes[row, col]
            for p in params:
                if p not in groups:
                    continue
                rows = groups[p]
                icr = [0.0] + [r[0] for r in rows]
                iam, vert = [0.0], [0.0]
                for _, r in rows:
                    tr = _rule_time(r["iam"], rule)
                    k = _k(r["iam"], tr)
                    iam.append(float(r["iam"]["upper"].values[k] - r["iam"]["midpoint"].values[k]))
                    kv = _k(r["vertex"], tr)
                    vert.append(0.5 * float(r["vertex"]["upper"].values[kv]
                                            - r["vertex"]["lower"].values[kv]))
                c = PARAM_COLOURS[p]
                ax.plot(icr, MM * np.array(iam), "-", color=c, lw=1.4, label=f"IAM, {p}")
                ax.plot(icr, MM * np.array(vert), "o", color=c, ms=3.5, mfc="none",
                        label=f"vertex (exact), {p}")
                if rule == "b":
                    ti, tw = _thesis_halfwidth(p)
                    ax.plot(ti, MM * np.array(tw), "x", color=c, ms=5,
                            label=f"thesis Table {THESIS_TABLE[p]} (IAM), {p}")
            ax.set(xlabel=ICR, ylabel="interval width dW = (upper - lower)/2 (mm)",
                   xlim=(0, None))
            ax.set_ylim(bottom=0)
            ax.set_title(f"{tag}, {RULE_TEXT[rule]}", fontsize=9, loc="left")
            if col == 1:
                ax.legend(fontsize=7, ncols=1, loc="upper left")
    return fig


def draw_mc(spec, results):
    (case,) = spec["cases"]
    r = results[case]
    iam, mc, vert, pso = r["iam"], r["mcsm_interval"], r["vertex"], r["lhnpso"]
    t = iam["time"].values
    fig, (ax, ax2) = new_figure(2, 1, width=7.0, height=6.0, sharex=True)
    ax.plot(t, MM * iam["midpoint"].values, color="black", lw=1.0, label="midpoint (nominal)")
    for b in ("lower", "upper"):
        ax.plot(t, MM * iam[b].values, color="tab:blue", lw=1.5,
                label="IAM (Eqs 3.7-3.8)" if b == "lower" else None)
        ax.plot(t, MM * mc[b].values, color="tab:orange", lw=1.0, ls="--",
                label=f"MCSM ({int(mc.attrs['samples_mc'])} samples)"
                if b == "lower" else None)
        ax.plot(t, MM * vert[b].values, color="tab:green", lw=0.9, ls=":",
                label=f"vertex ({2 ** len(vert.attrs['interval'].split(','))} corners)"
                if b == "lower" else None)
        ax.plot(pso["time"].values, MM * pso[b].values, "k^" if b == "upper" else "kv", ms=5,
                label=f"LHNPSO {b} bound (rule times)")
    ax.set(ylabel="deflection bounds (mm, + down)", xlim=(t[0], t[-1]))
    ax.set_title(f"(a) bounds, {spec['cases'][case]['label']}", fontsize=9, loc="left")
    for b, ls in (("lower", "-"), ("upper", "--")):
        ax2.plot(t, MM * (iam[b].values - mc[b].values), color="tab:blue", lw=1.0, ls=ls,
                 label=f"IAM - MCSM, {b}")
        ax2.plot(t, MM * (vert[b].values - mc[b].values), color="tab:green", lw=1.0, ls=ls,
                 label=f"vertex - MCSM, {b}")
    ax2.axhline(0, color="black", lw=0.6)
    ax2.set(xlabel=TIME, ylabel="difference from MCSM (mm)")
    ax2.set_title("(b) IAM and vertex bounds minus the Monte Carlo bounds", fontsize=9,
                  loc="left")
    ax.legend(loc="upper left", fontsize=7, ncols=2)
    ax2.legend(loc="lower left", fontsize=7, ncols=2)
    return fig


def draw_convergence(spec, results):
    (case,) = spec["cases"]
    r = results[case]
    pso, iam, vert = r["lhnpso"], r["iam"], r["vertex"]
    fig, axes = new_figure(2, 2, width=8.6, height=5.8, sharex=True)
    it = pso["iteration"].values
    for col, rule in enumerate(("a", "b")):
        tr = _rule_time(iam, rule)
        kp = _k(pso, tr)
        for row, (b, tag) in enumerate((("lower", "(a) lower bound"),
                                        ("upper", "(b) upper bound"))):
            ax = axes[row, col]
            ax.plot(it, MM * pso[f"history_{b}"].values[:, kp], color="tab:blue", lw=1.4,
                    label=f"LHNPSO best so far ({int(pso.attrs['pso_particles'])} particles x "
                          f"{int(pso.attrs['pso_iterations'])} iterations)")
            ax.axhline(MM * float(iam[b].values[_k(iam, tr)]), color="tab:orange", ls="--",
                       lw=1.0, label="IAM")
            ax.axhline(MM * float(vert[b].values[_k(vert, tr)]), color="tab:green", ls=":",
                       lw=1.2, label="vertex method")
            ax.set_title(f"{tag}, rule ({rule}), t = {tr:.3f} s", fontsize=9, loc="left")
            ax.set_ylabel("deflection (mm, + down)")
            if row == 1:
                ax.set_xlabel("iteration")
    _legend(fig, axes[0, 0])
    return fig


def draw_bounds_vs_icr(spec, results):
    groups = _by_param(spec, results)
    order = [p for p in ("m1", "m2", "m_v", "rho", "E", "I", "all") if p in groups]
    fig, axes = new_figure(4, 2, width=8.6, height=11.0)
    axes = axes.ravel()
    mid = spec["thesis_midpoint"]
    for i, p in enumerate(order):
        ax = axes[i]
        rows = groups[p]
        icr = [r[0] for r in rows]
        for rule, c in (("a", "tab:blue"), ("b", "tab:red")):
            for b in ("lower", "upper"):
                iam, pso = [], []
                for _, r in rows:
                    tr = _rule_time(r["iam"], rule)
                    k = _k(r["iam"], tr)
                    m = float(r["iam"]["midpoint"].values[k])
                    iam.append(100 * (float(r["iam"][b].values[k]) - m) / m)
                    pso.append(100 * (float(r["lhnpso"][b].values[_k(r["lhnpso"], tr)]) - m)
                               / m)
                first = b == "lower"
                ax.plot(icr, iam, "-", color=c, lw=1.3,
                        label=f"IAM, {RULE_TEXT[rule]}" if first else None)
                ax.plot(icr, pso, "o", color=c, ms=3.5, mfc="none",
                        label=f"LHNPSO, {RULE_TEXT[rule]}" if first else None)
        th = thesis_bounds(THESIS_TABLE[p])
        ti = sorted(th)
        for b in ("lower", "upper"):
            first = b == "lower"
            ax.plot(ti, [100 * (th[x]["IAM"][b] - mid) / mid for x in ti], "k+", ms=6,
                    label="thesis IAM (relative to 6.038e-3 m)" if first else None)
            ax.plot(ti, [100 * (th[x]["LHNPSO"][b] - mid) / mid for x in ti], "kx", ms=5,
                    label="thesis PSO" if first else None)
        ax.axhline(0, color="grey", lw=0.6)
        ax.set_title(f"({'abcdefg'[i]}) ICR of {PARAM_NAMES[p]}", fontsize=9, loc="left")
        ax.set(xlabel=ICR if i >= len(order) - 2 else None,
               ylabel="(bound - midpoint) / midpoint (%)")
    for ax in axes[len(order):]:
        ax.set_visible(False)
    handles, labels = axes[0].get_legend_handles_labels()
    if len(order) < len(axes):
        axes[-1].set_visible(True)
        axes[-1].axis("off")
        axes[-1].legend(handles, labels, loc="center", fontsize=8, frameon=False)
    else:
        fig.legend(handles, labels, loc="outside lower center", ncols=3, frameon=False)
    return fig


DRAW = {
    "midpoint": draw_midpoint,
    "width": draw_width,
    "mc": draw_mc,
    "convergence": draw_convergence,
    "bounds_vs_icr": draw_bounds_vs_icr,
}


def make_figure(spec: dict, input_paths, png, pdf) -> None:
    fig = DRAW[spec["kind"]](spec, load_results(input_paths))
    fig.suptitle(spec["title"], fontsize=9)
    save_figure(fig, png, pdf, title=spec["title"])


figure_script_entry(globals(), make_figure, "chapter3_figure")
