"""How good is the thesis's decoupled approximation? (rule ``chapter2_coupled_vs_decoupled``)

For every Chapter 2 case: the maximum (downward) midspan deflection and its time from the
decoupled moving-load solution (Eqs 2.16/2.26/2.32, vehicle mass neglected against the bridge
mass) and from the fully coupled VBI solver, their relative difference
``100 (decoupled - coupled) / coupled``, and the largest difference over the whole history
relative to the coupled peak.

Outside Snakemake::

    python workflow/scripts/chapter2_coupled.py SPEC.json OUT.csv OUT.md NC...
"""

from pathlib import Path

import numpy as np
from wfutil import load_results, table_script_entry

from vbi.report import atomic_write_text, markdown_table, pct_diff, write_csv

COLUMNS = [
    "case", "label", "vehicle", "speed_m_s", "road",
    "decoupled_max_m", "decoupled_t_max_s", "coupled_max_m", "coupled_t_max_s",
    "max_rel_diff_pct", "t_max_shift_s", "history_max_abs_diff_pct_of_peak",
    "decoupled_max_force_N", "coupled_max_force_N",
    "vbi_version", "config_sha256",
]


def build_rows(spec: dict, res: dict, vbi_version: str) -> list[dict]:
    rows = []
    for case, info in spec["cases"].items():
        dec = res[case][Path(info["reference"]).stem]
        cpl = res[case]["deterministic_coupled"]
        wd, wc = dec["deflection"].values, cpl["deflection"].values
        td, tc = dec["time"].values, cpl["time"].values
        kd, kc = int(np.argmax(wd)), int(np.argmax(wc))
        n = min(wd.size, wc.size)
        rows.append(dict(
            case=case, label=info["label"], vehicle=info["vehicle"],
            speed_m_s=float(dec.attrs["speed"]), road=info["road"],
            decoupled_max_m=float(wd[kd]), decoupled_t_max_s=float(td[kd]),
            coupled_max_m=float(wc[kc]), coupled_t_max_s=float(tc[kc]),
            max_rel_diff_pct=pct_diff(float(wd[kd]), float(wc[kc])),
            t_max_shift_s=float(td[kd] - tc[kc]),
            history_max_abs_diff_pct_of_peak=float(
                100 * np.max(np.abs(wd[:n] - wc[:n])) / abs(wc[kc])),
            decoupled_max_force_N=float(np.max(dec["contact_force"].values)),
            coupled_max_force_N=float(np.max(cpl["contact_force"].values)),
            vbi_version=vbi_version, config_sha256=spec["config_sha256"]))
    return rows


def render_markdown(spec: dict, rows: list[dict]) -> str:
    body = [[f"`{r['case']}`", r["label"], f"{1e3 * r['decoupled_max_m']:.4f}",
             f"{r['decoupled_t_max_s']:.3f}", f"{1e3 * r['coupled_max_m']:.4f}",
             f"{r['coupled_t_max_s']:.3f}", f"{r['max_rel_diff_pct']:+.2f} %",
             f"{r['history_max_abs_diff_pct_of_peak']:.2f} %",
             f"{r['decoupled_max_force_N'] / 1e3:.1f}", f"{r['coupled_max_force_N'] / 1e3:.1f}"]
            for r in rows]
    header = ["case", "description", "decoupled max (mm)", "at t (s)", "coupled max (mm)",
              "at t (s)", "decoupled vs coupled", "max history diff / peak",
              "max force, decoupled (kN)", "max force, coupled (kN)"]
    worst = max(rows, key=lambda r: abs(r["max_rel_diff_pct"]), default=None)
    summary = (f"Largest difference of the peaks: {worst['max_rel_diff_pct']:+.2f} % "
               f"(`{worst['case']}`)." if worst else "")
    return "\n".join([
        "# Chapter 2: decoupled (thesis) vs coupled vehicle-bridge interaction",
        "",
        "Deterministic midspan deflection (positive downward) of every Chapter 2 case with "
        "nominal parameters. *Decoupled*: the thesis's moving-load solution, vehicle mass "
        "neglected against the bridge mass (Eqs 2.16, 2.26, 2.32). *Coupled*: vehicle and "
        "bridge solved together (modal coordinates, Newmark-beta). Relative difference = "
        "100 (decoupled - coupled) / coupled; the last column is the largest |decoupled - "
        "coupled| over the whole history, as a percentage of the coupled peak. Forces: the largest "
        "force of the tyre on the deck (decoupled: Eq 2.32's (m_s + m_u) g + k_t r + c_t dr/dt; "
        "coupled: the tyre force of the interacting system).",
        "",
        markdown_table(header, body, align="llrrrrrrrr"),
        summary,
        "",
        f"Provenance: vbi {rows[0]['vbi_version'] if rows else ''}, config sha256 "
        f"`{spec['config_sha256']}` (all Chapter 2 case sections), seed(s) "
        f"{', '.join(map(str, spec.get('seed', [])))}.",
        "",
    ])


def make_comparison(spec, input_paths, csv_path, md_path, vbi_version) -> None:
    rows = build_rows(spec, load_results(input_paths), vbi_version)
    write_csv(csv_path, COLUMNS, rows)
    atomic_write_text(md_path, render_markdown(spec, rows))


table_script_entry(globals(), make_comparison, "chapter2_coupled")
