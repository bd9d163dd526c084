"""Table 4.2 (bounds of the mean) or Table 4.3 (bounds of the std) of the midspan deflection at
t = 1..7 s, ours vs the thesis (rule ``chapter4_table``).

Per time and bound: our RIMM and HSM for the thesis's case (``single_point`` load, Eq 4.11),
their difference ``100 (RIMM - HSM) / HSM`` (HSM the base, as the thesis's own difference
column), the thesis's RIMM, HSM and printed difference, ours vs thesis
``100 (ours - thesis) / thesis``, and beside them the same case with ``axles`` contact. A
wall-time row puts our measured times side by side (the thesis gives none for Chapter 4).

Outside Snakemake::

    python workflow/scripts/chapter4_table.py SPEC.json OUT.csv OUT.md NC...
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
    "rimm", "hsm", "rimm_vs_hsm_pct",
    "thesis_rimm", "thesis_hsm", "thesis_difference_pct",
    "rimm_vs_thesis_pct", "hsm_vs_thesis_pct", "thesis_over_ours_rimm",
    "axles_rimm", "axles_hsm", "axles_rimm_vs_hsm_pct", "axles_rimm_vs_thesis_pct",
    "axles_hsm_vs_thesis_pct",
    "note", "vbi_version", "config_sha256", "seed", "samples_hsm_outer", "samples_hsm_inner",
]
BOUNDS = ("upper", "lower")  # the thesis's order


def thesis_table(table: str, quantity: str) -> dict:
    """``{(method, bound, time): value}`` and ``{(bound, time): printed difference}``."""
    vals, diff = {}, {}
    for r in thesis_rows(table):
        if not r["time_s"]:
            continue
        t = float(r["time_s"])
        if r["quantity"] == quantity:
            vals[(r["method"], r["bound"], t)] = float(r["value"])
        elif r["quantity"] == "difference_percent":
            diff[(r["bound"], t)] = float(r["value"])
    return {"values": vals, "difference": diff}


def _value(ds, var, t):
    times = [float(x) for x in ds["time"].values]
    dt = times[1] - times[0]
    return float(ds[var].values[nearest_index(times, t, 0.5 * dt + 1e-9)])


def build_rows(spec: dict, res: dict, vbi_version: str) -> list[dict]:
    q = spec["quantity"]
    th = thesis_table(spec["thesis"], q)
    main = res[spec["cases"]["single_point"]]
    ax = res.get(spec["cases"].get("axles", ""), None)
    hsm = main["hsm"]
    common = dict(table=spec["thesis"], quantity=q, unit="m", vbi_version=vbi_version,
                  config_sha256=spec["config_sha256"], seed=";".join(map(str, spec["seed"])),
                  samples_hsm_outer=int(hsm.attrs.get("samples_hsm_outer", 0)),
                  samples_hsm_inner=int(hsm.attrs.get("samples_hsm_inner", 0)))
    rows = []
    for t in spec["times"]:
        for b in BOUNDS:
            var = f"{q}_{b}"
            ours = {m: _value(main[m], var, t) for m in ("rimm", "hsm")}
            tr = th["values"].get(("RIMM", b, t))
            ts = th["values"].get(("HSM", b, t))
            row = dict(common, time_s=t, bound=b, **ours,
                       rimm_vs_hsm_pct=pct_diff(ours["rimm"], ours["hsm"]),
                       thesis_rimm=tr, thesis_hsm=ts,
                       thesis_difference_pct=th["difference"].get((b, t)),
                       rimm_vs_thesis_pct=pct_diff(ours["rimm"], tr),
                       hsm_vs_thesis_pct=pct_diff(ours["hsm"], ts),
                       thesis_over_ours_rimm=(tr / ours["rimm"]) if tr and ours["rimm"]
                       else None)
            if ax is not None:
                a = {m: _value(ax[m], var, t) for m in ("rimm", "hsm")}
                row.update(axles_rimm=a["rimm"], axles_hsm=a["hsm"],
                           axles_rimm_vs_hsm_pct=pct_diff(a["rimm"], a["hsm"]),
                           axles_rimm_vs_thesis_pct=pct_diff(a["rimm"], tr),
                           axles_hsm_vs_thesis_pct=pct_diff(a["hsm"], ts))
            rows.append(row)
    wall = dict(common, quantity="wall_time", unit="s",
                rimm=float(main["rimm"].attrs["wall_time_s"]),
                hsm=float(hsm.attrs["wall_time_s"]),
                note="measured on this machine (HSM: " + str(hsm.attrs.get("shard", "")) +
                     " shard(s), superposition " + str(hsm.attrs.get("superposition", "")) +
                     "); the thesis gives no Chapter 4 times")
    if ax is not None:
        wall.update(axles_rimm=float(ax["rimm"].attrs["wall_time_s"]),
                    axles_hsm=float(ax["hsm"].attrs["wall_time_s"]))
    rows.append(wall)
    return rows


def _pct(x) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:+.2f} %"


def _v(x) -> str:
    return fmt_sig(x, 4)


def render_markdown(spec: dict, rows: list[dict]) -> str:
    q = spec["quantity"]
    data = [r for r in rows if r["quantity"] == q]
    wall = next(r for r in rows if r["quantity"] == "wall_time")
    has_ax = any(r.get("axles_rimm") is not None for r in data)
    header = ["t (s)", "bound", "RIMM", "HSM", "RIMM vs HSM", "thesis RIMM", "thesis HSM",
              "thesis diff.", "RIMM vs thesis", "HSM vs thesis"]
    if has_ax:
        header += ["axles: RIMM", "axles: HSM", "axles: RIMM vs thesis"]
    body = []
    for r in data:
        row = [f"{r['time_s']:g}", r["bound"], _v(r["rimm"]), _v(r["hsm"]),
               _pct(r["rimm_vs_hsm_pct"]), _v(r["thesis_rimm"]), _v(r["thesis_hsm"]),
               "-" if r["thesis_difference_pct"] is None else f"{r['thesis_difference_pct']:g} %",
               _pct(r["rimm_vs_thesis_pct"]), _pct(r["hsm_vs_thesis_pct"])]
        if has_ax:
            row += [_v(r.get("axles_rimm")), _v(r.get("axles_hsm")),
                    _pct(r.get("axles_rimm_vs_thesis_pct"))]
        body.append(row)
    vs = [r["rimm_vs_thesis_pct"] for r in data if r["rimm_vs_thesis_pct"] is not None]
    ratio = [r["thesis_over_ours_rimm"] for r in data if r["thesis_over_ours_rimm"]]
    what = "mean" if q == "mean" else "standard deviation"
    r0 = data[0]
    summary = (f"Our RIMM vs the thesis's: {min(vs):+.2f} % to {max(vs):+.2f} %"
               + (f"; thesis / ours = {min(ratio):.2f} to {max(ratio):.2f}" if q == "std"
                  else "") + ".")
    info = spec["info"][spec["cases"]["single_point"]]
    return "\n".join([
        f"# Table {spec['thesis']}: comparison of {what} bounds (RIMM vs HSM)", "",
        f"Case `{spec['cases']['single_point']}`: {info['label']}. Half car of Table 4.1 on the "
        "40 m beam (zeta = 0.05), decoupled modal solution with the whole weight at x = v t "
        "(Eq 4.11, `contact: single_point`); the last columns are the same case with each "
        "axle's load at its own position (`contact: axles`). Bounds of the "
        f"{what} of the midspan deflection (m, positive downward).", "",
        markdown_table(header, body),
        summary, "",
        f"Wall time (this machine): RIMM {wall['rimm']:.3g} s, HSM {wall['hsm']:.3g} s "
        f"({r0['samples_hsm_outer']} outer x {r0['samples_hsm_inner']} inner samples"
        + (f"; axles: RIMM {wall['axles_rimm']:.3g} s, HSM {wall['axles_hsm']:.3g} s"
           if wall.get("axles_hsm") is not None else "") + ").", "",
        "RIMM: first order in the random parameters with the mixed terms of Eq 4.2; mean "
        "bounds Eqs 4.35-4.36, variance bounds its exact extremes over the interval box "
        "(vbi.uq.hybrid.rimm). HSM: outer samples of the interval box (its vertices first) "
        "x inner Monte Carlo of rho, E, I, bounds = extremes over the outer samples of the "
        "inner mean and std. Differences are 100 (a - b) / b with b = our HSM (the thesis's "
        "base) or the thesis's value; the thesis prints its differences unsigned. Why ours "
        "and the thesis's differ: ../ERRATA.md.", "",
        f"Provenance: cases {', '.join(f'`{c}`' for c in spec['cases'].values())}, vbi "
        f"{r0['vbi_version']}, config sha256 `{r0['config_sha256']}` (case sections), seed "
        f"{r0['seed']}.", ""])


def make_table(spec, input_paths, csv_path, md_path, vbi_version) -> None:
    rows = build_rows(spec, load_results(input_paths), vbi_version)
    assert all(np.isfinite(r["rimm"]) for r in rows)
    write_csv(csv_path, COLUMNS, rows)
    atomic_write_text(md_path, render_markdown(spec, rows))


table_script_entry(globals(), make_table, "chapter4_table")
