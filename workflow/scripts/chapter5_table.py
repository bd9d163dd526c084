"""Tables 5.3 (bounds of the mean) and 5.4-5.10 (bounds of the std) of the midspan deflection at
the thesis's times, ours vs the thesis (rule ``chapter5_table``).

Per time and bound: our RIPM (first order, Eq 5.48) and HSM for the thesis's case
(``single_point`` load: the whole weight at x = v t, which reproduces Table 5.3), their
difference ``100 (RIPM - HSM) / HSM`` (HSM the base, as the thesis's own difference column),
the Monte Carlo standard error of the HSM bound, our second-order RIPM2, the thesis's RIPM
(headed "RIMM" in Tables 5.4-5.10) and HSM and printed difference, ours vs thesis
``100 (ours - thesis) / thesis``, and beside them the same case on the real two-axle coupled
model (``<case>_axles``). Thesis values are shown under the bound they are (Table 5.4's
swapped Upper/Lower headers are undone, the printed header is kept in ``thesis_bound_printed``);
Table 5.5's lower block, which is Table 5.6's in reverse time order, is shown as printed and
flagged. A wall-time row gives our measured times.

Outside Snakemake::

    python workflow/scripts/chapter5_table.py SPEC.json OUT.csv OUT.md NC...
"""

import math

import numpy as np
from wfutil import load_results, table_script_entry

from vbi.report import (
    atomic_write_text,
    fmt_sig,
    markdown_table,
    nearest_index,
    pct_diff,
    thesis_rows,
    write_csv,
)

COLUMNS = [
    "table", "quantity", "time_s", "bound", "unit",
    "ripm", "hsm", "ripm_vs_hsm_pct", "hsm_mc_se", "ripm2", "ripm2_vs_hsm_pct",
    "thesis_ripm", "thesis_hsm", "thesis_difference_pct", "thesis_bound_printed",
    "ripm_vs_thesis_pct", "hsm_vs_thesis_pct", "thesis_over_ours_ripm",
    "axles_ripm", "axles_hsm", "axles_ripm_vs_hsm_pct", "axles_ripm2",
    "axles_ripm_vs_thesis_pct", "axles_hsm_vs_thesis_pct",
    "note", "vbi_version", "config_sha256", "seed", "samples_hsm_outer", "samples_hsm_inner",
    "hsm_inner_draw_std", "axles_samples_hsm_outer", "axles_samples_hsm_inner",
    "axles_hsm_inner_draw_std",
]
BOUNDS = ("upper", "lower")  # the thesis's order
_FLIP = {"upper": "lower", "lower": "upper"}


def thesis_table(table: str, quantity: str) -> dict:
    """The thesis's values by *actual* bound: ``{(method, bound, t): value}`` with method
    ``RIPM`` (printed "RIPM" or "RIMM") or ``HSM``, ``{(bound, t): printed difference}``,
    ``{(bound, t): printed bound}`` and ``{(bound, t): note}``."""
    vals, diff, printed, notes = {}, {}, {}, {}
    for r in thesis_rows(table):
        if not r["time_s"]:
            continue
        t = float(r["time_s"])
        b = _FLIP[r["bound"]] if "header_swapped?" in r["notes"] else r["bound"]
        printed[(b, t)] = r["bound"]
        if r["quantity"] == quantity:
            m = "HSM" if r["method"] == "HSM" else "RIPM"
            vals[(m, b, t)] = float(r["value"])
            if "suspect row order" in r["notes"]:
                notes[(b, t)] = ("thesis block suspect: Table 5.5's lower block is Table 5.6's "
                                 "in reverse time order")
        elif r["quantity"] == "difference_percent":
            diff[(b, t)] = float(r["value"])
    return {"values": vals, "difference": diff, "printed": printed, "notes": notes}


def _value(ds, var, t):
    times = ds["time"].values
    dt = float(times[1] - times[0])
    return float(ds[var].values[nearest_index(list(map(float, times)), t, 0.5 * dt + 1e-9)])


def inner_draws(hsm) -> str:
    """``"E=0.9689; rho=1.0328"``: realised std of the HSM's standardised inner draws."""
    pre = "inner_draw_std_"
    return "; ".join(f"{k[len(pre):]}={float(v):.4f}" for k, v in sorted(hsm.attrs.items())
                     if k.startswith(pre))


def _se(hsm, q, b, t):
    """Monte Carlo standard error of an HSM bound (normal approximation): the inner-sample
    mean's ``std / sqrt(n)`` (with the largest inner std) or the std's
    ``std / sqrt(2 (n - 1))``."""
    n = int(hsm.attrs.get("samples_hsm_inner", 0))
    if n < 2:
        return None
    if q == "mean":
        return _value(hsm, "std_upper", t) / math.sqrt(n)
    return _value(hsm, f"std_{b}", t) / math.sqrt(2 * (n - 1))


def build_rows(spec: dict, res: dict, vbi_version: str) -> list[dict]:
    q = spec["quantity"]
    th = thesis_table(spec["thesis"], q)
    main = res[spec["case"]]
    ax = res.get(spec.get("axles") or "", None)
    hsm = main["hsm"]
    common = dict(table=spec["thesis"], quantity=q, unit="m", vbi_version=vbi_version,
                  config_sha256=spec["config_sha256"], seed=";".join(map(str, spec["seed"])),
                  samples_hsm_outer=int(hsm.attrs.get("samples_hsm_outer", 0)),
                  samples_hsm_inner=int(hsm.attrs.get("samples_hsm_inner", 0)),
                  hsm_inner_draw_std=inner_draws(hsm))
    if ax is not None:
        common.update(axles_samples_hsm_outer=int(ax["hsm"].attrs.get("samples_hsm_outer", 0)),
                      axles_samples_hsm_inner=int(ax["hsm"].attrs.get("samples_hsm_inner", 0)),
                      axles_hsm_inner_draw_std=inner_draws(ax["hsm"]))
    rows = []
    for t in spec["times"]:
        for b in BOUNDS:
            var = f"{q}_{b}"
            ours = {m: _value(main[m], var, t) for m in ("ripm", "ripm2", "hsm")}
            tr = th["values"].get(("RIPM", b, t))
            ts = th["values"].get(("HSM", b, t))
            notes = []
            if th["printed"].get((b, t), b) != b:
                notes.append(f"thesis values printed under '{th['printed'][(b, t)]} bound' "
                             "(swapped headers)")
            if (b, t) in th["notes"]:
                notes.append(th["notes"][(b, t)])
            row = dict(common, time_s=t, bound=b, **ours,
                       ripm_vs_hsm_pct=pct_diff(ours["ripm"], ours["hsm"]),
                       hsm_mc_se=_se(hsm, q, b, t),
                       ripm2_vs_hsm_pct=pct_diff(ours["ripm2"], ours["hsm"]),
                       thesis_ripm=tr, thesis_hsm=ts,
                       thesis_difference_pct=th["difference"].get((b, t)),
                       thesis_bound_printed=th["printed"].get((b, t)),
                       ripm_vs_thesis_pct=pct_diff(ours["ripm"], tr),
                       hsm_vs_thesis_pct=pct_diff(ours["hsm"], ts),
                       thesis_over_ours_ripm=(tr / ours["ripm"]) if tr and ours["ripm"]
                       else None,
                       note="; ".join(notes))
            if ax is not None:
                a = {m: _value(ax[m], var, t) for m in ("ripm", "ripm2", "hsm")}
                row.update(axles_ripm=a["ripm"], axles_hsm=a["hsm"], axles_ripm2=a["ripm2"],
                           axles_ripm_vs_hsm_pct=pct_diff(a["ripm"], a["hsm"]),
                           axles_ripm_vs_thesis_pct=pct_diff(a["ripm"], tr),
                           axles_hsm_vs_thesis_pct=pct_diff(a["hsm"], ts))
            rows.append(row)
    wall = dict(common, quantity="wall_time", unit="s",
                ripm=float(main["ripm"].attrs["wall_time_s"]),
                ripm2=float(main["ripm2"].attrs["wall_time_s"]),
                hsm=float(hsm.attrs["wall_time_s"]),
                note="measured on this machine (HSM: " + str(hsm.attrs.get("shard", "")) +
                     " shard(s), wall times summed; one coupled FE run per outer x inner "
                     "sample); the thesis gives no Chapter 5 times")
    if ax is not None:
        wall.update(axles_ripm=float(ax["ripm"].attrs["wall_time_s"]),
                    axles_ripm2=float(ax["ripm2"].attrs["wall_time_s"]),
                    axles_hsm=float(ax["hsm"].attrs["wall_time_s"]))
    rows.append(wall)
    return rows


def _pct(x) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:+.2f} %"


def _v(x) -> str:
    return fmt_sig(x, 4)


def _range(values) -> str:
    v = [x for x in values if x is not None and math.isfinite(x)]
    return f"{min(v):+.2f} % to {max(v):+.2f} %" if v else "-"


def render_markdown(spec: dict, rows: list[dict]) -> str:
    q = spec["quantity"]
    data = [r for r in rows if r["quantity"] == q]
    wall = next(r for r in rows if r["quantity"] == "wall_time")
    has_ax = any(r.get("axles_ripm") is not None for r in data)
    header = ["t (s)", "bound", "RIPM", "HSM", "RIPM vs HSM", "HSM MC s.e.", "RIPM2",
              "thesis RIPM", "thesis HSM", "thesis diff.", "RIPM vs thesis", "HSM vs thesis"]
    if has_ax:
        header += ["axles: RIPM", "axles: HSM", "axles: RIPM vs HSM", "axles: RIPM vs thesis"]
    body = []
    for r in data:
        flag = "*" if r["note"] else ""
        row = [f"{r['time_s']:g}", r["bound"] + flag, _v(r["ripm"]), _v(r["hsm"]),
               _pct(r["ripm_vs_hsm_pct"]), _v(r["hsm_mc_se"]), _v(r["ripm2"]),
               _v(r["thesis_ripm"]), _v(r["thesis_hsm"]),
               "-" if r["thesis_difference_pct"] is None else f"{r['thesis_difference_pct']:g} %",
               _pct(r["ripm_vs_thesis_pct"]), _pct(r["hsm_vs_thesis_pct"])]
        if has_ax:
            row += [_v(r.get("axles_ripm")), _v(r.get("axles_hsm")),
                    _pct(r.get("axles_ripm_vs_hsm_pct")), _pct(r.get("axles_ripm_vs_thesis_pct"))]
        body.append(row)
    what = "mean" if q == "mean" else "standard deviation"
    r0 = data[0]
    lines = [
        f"# Table {spec['thesis']}: comparison of {what} bounds, RIPM vs HSM", "",
        f"Thesis caption (our reading): {spec['caption']}. Case `{spec['case']}`: "
        f"{spec['info'][spec['case']]['label']}. Half car of Table 5.1 (with I_v, a1, a2, S "
        "of Table 3.2) on the 50-element FE beam of Table 5.2 (zeta = 0.05), fully coupled "
        "Newmark solver, the whole weight at x = v t (`contact: single_point`, which "
        "reproduces the thesis); the `axles:` columns are the same case with each axle on its "
        f"own tyre (`{spec.get('axles')}`, the real two-axle coupled model). Bounds of the "
        f"{what} of the midspan deflection (m, positive downward).", "",
        markdown_table(header, body),
    ]
    if any(r["note"] for r in data):
        notes = sorted({r["note"] for r in data if r["note"]})
        lines += ["\\* " + "; ".join(notes) + ".", ""]
    ratio = [r["thesis_over_ours_ripm"] for r in data if r["thesis_over_ours_ripm"]]
    lines += [
        f"Our RIPM vs our HSM: {_range(r['ripm_vs_hsm_pct'] for r in data)}; RIPM2 vs HSM: "
        f"{_range(r['ripm2_vs_hsm_pct'] for r in data)}. Our RIPM vs the thesis's: "
        f"{_range(r['ripm_vs_thesis_pct'] for r in data)}"
        + (f" (thesis / ours = {min(ratio):.2f} to {max(ratio):.2f})" if ratio and q == "std"
           else "")
        + (f"; two-axle RIPM vs the thesis's: "
           f"{_range(r.get('axles_ripm_vs_thesis_pct') for r in data)}" if has_ax else "")
        + ".", "",
        f"HSM: {r0['samples_hsm_outer']} outer (the interval vertices first, then uniform "
        f"interior points) x {r0['samples_hsm_inner']} inner samples"
        + (f"; two-axle twin {r0.get('axles_samples_hsm_outer')} x "
           f"{r0.get('axles_samples_hsm_inner')}" if has_ax else "")
        + " (the thesis: not stated for Chapter 5, 10,000 x 10,000 in Chapter 4). The "
        "realised std of the HSM's standardised inner draws (exactly 1 for an infinite "
        f"sample) is {r0['hsm_inner_draw_std']}"
        + (f" (two-axle twin: {r0['axles_hsm_inner_draw_std']})" if has_ax else "")
        + ": with common random numbers every HSM std carries this sampling factor at every "
        "time, which explains systematic RIPM vs HSM offsets of a few per cent. "
        f"Wall time (this machine): RIPM {wall['ripm']:.3g} s, RIPM2 {wall['ripm2']:.3g} s, "
        f"HSM {wall['hsm']:.3g} s"
        + (f"; two-axle: RIPM {wall['axles_ripm']:.3g} s, RIPM2 {wall['axles_ripm2']:.3g} s, "
           f"HSM {wall['axles_hsm']:.3g} s" if wall.get("axles_hsm") is not None else "")
        + ".", "",
        "RIPM: first order in the random parameters with the mixed random x interval terms of "
        "Eq 5.48, exact first/second-order DDM sensitivities of the coupled Newmark recursion; "
        "mean bounds W -+ sum_j |dW/dy_j| dy_j, variance bounds the exact extremes over the "
        "interval box (vbi.uq.hybrid.rimm). RIPM2 (ours): extremes over the interval vertices "
        "of the second-order perturbation mean and std. HSM: a nested simulation of the "
        "coupled FE model, bounds = extremes over the outer samples of the inner Monte Carlo "
        "mean and std; `HSM MC s.e.` is the standard error of that bound (normal "
        "approximation). Differences are 100 (a - b) / b with b = our HSM (the thesis's base) "
        "or the thesis's value; the thesis prints its differences unsigned. Why ours and the "
        "thesis's differ: ../ERRATA.md.", "",
        f"Provenance: cases {', '.join(f'`{c}`' for c in spec['info'])}, vbi "
        f"{r0['vbi_version']}, config sha256 `{r0['config_sha256']}` (case sections), seed "
        f"{r0['seed']}.", ""]
    return "\n".join(lines)


def make_table(spec, input_paths, csv_path, md_path, vbi_version) -> None:
    rows = build_rows(spec, load_results(input_paths), vbi_version)
    assert all(np.isfinite(r["ripm"]) and np.isfinite(r["hsm"]) for r in rows)
    write_csv(csv_path, COLUMNS, rows)
    atomic_write_text(md_path, render_markdown(spec, rows))


table_script_entry(globals(), make_table, "chapter5_table")
