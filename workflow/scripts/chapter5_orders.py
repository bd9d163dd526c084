"""First-order RIPM vs second-order RIPM2 vs HSM at the table times of the Chapter 5 table cases
(rule ``chapter5_orders``; the thesis has no such table).

RIPM (Eq 5.48): first order in the random parameters, mixed random x interval terms linear in
the interval increments. RIPM2 (ours): at each vertex of the interval box, the second-order
perturbation mean ``W + 1/2 sum_i sigma_i^2 W_ii`` and variance
``sum_i sigma_i^2 W_i^2 + 1/2 sum_ij sigma_i^2 sigma_j^2 W_ij^2``; bounds = extremes over the
vertices. HSM: nested simulation. Per case, quantity (mean, std), bound and time: the three
values, the differences of RIPM and RIPM2 from HSM (``100 (a - HSM) / HSM``), the HSM Monte
Carlo standard error in per cent of the bound, and which of the two perturbation orders is
closer to HSM.

Outside Snakemake::

    python workflow/scripts/chapter5_orders.py SPEC.json OUT.csv OUT.md NC...
"""

import math

import numpy as np
from chapter5_table import inner_draws
from wfutil import load_results, table_script_entry

from vbi.report import atomic_write_text, markdown_table, nearest_index, pct_diff, write_csv

COLUMNS = [
    "case", "contact", "quantity", "bound", "time_s", "unit", "ripm", "ripm2", "hsm",
    "hsm_mc_se_pct", "ripm_vs_hsm_pct", "ripm2_vs_hsm_pct", "closer_to_hsm",
    "samples_hsm_outer", "samples_hsm_inner", "hsm_inner_draw_std", "vbi_version",
    "config_sha256", "seed",
]


def _value(ds, var, t):
    times = list(map(float, ds["time"].values))
    return float(ds[var].values[nearest_index(times, t, 0.5 * (times[1] - times[0]) + 1e-9)])


def build_rows(spec: dict, res: dict, vbi_version: str) -> list[dict]:
    rows = []
    for case, info in spec["info"].items():
        r = res[case]
        hsm = r["hsm"]
        n = int(hsm.attrs.get("samples_hsm_inner", 0))
        for q in ("mean", "std"):
            for b in ("upper", "lower"):
                for t in info["times"]:
                    v = {m: _value(r[m], f"{q}_{b}", t) for m in ("ripm", "ripm2", "hsm")}
                    if q == "mean":
                        se = _value(hsm, "std_upper", t) / math.sqrt(max(n, 1))
                    else:
                        se = v["hsm"] / math.sqrt(2 * max(n - 1, 1))
                    d1, d2 = pct_diff(v["ripm"], v["hsm"]), pct_diff(v["ripm2"], v["hsm"])
                    closer = ("-" if not (math.isfinite(d1) and math.isfinite(d2)) else
                              "ripm2" if abs(d2) < abs(d1) else
                              "ripm" if abs(d1) < abs(d2) else "tie")
                    rows.append(dict(
                        case=case, contact=info["contact"], quantity=q, bound=b, time_s=t,
                        unit="m", **v, hsm_mc_se_pct=100 * se / abs(v["hsm"]) if v["hsm"]
                        else None, ripm_vs_hsm_pct=d1, ripm2_vs_hsm_pct=d2,
                        closer_to_hsm=closer,
                        samples_hsm_outer=int(hsm.attrs.get("samples_hsm_outer", 0)),
                        samples_hsm_inner=n, hsm_inner_draw_std=inner_draws(hsm),
                        vbi_version=vbi_version,
                        config_sha256=spec["config_sha256"],
                        seed=";".join(map(str, spec["seed"]))))
    return rows


def _absmax(xs):
    xs = [abs(x) for x in xs if x is not None and math.isfinite(x)]
    return max(xs) if xs else math.nan


def _absmean(xs):
    xs = [abs(x) for x in xs if x is not None and math.isfinite(x)]
    return float(np.mean(xs)) if xs else math.nan


def render_markdown(spec: dict, rows: list[dict]) -> str:
    header = ["case", "contact", "HSM size", "quantity", "max abs RIPM vs HSM",
              "max abs RIPM2 vs HSM", "mean abs RIPM vs HSM", "mean abs RIPM2 vs HSM",
              "RIPM2 closer", "typical HSM s.e.", "inner draw std"]
    body = []
    for case, info in spec["info"].items():
        for q in ("mean", "std"):
            rs = [r for r in rows if r["case"] == case and r["quantity"] == q]
            body.append([f"`{case}`", info["contact"],
                         f"{rs[0]['samples_hsm_outer']} x {rs[0]['samples_hsm_inner']}", q,
                         f"{_absmax(r['ripm_vs_hsm_pct'] for r in rs):.2f} %",
                         f"{_absmax(r['ripm2_vs_hsm_pct'] for r in rs):.2f} %",
                         f"{_absmean(r['ripm_vs_hsm_pct'] for r in rs):.2f} %",
                         f"{_absmean(r['ripm2_vs_hsm_pct'] for r in rs):.2f} %",
                         f"{sum(r['closer_to_hsm'] == 'ripm2' for r in rs)} of {len(rs)}",
                         f"{float(np.median([r['hsm_mc_se_pct'] for r in rs])):.2f} %",
                         rs[0]["hsm_inner_draw_std"]])
    detail_header = ["case", "quantity", "bound", "t (s)", "RIPM", "RIPM2", "HSM",
                     "RIPM vs HSM", "RIPM2 vs HSM", "HSM s.e."]
    detail = [[f"`{r['case']}`", r["quantity"], r["bound"], f"{r['time_s']:g}",
               f"{r['ripm']:.5e}", f"{r['ripm2']:.5e}", f"{r['hsm']:.5e}",
               f"{r['ripm_vs_hsm_pct']:+.2f} %", f"{r['ripm2_vs_hsm_pct']:+.2f} %",
               f"{r['hsm_mc_se_pct']:.2f} %"] for r in rows]
    r0 = rows[0]
    return "\n".join([
        "# RIPM (first order) vs RIPM2 (second order) vs HSM, Chapter 5 table cases", "",
        "Bounds of the mean and of the standard deviation of the midspan deflection at the "
        "table times. RIPM: the thesis's first-order method (Eq 5.48, mixed random x interval "
        "terms linear in the interval increments, exact variance extremes over the box). "
        "RIPM2 (ours, beyond the thesis): extremes over the interval vertices of the "
        "second-order perturbation mean and std of the random parameters (exact second-order "
        "DDM). HSM: nested simulation of the coupled FE model (same outer vertices, inner "
        "Monte Carlo). Differences 100 (a - HSM) / HSM; `HSM s.e.` is the Monte Carlo "
        "standard error of the HSM bound in per cent of it: differences within about two "
        "standard errors cannot separate the methods. `inner draw std`: the realised sample "
        "std of the HSM's standardised inner draws per random parameter; with common random "
        "numbers every HSM std carries this factor at every time (e.g. 0.969 makes the HSM "
        "std about 3 % low wherever that parameter dominates), so a constant offset of that "
        "size is HSM sampling error, not RIPM error.", "",
        markdown_table(header, body),
        "## Every time and bound", "",
        markdown_table(detail_header, detail),
        f"Provenance: vbi {r0['vbi_version']}, config sha256 `{r0['config_sha256']}` (case "
        f"sections), seed {r0['seed']}.", ""])


def make_table(spec, input_paths, csv_path, md_path, vbi_version) -> None:
    rows = build_rows(spec, load_results(input_paths), vbi_version)
    write_csv(csv_path, COLUMNS, rows)
    atomic_write_text(md_path, render_markdown(spec, rows))


table_script_entry(globals(), make_table, "chapter5_orders")
