"""One of Tables 3.3-3.10: interval bounds of the midspan deflection, ours vs the thesis
(rule ``chapter3_table``, one job per table).

The thesis does not state the time of its values; every table shows both evaluation rules of
``chapter3_solve.py``: (a) the peak of the nominal response, (b) the first time the nominal
response equals the thesis's printed midpoint 6.03800e-3 m (nearest grid time). Rows: each
contact model (``single_point``, the thesis's Eq 3.13 reading, then ``axles``) x rule x ICR x
bound. Columns: our IAM, vertex (exact where the response is monotone over the box), LHNPSO
at the rule's time (and, for rule (a), LHNPSO bounds of the peak deflection ``max_t W``),
uniform MC (Table 3.3), our differences, the thesis's values (ordered by value: Tables 3.4-3.6
print them under swapped headers) with its printed difference, and ours vs thesis.

Differences are signed, ``100 (b - a) / |a|`` with ``a`` the thesis's first column (IAM, or
LHNPSO in Table 3.3); the thesis prints them unsigned.

Outside Snakemake::

    python workflow/scripts/chapter3_table.py SPEC.json OUT.csv OUT.md NC...
"""

import math

import numpy as np
from wfutil import load_results, table_script_entry

from vbi.report import (
    atomic_write_text,
    fmt_sig,
    markdown_table,
    pct_diff,
    thesis_bounds,
    write_csv,
)

COLUMNS = [
    "table", "case", "contact", "rule", "time_s", "icr", "bound", "unit",
    "midpoint", "iam", "vertex", "lhnpso", "lhnpso_peak", "mcsm",
    "lhnpso_vs_iam_pct", "mcsm_vs_lhnpso_pct",
    "thesis_iam", "thesis_lhnpso", "thesis_mcsm", "thesis_difference_pct",
    "iam_vs_thesis_pct", "lhnpso_vs_thesis_pct", "mcsm_vs_thesis_pct", "thesis_note",
    "vertex_monotone_fraction", "lhnpso_evaluations", "lhnpso_wall_time_s",
    "vbi_version", "config_sha256", "seed", "pso_particles", "pso_iterations", "samples_mc",
]
RULES = {"a": "peak of the nominal response", "b": "nominal response = 6.03800e-3 m"}
CONTACTS = ("single_point", "axles")


def _at(ds, var, t):
    k = int(np.argmin(np.abs(ds["time"].values - t)))
    if abs(float(ds["time"].values[k]) - t) > 1e-9:
        raise ValueError(f"{ds.attrs.get('case')}/{ds.attrs.get('method')}: time {t} s not "
                         "in the file")
    return float(ds[var].values[k])


def build_rows(spec: dict, res: dict, vbi_version: str) -> list[dict]:
    th = thesis_bounds(spec["thesis"])
    mc_table = spec["kind"] == "lhnpso_vs_mcsm"
    rows = []
    order = sorted(spec["cases"], key=lambda c: (CONTACTS.index(spec["cases"][c]["contact"])
                                                 if spec["cases"][c]["contact"] in CONTACTS
                                                 else 9, spec["cases"][c]["icr"]))
    for case in order:
        info = spec["cases"][case]
        r = res[case]
        iam, vert, pso = r["iam"], r["vertex"], r["lhnpso"]
        mc = r.get("mcsm_interval")
        icr = float(info["icr"])
        thr = next((v for k, v in th.items() if abs(k - icr) < 1e-12), None)
        for rule in ("a", "b"):
            t = float(iam.attrs[f"rule_{rule}_time_s"])
            if not math.isfinite(t):
                continue
            for bound in ("lower", "upper"):
                v_iam = _at(iam, bound, t)
                v_pso = _at(pso, bound, t)
                v_mc = _at(mc, bound, t) if mc is not None else None
                t_iam = thr["IAM"][bound] if thr and "IAM" in thr else None
                t_pso = thr["LHNPSO"][bound] if thr and "LHNPSO" in thr else None
                t_mc = thr["MCSM"][bound] if thr and "MCSM" in thr else None
                note = ""
                if thr and thr["swapped"]:
                    printed = "Lower" if bound == "upper" else "Upper"
                    note = (f"thesis prints this value under '{printed}' (headers swapped: "
                            "README item 7)")
                rows.append(dict(
                    table=spec["thesis"], case=case, contact=info["contact"], rule=rule,
                    time_s=t, icr=icr, bound=bound, unit="m",
                    midpoint=_at(iam, "midpoint", t), iam=v_iam, vertex=_at(vert, bound, t),
                    lhnpso=v_pso,
                    lhnpso_peak=float(pso.attrs[f"peak_{bound}"]) if rule == "a" else None,
                    mcsm=v_mc,
                    lhnpso_vs_iam_pct=pct_diff(v_pso, v_iam),
                    mcsm_vs_lhnpso_pct=pct_diff(v_mc, v_pso) if v_mc is not None else None,
                    thesis_iam=t_iam, thesis_lhnpso=t_pso, thesis_mcsm=t_mc,
                    thesis_difference_pct=(thr or {}).get("difference", {}).get(bound),
                    iam_vs_thesis_pct=pct_diff(v_iam, t_iam) if not mc_table else None,
                    lhnpso_vs_thesis_pct=pct_diff(v_pso, t_pso),
                    mcsm_vs_thesis_pct=pct_diff(v_mc, t_mc) if v_mc is not None else None,
                    thesis_note=note,
                    vertex_monotone_fraction=float(vert.attrs.get("monotone_fraction", np.nan)),
                    lhnpso_evaluations=int(pso.attrs.get("n_evaluations", 0)),
                    lhnpso_wall_time_s=float(pso.attrs.get("wall_time_s", np.nan)),
                    vbi_version=vbi_version, config_sha256=spec["config_sha256"],
                    seed=";".join(map(str, spec["seed"])),
                    pso_particles=int(pso.attrs.get("pso_particles", 0)),
                    pso_iterations=int(pso.attrs.get("pso_iterations", 0)),
                    samples_mc=int(mc.attrs.get("samples_mc", 0)) if mc is not None else None))
    return rows


def _pct(x) -> str:
    if x is None or not math.isfinite(x):
        return "-"
    return f"{x:+.4f} %" if abs(x) < 1 else f"{x:+.2f} %" if abs(x) < 100 else f"{x:+.0f} %"


def _printed_pct(x) -> str:
    return "-" if x is None else f"{x:g} %"


def _v(x) -> str:
    return fmt_sig(x, 6)


def render_markdown(spec: dict, rows: list[dict]) -> str:
    mc_table = spec["kind"] == "lhnpso_vs_mcsm"
    r0 = rows[0]
    title = ("Comparison of results by LHNPSO and MCSM" if mc_table
             else "Comparison of the results by IAM and LHNPSO")
    out = [f"# Table {spec['thesis']}: {title}", "",
           f"Interval parameter: {spec['printed']}. Half car of Table 3.2 on the 40 m beam, "
           "v = 10 m/s, decoupled modal solution (Eq 3.13), zeta = 0.05 (Chapter 3 gives none; "
           "Chapters 4-5 use 0.05), ICR = half-width / midpoint (Eq 3.1d); deflection at "
           "x = 20 m in metres, positive downward.", "",
           "The thesis does not state the time of its values (about 6.0e-3 m, a tenth of our "
           "peak), so both of our evaluation rules are shown: **(a)** the time of the peak of "
           "the nominal (midpoint) response, where LHNPSO also bounds the peak deflection "
           "max_t W itself; **(b)** the grid time nearest the first time at which the nominal "
           "response equals the thesis's printed midpoint 6.03800e-3 m. "
           "`single_point` (the whole weight at x = v t, Eq 3.13) is the thesis's model; "
           "`axles` (each axle's load at its own position) is shown beside it.", ""]
    if any(r["thesis_note"] for r in rows):
        out += ["The thesis prints this table's bounds under swapped headers ('Lower' column "
                "above the midpoint); its values are compared here by magnitude.", ""]
    for contact in CONTACTS:
        for rule in ("a", "b"):
            sel = [r for r in rows if r["contact"] == contact and r["rule"] == rule]
            if not sel:
                continue
            times = sorted({r["time_s"] for r in sel})
            mids = sorted({r["midpoint"] for r in sel})
            tt = (f"t = {times[0]:.4g} s" if len(times) == 1
                  else f"t = {times[0]:.4g}-{times[-1]:.4g} s")
            out += [f"## {contact}, rule ({rule}): {RULES[rule]} ({tt}, midpoint "
                    f"{_v(mids[0])} m)", ""]
            if mc_table:
                header = ["ICR", "bound", "LHNPSO", "MCSM", "MCSM vs LHNPSO", "IAM",
                          "thesis LHNPSO", "thesis MCSM", "thesis diff.",
                          "LHNPSO vs thesis", "MCSM vs thesis"]
                body = [[f"{r['icr']:g}", r["bound"], _v(r["lhnpso"]), _v(r["mcsm"]),
                         _pct(r["mcsm_vs_lhnpso_pct"]), _v(r["iam"]), _v(r["thesis_lhnpso"]),
                         _v(r["thesis_mcsm"]), _printed_pct(r["thesis_difference_pct"]),
                         _pct(r["lhnpso_vs_thesis_pct"]), _pct(r["mcsm_vs_thesis_pct"])]
                        for r in sel]
            else:
                header = ["ICR", "bound", "IAM", "vertex", "LHNPSO"]
                header += ["LHNPSO, peak"] if rule == "a" else []
                header += ["LHNPSO vs IAM", "thesis IAM", "thesis PSO", "thesis diff.",
                           "IAM vs thesis", "LHNPSO vs thesis"]
                body = []
                for r in sel:
                    row = [f"{r['icr']:g}", r["bound"], _v(r["iam"]), _v(r["vertex"]),
                           _v(r["lhnpso"])]
                    row += [_v(r["lhnpso_peak"])] if rule == "a" else []
                    row += [_pct(r["lhnpso_vs_iam_pct"]), _v(r["thesis_iam"]),
                            _v(r["thesis_lhnpso"]), _printed_pct(r["thesis_difference_pct"]),
                            _pct(r["iam_vs_thesis_pct"]), _pct(r["lhnpso_vs_thesis_pct"])]
                    body.append(row)
            out += [markdown_table(header, body)]
    out += ["Differences are signed, 100 (b - a) / |a| with a = the first method named (IAM, "
            "or LHNPSO in Table 3.3; the thesis's own base) or the thesis's value; the thesis "
            "prints its differences unsigned. 'vertex' is the extreme over the corners of the "
            "box (exact where the response is monotone in each parameter, which the vertex "
            "method checks: fraction of time steps "
            f"{min(r['vertex_monotone_fraction'] for r in rows):.3g} or more here). "
            f"LHNPSO: {r0['pso_particles']} particles x {r0['pso_iterations']} iterations, one "
            "seeded swarm per time and bound"
            + (f"; MCSM: {r0['samples_mc']} uniform samples over the box." if mc_table
               else ".")
            + " Why ours and the thesis's differ: ../ERRATA.md.", "",
            f"Provenance: cases {', '.join(f'`{c}`' for c in sorted(spec['cases']))}; vbi "
            f"{r0['vbi_version']}, config sha256 `{r0['config_sha256']}` (case sections), seed "
            f"{r0['seed']}.", ""]
    return "\n".join(out)


def make_table(spec, input_paths, csv_path, md_path, vbi_version) -> None:
    """Write one table from the NetCDF files of its cases."""
    rows = build_rows(spec, load_results(input_paths), vbi_version)
    write_csv(csv_path, COLUMNS, rows)
    atomic_write_text(md_path, render_markdown(spec, rows))


table_script_entry(globals(), make_table, "chapter3_table")
