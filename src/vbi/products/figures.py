"""Figure products (PNG + PDF, deterministic metadata, :mod:`vbi.plotting`).

Lengths are drawn in millimetres (deflection positive downward), other quantities in the
units their files give; every axis names its quantity and unit.
"""

from __future__ import annotations

import math

import numpy as np

from vbi.plotting import new_figure, save_figure
from vbi.products._data import Results, label_of, values

TIME = "time since the first axle entered the span (s)"
#: line styles per method, shared by every figure
STYLE = {"deterministic": dict(color="black", lw=1.4, ls="-"),
         "coupled": dict(color="tab:red", lw=1.1, ls="--"),
         "rvfmm": dict(color="tab:blue", lw=1.6, ls="-"),
         "rvfmm2": dict(color="tab:green", lw=1.2, ls=":"),
         "mcsm": dict(color="tab:orange", lw=1.1, ls="--")}
CYCLE = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown",
         "tab:pink", "tab:gray", "tab:olive", "tab:cyan"]


def _scale(ds, var) -> tuple[float, str]:
    """Display factor and unit of a variable (metres -> mm)."""
    src = "deflection" if var not in ds else var
    units = ds[src].attrs.get("units", "") if src in ds else ""
    return (1e3, "mm") if units == "m" else (1e-3, "kN") if units == "N" else (1.0, units)


def _style(output, i):
    from vbi.tasks import parse_output

    method, variants = parse_output(output)
    key = "coupled" if "coupled" in variants else method
    return dict(STYLE.get(key, dict(color=CYCLE[i % len(CYCLE)], lw=1.2, ls="-")))


def _legend(fig, ax, ncols=2):
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="outside lower center", ncols=ncols, frameon=False)


def _grid(n, width=6.4, height=4.0):
    if n == 1:
        fig, ax = new_figure(width=width, height=height)
        return fig, [ax]
    rows = (n + 1) // 2
    fig, axes = new_figure(rows, 2, width=8.0, height=2.4 * rows + 0.6, sharex=True)
    axes = list(np.atleast_1d(axes).ravel())
    for ax in axes[n:]:
        ax.set_visible(False)
    return fig, axes[:n]


def _save(fig, spec, out):
    fig.suptitle(spec["title"], fontsize=9)
    save_figure(fig, out["png"], out.get("pdf"), title=spec["title"])


def render_histories(spec, paths, out, vbi_version) -> None:
    res = Results(paths)
    cases = spec["cases"]
    groups = [cases] if spec["overlay"] else [[c] for c in cases]
    fig, axes = _grid(len(groups))
    for gi, (ax, group) in enumerate(zip(axes, groups, strict=True)):
        for ci, case in enumerate(group):
            for li, line in enumerate(spec["lines"]):
                ds = res.file(spec, case, line["output"])
                var = line.get("var", spec["var"])
                f, unit = _scale(ds, var)
                t = ds["time"].values
                y = values(ds, var, line.get("select") or spec.get("select"))
                st = _style(line["output"], li)
                if spec["overlay"]:
                    st["color"] = CYCLE[ci % len(CYCLE)]
                name = line.get("label") or label_of(line["output"])
                if spec["overlay"]:
                    name = f"{spec['info'][case]['label']}: {name}"
                if f"{var}_se" in ds and spec.get("band", True):
                    se = values(ds, f"{var}_se")
                    ax.fill_between(t, f * (y - 2 * se), f * (y + 2 * se), color=st["color"],
                                    alpha=0.2, lw=0)
                    name += f" (n = {ds.attrs.get('samples_mc', '?')}) ± 2 SE"
                ax.plot(t, f * y, label=name, **st)
                if spec.get("marker") == "peak" and li == 0:
                    k = int(np.argmax(np.abs(y)))
                    ax.plot(t[k], f * y[k], "o", color="black", ms=4,
                            label=f"peak {f * y[k]:.4g} {unit} at t = {t[k]:.2f} s")
            ax.set_xlim(t[0], t[-1])
        ylabel = spec.get("ylabel") or f"{spec['var']} ({unit})"
        ax.set(ylabel=ylabel)
        if spec.get("panels"):
            ax.set_title(spec["panels"][gi], fontsize=9, loc="left")
        if spec["var"] in ("std", "std_se"):
            ax.set_ylim(bottom=0)
    axes[-1].set_xlabel(TIME)
    if len(axes) > 1:
        axes[-2].set_xlabel(TIME)
    _legend(fig, axes[0])
    _save(fig, spec, out)


def _bound_vars(quantity):
    return ("lower", "upper") if quantity == "value" else (f"{quantity}_lower",
                                                            f"{quantity}_upper")


def render_envelopes(spec, paths, out, vbi_version) -> None:
    res = Results(paths)
    lo_v, hi_v = _bound_vars(spec["quantity"])
    fig, axes = _grid(len(spec["cases"]))
    for i, (ax, case) in enumerate(zip(axes, spec["cases"], strict=True)):
        for j, o in enumerate(spec["outputs"]):
            ds = res.file(spec, case, o)
            t = ds["time"].values
            f, unit = _scale(ds, lo_v)
            lo, hi = values(ds, lo_v), values(ds, hi_v)
            colour = CYCLE[j % len(CYCLE)]
            if j == 0:
                ax.fill_between(t, f * lo, f * hi, color=colour, alpha=0.25, lw=0,
                                label=f"{label_of(o)} bounds")
            else:
                marker = "o" if t.size < 50 else None
                ax.plot(t, f * lo, marker=marker, color=colour, lw=1.0, ms=3, ls="--",
                        label=f"{label_of(o)} lower / upper")
                ax.plot(t, f * hi, marker=marker, color=colour, lw=1.0, ms=3, ls="--")
        if spec.get("nominal"):
            ds = res.file(spec, case, spec["nominal"])
            var = str(ds.attrs.get("quantity", "deflection"))
            f, _ = _scale(ds, var)
            ax.plot(ds["time"].values, f * values(ds, var), color="black", lw=0.8,
                    label="nominal response")
        title = (spec["panels"][i] if spec.get("panels") else spec["info"][case]["label"])
        ax.set_title(title, fontsize=8, loc="left")
        ax.set_ylabel(spec.get("ylabel") or f"{spec['quantity']} ({unit})")
        ax.set_xlim(t[0], t[-1])
    axes[-1].set_xlabel(TIME)
    if len(axes) > 1:
        axes[-2].set_xlabel(TIME)
    _legend(fig, axes[0])
    _save(fig, spec, out)


def render_convergence(spec, paths, out, vbi_version) -> None:
    res = Results(paths)
    fig, axes = _grid(len(spec["cases"]))
    for ax, case in zip(axes, spec["cases"], strict=True):
        ds = res.file(spec, case, spec["output"])
        f, unit = _scale(ds, "lower")
        it = ds["iteration"].values
        for k, t in enumerate(ds["time"].values):
            for b, ls in (("lower", "-"), ("upper", "--")):
                ax.plot(it, f * ds[f"history_{b}"].values[:, k], color=CYCLE[k % len(CYCLE)],
                        ls=ls, lw=1.0, label=f"LHNPSO {b}, t = {t:.3f} s")
        for j, ref in enumerate(spec["references"]):
            rd = res.file(spec, case, ref)
            for t in ds["time"].values:
                k = int(np.argmin(np.abs(rd["time"].values - t)))
                for b in ("lower", "upper"):
                    ax.axhline(f * float(rd[b].values[k]), color="grey", lw=0.7,
                               ls=(":", "-.")[j % 2],
                               label=f"{label_of(ref)} bounds" if b == "lower" else None)
        ax.set(xlabel="iteration", ylabel=f"best bound ({unit})")
        ax.set_title(spec["info"][case]["label"], fontsize=8, loc="left")
    _legend(fig, axes[0])
    _save(fig, spec, out)


def render_sweep(spec, paths, out, vbi_version) -> None:
    from vbi.products.tables import sweep_rows, y_label

    rows = sweep_rows(spec, Results(paths))
    fig, ax = new_figure(width=6.4, height=4.4)
    for gi, g in enumerate(spec["cases"]):
        for i, y in enumerate(spec["y"]):
            pts = [(r["x"], r["value"]) for r in rows if r["group"] == g and r["y"] == i]
            xs = [p[0] for p in pts]
            numeric = all(isinstance(x, int | float) for x in xs)
            vals = np.array([p[1] for p in pts])
            scale = 1e3 if y.get("reduce") != "daf" and y.get("unit") == "m" else 1.0
            label = f"{g}: {y_label(y)}" if len(spec["cases"]) > 1 else y_label(y)
            colour = CYCLE[(gi * len(spec["y"]) + i) % len(CYCLE)]
            ax.plot(xs if numeric else range(len(xs)), scale * vals, "o-", color=colour,
                    lw=1.2, ms=3, label=label)
            if not numeric:
                ax.set_xticks(range(len(xs)), [str(x) for x in xs])
    ax.set(xlabel=spec.get("xlabel") or rows[0]["along"],
           ylabel=spec.get("ylabel") or "value (mm)")
    if spec.get("logy"):
        ax.set_yscale("log")
    if all(math.isfinite(r["value"]) for r in rows):
        _legend(fig, ax, ncols=1 if len(spec["cases"]) * len(spec["y"]) > 6 else 2)
    _save(fig, spec, out)


def render_sobol_bars(spec, paths, out, vbi_version) -> None:
    """Sobol indices per parameter (S1, ST, 95 % bootstrap intervals as error bars), for a
    scalar QoI or at ``time`` along the history; with ``shares``, the first-order variance
    shares ``std_contribution^2 / std^2`` of that (RVFMM) output beside them."""
    from vbi.products._data import at, rule_time

    res = Results(paths)
    fig, axes = _grid(len(spec["cases"]), height=3.6)
    for ax, case in zip(axes, spec["cases"], strict=True):
        ds = res.file(spec, case, spec["output"])
        names = [str(n) for n in ds["parameter"].values]
        x = np.arange(len(names))

        def pick(var, ds=ds, names=names):
            da = ds[var]
            if "time" in da.dims:
                t = rule_time(ds, spec.get("time", "peak"))
                k = int(np.argmin(np.abs(ds["time"].values - t)))
                da = da.isel(time=k)
            return np.asarray(da.values, float).reshape(len(names), -1)[:, 0]

        width = 0.27 if spec.get("shares") else 0.38
        for j, (idx, colour) in enumerate((("S1", "tab:blue"), ("ST", "tab:orange"))):
            val, lo, hi = pick(idx), pick(f"{idx}_low"), pick(f"{idx}_high")
            ax.bar(x + (j - 0.5) * width, val, width, color=colour, label=f"{idx} (95 % interval)",
                   yerr=[np.maximum(val - lo, 0), np.maximum(hi - val, 0)], capsize=3)
        if spec.get("shares"):
            sh = res.file(spec, case, spec["shares"])
            t = rule_time(ds, spec.get("time", "peak")) if "time" in sh.dims else None
            contrib, std = sh["std_contribution"], sh["std"]
            if t is not None:
                contrib = contrib.sel(time=t, method="nearest")
                std = float(at(sh, "std", t))
            else:
                std = float(np.ravel(std.values)[0])
            share = {str(p): float(v) ** 2 / std**2 for p, v in
                     zip(sh["parameter"].values, np.ravel(contrib.values), strict=True)}
            ax.bar(x + 1.5 * width, [share.get(n, np.nan) for n in names], width,
                   color="tab:green", label="first-order variance share (RVFMM)")
        ax.set_xticks(x, names)
        ax.set_ylim(0, 1.05)
        ax.set(ylabel="Sobol index (-)")
        ax.set_title(spec["info"][case]["label"], fontsize=8, loc="left")
    _legend(fig, axes[0])
    _save(fig, spec, out)


def render_exceedance(spec, paths, out, vbi_version) -> None:
    """Exceedance curves ``1 - CDF`` of a QoI from a p-box (``cdf_lower``, ``cdf_upper`` over
    ``level``): the band between them, the limit and ``[pf_lower, pf_upper]`` marked."""
    res = Results(paths)
    fig, axes = _grid(len(spec["cases"]), height=3.8)
    for ax, case in zip(axes, spec["cases"], strict=True):
        ds = res.file(spec, case, spec["output"])
        level = ds["level"].values
        lo, hi = 1.0 - ds["cdf_upper"].values, 1.0 - ds["cdf_lower"].values
        ax.fill_between(level, lo, hi, color="tab:blue", alpha=0.3, step="post",
                        label="P(QoI > level): bounds over the interval box")
        limit = ds.attrs.get("limit")
        if limit is not None:
            ax.axvline(float(limit), color="black", lw=0.8, ls="--", label=f"limit {limit:.4g}")
            ax.plot([limit, limit], [float(ds["pf_lower"]), float(ds["pf_upper"])], "o-",
                    color="tab:red", ms=4, label="[pf_lower, pf_upper]")
        for j, ref in enumerate(spec.get("references") or []):
            rd = res.file(spec, case, ref)
            if "pf" in rd:
                ax.plot([limit], [float(rd["pf"])], "s", color=CYCLE[(j + 2) % len(CYCLE)],
                        label=f"{label_of(ref)} pf")
        if spec.get("logy"):
            ax.set_yscale("log")
        ax.set(xlabel=spec.get("xlabel") or ds.attrs.get("qoi", "QoI"),
               ylabel="exceedance probability")
        ax.set_title(spec["info"][case]["label"], fontsize=8, loc="left")
    _legend(fig, axes[0], ncols=1)
    _save(fig, spec, out)
