# Chapter 2: probabilistic dynamic analysis of VBI (moving sprung mass, quarter car; RVFMM vs
# MCSM; smooth and rough road). Solver jobs come from common.smk (one per case); this file
# renders the chapter's figures, tables and ERRATA.md from their NetCDF files.
#
# Case ids name what they make (config/config.yaml): fig2_3 ... fig2_11, table2_4 ...
# table2_10 (which also feed Figs 2.12-2.14), fig2_15, fig2_16_{smooth,rough} (Figs 2.16,
# 2.18) and fig2_17_{smooth,rough}. A product whose cases are missing from the config is
# skipped with a warning, so a trimmed config still runs.

CH2 = CASES.get("chapter2", {})
CH2_DIR = "results/chapter2"
RANDOM_FILES = ["rvfmm", "rvfmm2", "mcsm"]

#: figure -> kind (how workflow/scripts/chapter2_figure.py draws it), cases, title, panels
FIGURES = {
    "fig_2_3": dict(kind="deterministic", cases=["fig2_3"],
                    title="Fig 2.3: midspan deflection, moving sprung mass, v = 5 m/s"),
    "fig_2_4": dict(kind="deterministic", cases=["fig2_4"],
                    title="Fig 2.4: midspan deflection, moving sprung mass, v = 10 m/s"),
    **{f"fig_2_{n}": dict(kind="std", cases=[f"fig2_{n}"],
                          title=f"Fig 2.{n}: std of the midspan deflection, sprung mass, "
                                f"v = 10 m/s, {what}")
       for n, what in ((5, "COV(m_v) = 0.1"), (6, "COV(rho) = 0.1"), (7, "COV(E) = 0.1"),
                       (8, "COV(I) = 0.1"), (9, "COV(m_v, rho, E, I) = 0.1"))},
    "fig_2_10": dict(kind="deterministic", cases=["fig2_10"],
                     title="Fig 2.10: midspan deflection, quarter car, v = 5 m/s"),
    "fig_2_11": dict(kind="deterministic", cases=["fig2_11"],
                     title="Fig 2.11: midspan deflection, quarter car, v = 20 m/s"),
    "fig_2_12": dict(kind="std_panels",
                     cases=["table2_5", "table2_4", "table2_7", "table2_6", "table2_8",
                            "table2_9"],
                     panels=["(a) COV of sprung mass m_s = 0.05",
                             "(b) COV of unsprung mass m_u = 0.05",
                             "(c) COV of mass per unit length rho = 0.05",
                             "(d) COV of Young's modulus E = 0.05",
                             "(e) COV of moment of inertia I = 0.05",
                             "(f) COV of all (m_s, m_u, rho, E, I) = 0.05"],
                     title="Fig 2.12: std of the midspan deflection, quarter car, v = 5 m/s"),
    "fig_2_13": dict(kind="std", cases=["table2_10"],
                     title="Fig 2.13: std of the midspan deflection, quarter car, v = 5 m/s, "
                           "COV(all) = 0.1"),
    "fig_2_14": dict(kind="mean", cases=["table2_10"],
                     title="Fig 2.14: mean midspan deflection, quarter car, v = 5 m/s, "
                           "COV(all) = 0.1"),
    "fig_2_15": dict(kind="contact_force", cases=["fig2_15"],
                     title="Fig 2.15: interaction force, quarter car on a rough road, "
                           "v = 5 m/s"),
    "fig_2_16": dict(kind="mean_roads", cases=["fig2_16_smooth", "fig2_16_rough"],
                     title="Fig 2.16: mean midspan deflection, smooth vs rough road, "
                           "v = 5 m/s"),
    "fig_2_17": dict(kind="mean_roads", cases=["fig2_17_smooth", "fig2_17_rough"],
                     title="Fig 2.17: mean midspan deflection, smooth vs rough road, "
                           "v = 20 m/s"),
    "fig_2_18": dict(kind="std_roads", cases=["fig2_16_smooth", "fig2_16_rough"],
                     title="Fig 2.18: std of the midspan deflection, smooth vs rough road, "
                           "v = 5 m/s"),
}

#: which outputs of each case a figure kind reads
FIGURE_FILES = {
    "deterministic": ["@decoupled", "deterministic_coupled"],
    "contact_force": ["@decoupled", "deterministic_coupled"],
    "mean_roads": RANDOM_FILES + ["deterministic_coupled"],
}

#: table -> case; the thesis's random variable as printed and as read
TABLES = {
    "table_2_4": dict(case="table2_4", printed="COV(m1) = 0.05",
                      read="COV(m_u) = 0.05: 'm1' read as the unsprung mass m_u (the small std)"),
    "table_2_5": dict(case="table2_5", printed="COV(m2) = 0.05",
                      read="COV(m_s) = 0.05: 'm2' read as the sprung mass m_s"),
    "table_2_6": dict(case="table2_6", printed="COV(E) = 0.05", read="COV(E) = 0.05"),
    "table_2_7": dict(case="table2_7", printed="COV(rho) = 0.05", read="COV(rho) = 0.05"),
    "table_2_8": dict(case="table2_8", printed="COV(I) = 0.05", read="COV(I) = 0.05"),
    "table_2_9": dict(case="table2_9", printed="COV(all) = 0.05",
                      read="COV(m_s, m_u, rho, E, I) = 0.05"),
    "table_2_10": dict(case="table2_10", printed="COV(all) = 0.1",
                       read="COV(m_s, m_u, rho, E, I) = 0.1"),
}
TABLE_TIMES = [1.6, 2.8, 3.6, 4.4]  # s, the thesis's evaluation times (Tables 2.4-2.10)


def _have(cases):
    return all(c in CH2 for c in cases)


CH2_FIGURES = [f for f, s in FIGURES.items() if _have(s["cases"])]
CH2_TABLES = [t for t, s in TABLES.items() if _have([s["case"]])]
_skipped = [f for f in FIGURES if f not in CH2_FIGURES] + [t for t in TABLES
                                                            if t not in CH2_TABLES]
if CH2 and _skipped:
    print(f"vbi: chapter2: skipping {', '.join(_skipped)} (their cases are not in the config)",
          file=sys.stderr)


def figure_inputs(wildcards):
    spec = FIGURES[wildcards.figure]
    names = FIGURE_FILES.get(spec["kind"], RANDOM_FILES)
    out = []
    for c in spec["cases"]:
        for n in names:
            out += ([reference("chapter2", c, "decoupled")] if n == "@decoupled"
                    else case_results("chapter2", c, [n]))
    return out


def figure_spec(wildcards):
    spec = dict(FIGURES[wildcards.figure], name=wildcards.figure)
    spec["labels"] = {c: CH2[c].get("label", c) for c in spec["cases"]}
    spec["references"] = {c: reference("chapter2", c, "decoupled") for c in spec["cases"]}
    spec["vehicles"] = {c: CH2[c]["vehicle"] for c in spec["cases"]}
    return spec


def table_inputs(wildcards):
    return case_results("chapter2", TABLES[wildcards.table]["case"], RANDOM_FILES)


def table_spec(wildcards):
    spec = dict(TABLES[wildcards.table], name=wildcards.table,
                thesis=wildcards.table[len("table_"):].replace("_", "."), times=TABLE_TIMES)
    spec["label"] = CH2[spec["case"]].get("label", spec["case"])
    spec["config_sha256"] = sections_sha256("chapter2", [spec["case"]])
    spec["seed"] = CH2[spec["case"]]["seed"]
    return spec


def comparison_inputs(wildcards):
    return [reference("chapter2", c, s) for c in CH2 for s in ("decoupled", "coupled")]


def _road(case):
    road = case.get("road")
    if not road:
        return "smooth"
    return (f"A_r = {road['A_r']:g}" if "A_r" in road else f"ISO {road['class']}") + (
        f", {road['n_harmonics']} harmonics")


def comparison_spec(wildcards):
    return dict(cases={c: {"label": CH2[c].get("label", c),
                           "vehicle": CH2[c]["vehicle"]["model"], "road": _road(CH2[c]),
                           "reference": reference("chapter2", c, "decoupled")} for c in CH2},
                config_sha256=sections_sha256("chapter2", list(CH2)),
                seed=sorted({CH2[c]["seed"] for c in CH2}))


def ch2_figure_caption(wildcards):
    spec = FIGURES[wildcards.figure]
    return report_caption("chapter2", spec["title"], spec["cases"],
                          "Ours: decoupled modal solution (Eqs 2.26-2.29) with RVFMM first and "
                          "second order and MCSM; the fully coupled response "
                          "where drawn. Differences to the thesis: ERRATA.md of the chapter.")


def ch2_table_caption(wildcards):
    spec = TABLES[wildcards.table]
    n = wildcards.table[len("table_"):].replace("_", ".")
    return report_caption("chapter2", f"Table {n}: std of the midspan deflection at t = "
                          f"{', '.join(map(str, TABLE_TIMES))} s, thesis caption "
                          f"{spec['printed']}", [spec["case"]],
                          f"Read as {spec['read']}. Ours (RVFMM, RVFMM2, MCSM with its standard "
                          "error) beside the thesis's RVFMM and MCSM, differences in %.")


def ch2_comparison_caption(wildcards):
    return report_caption("chapter2", "Decoupled (the thesis's model) vs fully coupled VBI: "
                          "maximum midspan deflection and its time, every Chapter 2 case",
                          list(CH2), "Ours, beyond the thesis (no thesis table).")


def _any_wildcard(names):
    return "|".join(re.escape(n) for n in names) or "(?!x)x"


localrules:
    chapter2,
    chapter2_figure,
    chapter2_table,
    chapter2_coupled_vs_decoupled,
    chapter2_errata,


rule chapter2_figure:
    """One thesis figure, PNG + PDF (deterministic metadata)."""
    input:
        figure_inputs,
    output:
        png=in_report(f"{CH2_DIR}/figures/{{figure}}.png", "chapter2", "Figures"),
        pdf=f"{CH2_DIR}/figures/{{figure}}.pdf",
    params:
        spec=figure_spec,
        caption=ch2_figure_caption,
        vbi_version=VBI_VERSION,
    wildcard_constraints:
        figure=_any_wildcard(CH2_FIGURES),
    log:
        f"results/logs/chapter2/figures/{{figure}}.log",
    script:
        "../scripts/chapter2_figure.py"


rule chapter2_table:
    """Tables 2.4-2.10: std at t = 1.6, 2.8, 3.6, 4.4 s, ours (RVFMM, RVFMM2, MCSM) vs thesis."""
    input:
        table_inputs,
    output:
        csv=in_report(f"{CH2_DIR}/tables/{{table}}.csv", "chapter2", "Tables"),
        md=f"{CH2_DIR}/tables/{{table}}.md",
    params:
        spec=table_spec,
        caption=ch2_table_caption,
        vbi_version=VBI_VERSION,
    wildcard_constraints:
        table=_any_wildcard(CH2_TABLES),
    log:
        f"results/logs/chapter2/tables/{{table}}.log",
    script:
        "../scripts/chapter2_table.py"


rule chapter2_coupled_vs_decoupled:
    """Max deflection and its time, decoupled (the thesis's model) vs fully coupled VBI."""
    input:
        comparison_inputs,
    output:
        csv=in_report(f"{CH2_DIR}/tables/coupled_vs_decoupled.csv", "chapter2", "Tables"),
        md=f"{CH2_DIR}/tables/coupled_vs_decoupled.md",
    params:
        spec=comparison_spec,
        caption=ch2_comparison_caption,
        vbi_version=VBI_VERSION,
    log:
        "results/logs/chapter2/tables/coupled_vs_decoupled.log",
    script:
        "../scripts/chapter2_coupled.py"


rule chapter2_errata:
    """results/chapter2/ERRATA.md: each disagreement with the thesis and why, with our numbers."""
    input:
        tables=expand(f"{CH2_DIR}/tables/{{table}}.csv", table=CH2_TABLES),
        comparison=f"{CH2_DIR}/tables/coupled_vs_decoupled.csv",
    output:
        in_report(f"{CH2_DIR}/ERRATA.md", "chapter2", "Errata"),
    params:
        caption=errata_caption("chapter2"),
        vbi_version=VBI_VERSION,
    log:
        "results/logs/chapter2/errata.log",
    script:
        "../scripts/chapter2_errata.py"


rule chapter2:
    """Everything Chapter 2 promises: NetCDF per case and method, figures, tables, ERRATA."""
    input:
        [p for c in CH2 for p in solver_outputs("chapter2", c).values()],
        expand(f"{CH2_DIR}/figures/{{figure}}.{{ext}}", figure=CH2_FIGURES, ext=["png", "pdf"]),
        expand(f"{CH2_DIR}/tables/{{table}}.{{ext}}", table=CH2_TABLES, ext=["csv", "md"]),
        expand(f"{CH2_DIR}/tables/coupled_vs_decoupled.{{ext}}", ext=["csv", "md"]) if CH2 else [],
        [f"{CH2_DIR}/ERRATA.md"] if CH2 else [],
