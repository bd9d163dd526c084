"""FE coupled vs analytic decoupled deterministic midspan response per Chapter 5 case (rule
``chapter5_fe_vs_decoupled``): what the simplification of Chapters 2-4 costs.

Three solutions of each case's nominal parameters: the Chapter 5 model (50-element FE beam,
fully coupled Newmark solver, ``deterministic.nc``), the Chapters 2-4 model (analytic sine
modes, decoupled moving-load solution, ``deterministic_decoupled.nc``) and, between them, the
analytic beam with the coupled solver (``deterministic_analytic_coupled.nc``), which splits
the difference into the FE discretisation (FE vs analytic, both coupled) and the interaction
(coupled vs decoupled, both analytic). Per case: the maximum deflection and its time of
each, the relative difference of the maxima, and the largest difference over the whole
history relative to the decoupled maximum. With ``contact: single_point`` the vehicle is a
constant moving force (no tyres), so only the discretisation and the time integration can
differ; the ``*_axles`` cases show the real interaction.

Outside Snakemake::

    python workflow/scripts/chapter5_fe_vs_decoupled.py SPEC.json OUT.csv OUT.md NC...
"""


import numpy as np
from wfutil import load_results, table_script_entry

from vbi.report import atomic_write_text, fmt_sig, markdown_table, pct_diff, write_csv

COLUMNS = [
    "case", "contact", "speed_m_s",
    "fe_coupled_max_m", "fe_coupled_t_max_s",
    "analytic_coupled_max_m", "analytic_coupled_t_max_s",
    "analytic_decoupled_max_m", "analytic_decoupled_t_max_s",
    "fe_coupled_vs_analytic_decoupled_max_pct", "max_abs_diff_rel_pct",
    "fe_vs_analytic_coupled_max_pct", "interaction_max_pct",
    "vbi_version", "config_sha256", "seed",
]
NAMES = {"fe_coupled": "deterministic", "analytic_coupled": "deterministic_analytic_coupled",
         "analytic_decoupled": "deterministic_decoupled"}


def _peak(ds):
    w = ds["deflection"].values
    k = int(np.argmax(w))
    return float(w[k]), float(ds["time"].values[k])


def build_rows(spec: dict, res: dict, vbi_version: str) -> list[dict]:
    rows = []
    for case, info in spec["info"].items():
        r = res[case]
        ds = {k: r[v] for k, v in NAMES.items()}
        t = ds["fe_coupled"]["time"].values
        for k, d in ds.items():
            if not np.array_equal(d["time"].values, t):
                raise ValueError(f"{case}: {k} is on another time grid")
        row = dict(case=case, contact=info["contact"], speed_m_s=info["speed"],
                   vbi_version=vbi_version, config_sha256=spec["config_sha256"],
                   seed=";".join(map(str, spec["seed"])))
        for k, d in ds.items():
            row[f"{k}_max_m"], row[f"{k}_t_max_s"] = _peak(d)
        dec = ds["analytic_decoupled"]["deflection"].values
        fe = ds["fe_coupled"]["deflection"].values
        row["fe_coupled_vs_analytic_decoupled_max_pct"] = pct_diff(
            row["fe_coupled_max_m"], row["analytic_decoupled_max_m"])
        row["max_abs_diff_rel_pct"] = float(100 * np.max(np.abs(fe - dec)) / np.max(np.abs(dec)))
        row["fe_vs_analytic_coupled_max_pct"] = pct_diff(row["fe_coupled_max_m"],
                                                         row["analytic_coupled_max_m"])
        row["interaction_max_pct"] = pct_diff(row["analytic_coupled_max_m"],
                                              row["analytic_decoupled_max_m"])
        rows.append(row)
    return rows


def render_markdown(spec: dict, rows: list[dict]) -> str:
    header = ["case", "contact", "v (m/s)", "FE coupled max (m)", "at t (s)",
              "analytic coupled max", "at t", "analytic decoupled max", "at t",
              "FE coupled vs decoupled (max)", "max abs diff / max", "FE vs analytic (coupled)",
              "coupled vs decoupled (analytic)"]
    body = []
    for r in rows:
        row = [f"`{r['case']}`", r["contact"], f"{r['speed_m_s']:g}"]
        for k in NAMES:
            row += [fmt_sig(r[f"{k}_max_m"], 5), f"{r[f'{k}_t_max_s']:.3f}"]
        row += [f"{r['fe_coupled_vs_analytic_decoupled_max_pct']:+.2f} %",
                f"{r['max_abs_diff_rel_pct']:.2f} %",
                f"{r['fe_vs_analytic_coupled_max_pct']:+.3f} %",
                f"{r['interaction_max_pct']:+.2f} %"]
        body.append(row)
    by = {}
    for r in rows:
        by.setdefault((r["contact"], r["speed_m_s"]), []).append(r)
    summary = []
    for (contact, v), rs in sorted(by.items()):
        r = rs[0]
        summary.append(f"- `{contact}`, v = {v:g} m/s ({len(rs)} case"
                       f"{'s' if len(rs) > 1 else ''}, the same nominal model): FE coupled "
                       f"peak {r['fe_coupled_max_m'] * 1e3:.3f} mm at "
                       f"{r['fe_coupled_t_max_s']:.2f} s vs analytic decoupled "
                       f"{r['analytic_decoupled_max_m'] * 1e3:.3f} mm at "
                       f"{r['analytic_decoupled_t_max_s']:.2f} s "
                       f"({r['fe_coupled_vs_analytic_decoupled_max_pct']:+.2f} %); largest "
                       f"difference over the history {r['max_abs_diff_rel_pct']:.2f} % of the "
                       "peak.")
    r0 = rows[0]
    return "\n".join([
        "# FE coupled vs analytic decoupled: what the Chapters 2-4 simplification costs", "",
        "Deterministic midspan deflection (m, positive downward) of each Chapter 5 case at "
        "its nominal parameters: the Chapter 5 model (50 Hermite elements, fully coupled "
        "Newmark, `deterministic.nc`), the analytic sine-mode beam with the coupled solver, "
        "and the analytic beam with the decoupled moving-load solution of Chapters 2-4. "
        "Differences are 100 (a - b) / b; `max abs diff / max` is the largest difference over "
        "the history divided by the decoupled peak. With `single_point` contact the vehicle is "
        "one constant moving force (no tyres): only the FE discretisation and the time "
        "integration differ. The `*_axles` cases carry each axle on its own tyre and show the "
        "interaction.", "",
        markdown_table(header, body),
        "Summary (every case with the same contact and speed has the same nominal response):",
        "", *summary, "",
        f"Provenance: vbi {r0['vbi_version']}, config sha256 `{r0['config_sha256']}` (the "
        f"chapter's case sections), seed {r0['seed']}.", ""])


def make_table(spec, input_paths, csv_path, md_path, vbi_version) -> None:
    rows = build_rows(spec, load_results(input_paths), vbi_version)
    write_csv(csv_path, COLUMNS, rows)
    atomic_write_text(md_path, render_markdown(spec, rows))


table_script_entry(globals(), make_table, "chapter5_fe_vs_decoupled")
