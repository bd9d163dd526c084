"""One of Tables 2.4-2.10: std of the midspan deflection, ours vs the thesis (rule
``chapter2_table``).

Columns per evaluation time: our RVFMM (1st order), RVFMM2 (2nd order) and MCSM with its
standard error, RVFMM-vs-MCSM difference, the thesis's RVFMM and MCSM (as printed, from the
package data ``vbi.data.thesis``), its printed difference, and ours-vs-thesis differences; a
wall-time row puts our measured times beside the thesis's. Differences are
``100 (a - b) / b`` with MCSM (ours) or the thesis's value as ``b``.

Outside Snakemake::

    python workflow/scripts/chapter2_table.py SPEC.json OUT.csv OUT.md rvfmm.nc rvfmm2.nc mcsm.nc
"""

import math

from wfutil import load_results, table_script_entry

from vbi.report import (
    atomic_write_text,
    fmt_sig,
    markdown_table,
    nearest_index,
    pct_diff,
    thesis_compute_times,
    thesis_values,
    write_csv,
)

COLUMNS = [
    "table", "case", "quantity", "time_s", "unit",
    "rvfmm", "rvfmm2", "mcsm", "mcsm_se",
    "rvfmm_vs_mcsm_pct", "rvfmm2_vs_mcsm_pct",
    "thesis_rvfmm", "thesis_mcsm", "thesis_difference_pct",
    "rvfmm_vs_thesis_pct", "mcsm_vs_thesis_pct", "thesis_over_ours_rvfmm",
    "note", "vbi_version", "config_sha256", "seed", "samples_mc",
]


def _pct(x: float) -> str:
    return "-" if not math.isfinite(x) else f"{x:+.2f} %"


def _secs(s: float) -> str:
    return f"{s:.3g} s"


def build_rows(spec: dict, res: dict, vbi_version: str) -> list[dict]:
    """The CSV rows (4 std rows and a wall-time row)."""
    (case,) = {spec["case"]}
    r = res[case]
    mc = r["mcsm"]
    t = [float(x) for x in mc["time"].values]
    dt = t[1] - t[0]
    th = thesis_values(spec["thesis"], "std")
    th_diff = thesis_values(spec["thesis"], "difference_percent").get("", {})
    common = dict(table=spec["thesis"], case=case, vbi_version=vbi_version,
                  config_sha256=spec["config_sha256"], seed=spec["seed"],
                  samples_mc=int(mc.attrs.get("samples_mc", 0)))
    rows = []
    for tt in spec["times"]:
        k = nearest_index(t, tt, 0.5 * dt + 1e-9)
        ours = {m: float(r[m]["std"].values[k]) for m in ("rvfmm", "rvfmm2", "mcsm") if m in r}
        tr, tm = th.get("RVFMM", {}).get(tt), th.get("MCSM", {}).get(tt)
        rows.append(dict(
            common, quantity="std", time_s=tt, unit="m", **ours,
            mcsm_se=float(mc["std_se"].values[k]),
            rvfmm_vs_mcsm_pct=pct_diff(ours["rvfmm"], ours["mcsm"]),
            rvfmm2_vs_mcsm_pct=pct_diff(ours.get("rvfmm2"), ours["mcsm"]),
            thesis_rvfmm=tr, thesis_mcsm=tm, thesis_difference_pct=th_diff.get(tt),
            rvfmm_vs_thesis_pct=pct_diff(ours["rvfmm"], tr),
            mcsm_vs_thesis_pct=pct_diff(ours["mcsm"], tm),
            thesis_over_ours_rvfmm=(tr / ours["rvfmm"]) if tr else None,
            note=(f"evaluated at t = {t[k]:g} s" if abs(t[k] - tt) > 1e-9 else "")))
    ct = thesis_compute_times(spec["thesis"])
    printed = ", ".join(f"{m} {v:g} {u}" for m, (v, u, _) in ct.items())
    rows.append(dict(
        common, quantity="wall_time", unit="s",
        **{m: float(r[m].attrs["wall_time_s"]) for m in ("rvfmm", "rvfmm2", "mcsm") if m in r},
        thesis_rvfmm=ct.get("RVFMM", (None, None, None))[2],
        thesis_mcsm=ct.get("MCSM", (None, None, None))[2],
        note=(f"thesis printed {printed} (HP Compaq dc7800, Core 2 Duo E8400; thesis "
              "converted to s here); ours measured on this machine")))
    return rows


def render_markdown(spec: dict, rows: list[dict]) -> str:
    std = [r for r in rows if r["quantity"] == "std"]
    wall = next(r for r in rows if r["quantity"] == "wall_time")
    ct = thesis_compute_times(spec["thesis"])
    n = std[0]["samples_mc"]

    def line(label, key, fmt=fmt_sig, wall_cell=""):
        return [label] + [fmt(r.get(key)) for r in std] + [wall_cell]

    def thesis_wall(method):
        if method not in ct:
            return ""
        v, unit, _ = ct[method]
        return f"{v:g} {'h' if unit == 'hours' else 's'} (printed)"

    body = [
        line("RVFMM, 1st order (ours)", "rvfmm", wall_cell=_secs(wall["rvfmm"])),
        line("RVFMM, 2nd order (ours)", "rvfmm2",
             wall_cell=_secs(wall["rvfmm2"]) if wall.get("rvfmm2") else ""),
        [f"MCSM (ours, n = {n}) ± SE"]
        + [f"{fmt_sig(r['mcsm'])} ± {fmt_sig(r['mcsm_se'], 2)}" for r in std]
        + [_secs(wall["mcsm"])],
        line("RVFMM vs MCSM (ours)", "rvfmm_vs_mcsm_pct", _pct),
        line("RVFMM2 vs MCSM (ours)", "rvfmm2_vs_mcsm_pct", _pct),
        line("RVFMM (thesis)", "thesis_rvfmm", wall_cell=thesis_wall("RVFMM")),
        line("MCSM (thesis, n = 10000)", "thesis_mcsm", wall_cell=thesis_wall("MCSM")),
        line("difference (thesis, as printed)", "thesis_difference_pct",
             lambda x: "-" if x is None else f"{x:g} %"),
        line("RVFMM: ours vs thesis", "rvfmm_vs_thesis_pct", _pct),
        line("MCSM: ours vs thesis", "mcsm_vs_thesis_pct", _pct),
    ]
    header = ["std of W(20 m, t) (m)"] + [f"t = {r['time_s']:g} s" for r in std] + ["wall time"]
    c = std[0]
    return "\n".join([
        f"# Table {spec['thesis']}: standard deviation of the midspan deflection",
        "",
        f"{spec['label']}. Thesis caption: {spec['printed']}"
        + (f"; here {spec['read']}." if spec["read"] != spec["printed"] else "."),
        "Quarter car of Tables 2.2/2.3 on a smooth road, decoupled modal solution "
        "(Eqs 2.26-2.29), deflection positive downward.",
        "",
        markdown_table(header, body),
        "Differences are 100 (a - b) / b with b = our MCSM or the thesis's value. The thesis's "
        "wall times are hours of MATLAB on a 2008 desktop; ours are measured here. Why ours "
        "and the thesis's differ: see ../ERRATA.md.",
        "",
        f"Provenance: case `{c['case']}`, vbi {c['vbi_version']}, config sha256 "
        f"`{c['config_sha256']}` (case section), seed {c['seed']}, MCSM n = {n}.",
        "",
    ])


def make_table(spec, input_paths, csv_path, md_path, vbi_version) -> None:
    rows = build_rows(spec, load_results(input_paths), vbi_version)
    write_csv(csv_path, COLUMNS, rows)
    atomic_write_text(md_path, render_markdown(spec, rows))


table_script_entry(globals(), make_table, "chapter2_table")
