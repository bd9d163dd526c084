"""First-order RIMM vs optimised bounds vs HSM for the Table 4.2 case (rule
``chapter4_comparison``): where is first-order RIMM conservative?

Per contact model, quantity (mean, std), table time and bound:

* ``rimm``: first-order RIMM (vbi.uq.hybrid.rimm: mean Eqs 4.35-4.36, variance bounds the
  exact extremes of the first-order variance of Eq 4.4 over the interval box);
* ``rimm_opt``: optimised bounds, the extremes over the box of the first-order inner mean and
  std, by vertex enumeration (exact when they are monotone along every box edge);
* ``lhnpso``: the same extremes found by LHNPSO at the table times (chapter4_optimised.py);
* ``hsm``: the hybrid simulation (outer interval samples, vertices included, x inner MC),
  the reference: its inner moments carry every order of the random parameters.

A lower bound is conservative when it is <= HSM's, an upper bound when it is >= HSM's. HSM is
an estimate: ``hsm_se`` approximates the inner-MC standard error of the bound (std / sqrt(n)
for the mean, std / sqrt(2 (n - 1)) for the std); a shortfall within 2 SE is reported as
"within HSM noise", a larger one as "NOT conservative".

Outside Snakemake::

    python workflow/scripts/chapter4_comparison.py SPEC.json OUT.csv OUT.md NC...
"""

import math

import numpy as np
from wfutil import load_results, table_script_entry

from vbi.report import atomic_write_text, fmt_sig, markdown_table, pct_diff, write_csv

COLUMNS = [
    "case", "contact", "quantity", "time_s", "bound", "unit",
    "rimm", "rimm_opt", "lhnpso", "hsm", "hsm_se",
    "rimm_vs_hsm_pct", "rimm_opt_vs_hsm_pct", "lhnpso_vs_rimm_opt_pct",
    "rimm_margin_se", "rimm_verdict", "rimm_opt_verdict", "rimm_opt_monotone_fraction",
    "vbi_version", "config_sha256", "seed", "samples_hsm_inner",
]


def _at(ds, var, t):
    time = ds["time"].values
    k = int(np.argmin(np.abs(time - t)))
    if abs(float(time[k]) - t) > 1e-9 + 0.5 * float(ds.attrs.get("dt", 0)):
        raise ValueError(f"time {t} not in {ds.attrs.get('case')}/{ds.attrs.get('method')}")
    return float(ds[var].values[k])


def verdict(value, ref, se, bound) -> tuple[float, str]:
    """Margin in HSM standard errors (positive: conservative) and its verdict."""
    margin = (ref - value) if bound == "lower" else (value - ref)
    z = margin / se if se > 0 else (math.inf if margin >= 0 else -math.inf)
    if margin >= 0:
        return z, "conservative"
    return z, "within HSM noise" if z >= -2 else "NOT conservative"


def build_rows(spec: dict, res: dict, vbi_version: str) -> list[dict]:
    rows = []
    for contact, case in spec["cases"].items():
        r = res[case]
        hsm = r["hsm"]
        n = int(hsm.attrs.get("samples_hsm_inner", 0))
        for q in ("mean", "std"):
            for t in spec["times"]:
                sd = _at(hsm, "std_upper", t)
                for b in ("lower", "upper"):
                    v = f"{q}_{b}"
                    ref = _at(hsm, v, t)
                    se = (sd / math.sqrt(n)) if q == "mean" else ref / math.sqrt(2 * (n - 1))
                    ri, ro = _at(r["rimm"], v, t), _at(r["rimm_opt"], v, t)
                    lh = _at(r["rimm_opt_lhnpso"], v, t) if "rimm_opt_lhnpso" in r else None
                    z, vr = verdict(ri, ref, se, b)
                    rows.append(dict(
                        case=case, contact=contact, quantity=q, time_s=t, bound=b, unit="m",
                        rimm=ri, rimm_opt=ro, lhnpso=lh, hsm=ref, hsm_se=se,
                        rimm_vs_hsm_pct=pct_diff(ri, ref), rimm_opt_vs_hsm_pct=pct_diff(ro, ref),
                        lhnpso_vs_rimm_opt_pct=pct_diff(lh, ro) if lh is not None else None,
                        rimm_margin_se=z, rimm_verdict=vr,
                        rimm_opt_verdict=verdict(ro, ref, se, b)[1],
                        rimm_opt_monotone_fraction=float(
                            r["rimm_opt"].attrs.get("monotone_fraction", math.nan)),
                        vbi_version=vbi_version, config_sha256=spec["config_sha256"],
                        seed=";".join(map(str, spec["seed"])), samples_hsm_inner=n))
    return rows


def _pct(x) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:+.3f} %"


def render_markdown(spec: dict, rows: list[dict]) -> str:
    out = ["# First-order RIMM vs optimised bounds vs HSM (Table 4.2 case)", "",
           "Bounds of the mean and the std of the midspan deflection (m) at t = 1..7 s, "
           "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s. RIMM: first order "
           "(Eqs 4.2-4.4, 4.35-4.38; variance extremes exact over the box). Optimised: "
           "extremes over the interval box of the first-order inner mean / std, by vertex "
           "enumeration and, at the table times, by LHNPSO. HSM: nested simulation "
           "(the reference). A lower bound is conservative when <= HSM, an upper bound when "
           ">= HSM; 'within HSM noise' = short of HSM by less than 2 inner-MC standard "
           "errors.", ""]
    for contact, case in spec["cases"].items():
        sel = [r for r in rows if r["case"] == case]
        out += [f"## {contact} (`{case}`)", ""]
        header = ["quantity", "t (s)", "bound", "RIMM", "optimised (vertex)",
                  "optimised (LHNPSO)", "HSM", "HSM 2 SE", "RIMM vs HSM", "RIMM",
                  "optimised vs HSM", "optimised"]
        body = [[r["quantity"], f"{r['time_s']:g}", r["bound"], fmt_sig(r["rimm"], 5),
                 fmt_sig(r["rimm_opt"], 5), fmt_sig(r["lhnpso"], 5), fmt_sig(r["hsm"], 5),
                 fmt_sig(2 * r["hsm_se"], 2), _pct(r["rimm_vs_hsm_pct"]), r["rimm_verdict"],
                 _pct(r["rimm_opt_vs_hsm_pct"]), r["rimm_opt_verdict"]] for r in sel]
        out += [markdown_table(header, body, align="lrlrrrrrrlrl")]
        counts = {}
        for r in sel:
            counts.setdefault((r["quantity"], r["rimm_verdict"]), 0)
            counts[(r["quantity"], r["rimm_verdict"])] += 1
        lh = [abs(r["lhnpso_vs_rimm_opt_pct"]) for r in sel
              if r["lhnpso_vs_rimm_opt_pct"] is not None]
        out += ["RIMM verdicts (of 14 bounds each): " + "; ".join(
            f"{q}: " + ", ".join(f"{v} {c}" for (qq, v), c in sorted(counts.items()) if qq == q)
            for q in ("mean", "std")) + "."
            + (f" LHNPSO vs vertex optimised bounds: largest |difference| "
               f"{max(lh):.2e} %." if lh else ""), ""]
    out += ["Why first-order RIMM is not conservative everywhere: its mean is W at the mean "
            "of the random parameters, while the true mean carries the second-order term "
            "(1/2) sum sigma_i^2 d2W/dx_i^2 (quasi-statically W ~ 1/(EI), convex in E and "
            "I); its std is first order. HSM's inner moments contain every order. The "
            "optimised bounds use the same first-order inner moments, so they coincide with "
            "RIMM where those moments are monotone over the box (fraction of time steps where "
            "the vertex check finds them monotone: "
            + ", ".join(f"{c} {min(r['rimm_opt_monotone_fraction'] for r in rows if r['contact'] == c):.3g}"  # noqa: E501
                        for c in spec["cases"]) + ").", "",
            f"Provenance: vbi {rows[0]['vbi_version']}, config sha256 "
            f"`{rows[0]['config_sha256']}` (case sections), seed {rows[0]['seed']}, HSM inner "
            f"n = {rows[0]['samples_hsm_inner']}.", ""]
    return "\n".join(out)


def make_table(spec, input_paths, csv_path, md_path, vbi_version) -> None:
    rows = build_rows(spec, load_results(input_paths), vbi_version)
    write_csv(csv_path, COLUMNS, rows)
    atomic_write_text(md_path, render_markdown(spec, rows))


table_script_entry(globals(), make_table, "chapter4_comparison")
