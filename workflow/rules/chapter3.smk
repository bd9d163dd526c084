# Chapter 3: interval dynamic analysis of VBI (half car of Table 3.2, v = 10 m/s; m1, m2, m_v,
# rho, E, I interval alone and all six together; IAM and vertex vs LHNPSO and uniform MC).
#
# Solver jobs: one per *group* of cases, not per case. A group is the set of cases whose ids
# differ only in their "_icr<value>" part (table3_4_icr0.01 ... table3_4_icr0.1 -> group
# table3_4; the "_axles" twins form table3_4_axles): 14 jobs for the 84 cases, since a job
# costs ~1-2 s of start-up and most cases take well under that. Caching contract as in
# common.smk, at group granularity: a job's params hold exactly its own cases' sections (minus
# label/thesis) and vbi_version, so editing one case reruns its group's job and what is built
# from that group's files, nothing else.
#
# Renderers: one job per table (chapter3_table) and per figure (chapter3_figure), so that each
# product has its own caption in the report and reruns only when its own cases change.
#
# The thesis does not state the evaluation time of Tables 3.3-3.10; workflow/scripts/
# chapter3_solve.py defines two rules, (a) the nominal peak and (b) the first time the nominal
# response equals the thesis's printed midpoint 6.03800e-3 m, and every table shows both.

CH3 = CASES.get("chapter3", {})
CH3_DIR = "results/chapter3"
#: the thesis's printed midpoint in Tables 3.4-3.10 (m), the target of evaluation rule (b)
THESIS_MIDPOINT = 6.03800e-3
#: the six interval parameters of the chapter, in the order of Tables 3.4-3.9
CH3_PARAMETERS = ["m1", "m2", "m_v", "rho", "E", "I"]


def ch3_group(case_id):
    """Group of a case: its id without the "_icr<value>" part."""
    return re.sub(r"_icr[0-9.]+", "", case_id, count=1)


CH3_GROUPS = {}
for _c in CH3:
    CH3_GROUPS.setdefault(ch3_group(_c), []).append(_c)


def ch3_contact(case_id):
    return CH3[case_id]["vehicle"].get("contact", "axles")


def ch3_param(case_id):
    """The case's interval parameter, or "all" when it has several."""
    names = list(CH3[case_id]["interval"])
    return names[0] if len(names) == 1 else "all"


def ch3_icr(case_id):
    return max(v["icr"] for v in CH3[case_id]["interval"].values())


def ch3_outputs(group):
    return [result("chapter3", c, m) for c in CH3_GROUPS[group] for m in CH3[c]["methods"]]


def ch3_case_info(case_ids):
    """What renderers need to know about each case (no physics: labels and coordinates)."""
    return {c: dict(label=CH3[c].get("label", c), contact=ch3_contact(c), param=ch3_param(c),
                    icr=ch3_icr(c), group=ch3_group(c), methods=CH3[c]["methods"])
            for c in case_ids}


def ch3_priority(group):
    """Start the costly groups first (bridge parameters: every LHNPSO particle needs a new
    modal basis; axle loads: two of them), so that two cores finish together."""
    cases = [CH3[c] for c in CH3_GROUPS[group]]
    bridge = any(set(c["interval"]) & {"E", "I", "rho", "L", "zeta"} for c in cases)
    axles = any(c["vehicle"].get("contact", "axles") == "axles" for c in cases)
    return int(bridge) * (1 + int(axles)) + len(cases[0]["interval"]) // 2


for _group, _members in CH3_GROUPS.items():

    rule:
        name:
            solve_rule_name("chapter3", _group)
        output:
            ch3_outputs(_group),
        params:
            cases={c: solver_case("chapter3", c) for c in _members},
            tasks=[[c, m] for c in _members for m in CH3[c]["methods"]],
            rule_b_target=THESIS_MIDPOINT,
            vbi_version=VBI_VERSION,
        log:
            f"results/logs/chapter3/{_group}/solve.log",
        benchmark:
            f"results/benchmarks/chapter3/{_group}.tsv"
        priority: ch3_priority(_group)
        threads: 1
        script:
            "../scripts/chapter3_solve.py"


# -- tables ---------------------------------------------------------------------------------
#: table -> kind, the group of its main (single-point) cases (the "_axles" group is shown
#: beside), the interval parameter as the thesis prints it, and ICR rows (None: all)
CH3_TABLES = {
    "table_3_3": dict(kind="lhnpso_vs_mcsm", group="table3_8", param="E",
                      printed="ΔE_F (Young's modulus alone)", icrs=[0.05, 0.08, 0.1]),
    "table_3_4": dict(kind="iam_vs_lhnpso", group="table3_4", param="m1",
                      printed="Δm_1F (front suspension mass alone)", icrs=None),
    "table_3_5": dict(kind="iam_vs_lhnpso", group="table3_5", param="m2",
                      printed="Δm_2F (rear suspension mass alone)", icrs=None),
    "table_3_6": dict(kind="iam_vs_lhnpso", group="table3_6", param="m_v",
                      printed="Δm_vF (sprung mass alone; printed 'Δm_wF')", icrs=None),
    "table_3_7": dict(kind="iam_vs_lhnpso", group="table3_7", param="rho",
                      printed="Δρ_F (mass per unit length alone)", icrs=None),
    "table_3_8": dict(kind="iam_vs_lhnpso", group="table3_8", param="E",
                      printed="ΔE_F (Young's modulus alone)", icrs=None),
    "table_3_9": dict(kind="iam_vs_lhnpso", group="table3_9", param="I",
                      printed="ΔI_F (moment of inertia alone; printed 'ΔM_F')", icrs=None),
    "table_3_10": dict(kind="iam_vs_lhnpso", group="table3_10", param="all",
                       printed="ICR of all (m1, m2, m_v, rho, E, I)", icrs=None),
}
#: methods each table kind reads
CH3_TABLE_FILES = {"iam_vs_lhnpso": ["iam", "vertex", "lhnpso"],
                   "lhnpso_vs_mcsm": ["iam", "vertex", "lhnpso", "mcsm_interval"]}


def ch3_table_cases(table):
    spec = CH3_TABLES[table]
    members = CH3_GROUPS.get(spec["group"], []) + CH3_GROUPS.get(spec["group"] + "_axles", [])
    need = CH3_TABLE_FILES[spec["kind"]]
    return [c for c in members
            if (spec["icrs"] is None or any(abs(ch3_icr(c) - x) < 1e-12 for x in spec["icrs"]))
            and all(m in CH3[c]["methods"] for m in need)]


CH3_TABLE_LIST = [t for t in CH3_TABLES if ch3_table_cases(t)]


def ch3_table_inputs(wildcards):
    need = CH3_TABLE_FILES[CH3_TABLES[wildcards.table]["kind"]]
    return [result("chapter3", c, m) for c in ch3_table_cases(wildcards.table) for m in need]


def ch3_table_spec(wildcards):
    t = wildcards.table
    cases = ch3_table_cases(t)
    spec = dict(CH3_TABLES[t], name=t, thesis=t[len("table_"):].replace("_", "."))
    spec["cases"] = ch3_case_info(cases)
    spec["config_sha256"] = sections_sha256("chapter3", cases)
    spec["seed"] = sorted({CH3[c]["seed"] for c in cases})
    return spec


# -- figures --------------------------------------------------------------------------------
_CH3_SINGLE = [f"table3_{n}" for n in range(4, 10)]  # groups of the single parameters
CH3_FIGURES = {
    "fig_3_3": dict(kind="midpoint", groups=_CH3_SINGLE, files=["iam", "vertex"],
                    title="Fig 3.3: midpoint of the midspan deflection vs ICR "
                          "(single-point load, v = 10 m/s)"),
    "fig_3_4": dict(kind="width", groups=_CH3_SINGLE, files=["iam", "vertex"],
                    title="Fig 3.4: interval width (half-width) of the midspan deflection vs "
                          "ICR: (a) vehicle, (b) bridge parameters"),
    "fig_3_5": dict(kind="mc", cases=["table3_10_icr0.1"],
                    files=["iam", "vertex", "lhnpso", "mcsm_interval"],
                    title="Fig 3.5: IAM vs Monte Carlo, all six parameters interval, ICR 0.1"),
    **{f"fig_3_{6 + i}": dict(kind="convergence", cases=[f"table3_{4 + i}_icr0.1"],
                              files=["lhnpso", "iam", "vertex"],
                              title=f"Fig 3.{6 + i}: LHNPSO convergence, ICR({p}) = 0.1, "
                                    "single-point load")
       for i, p in enumerate(CH3_PARAMETERS + ["all six"])},
    "fig_3_13": dict(kind="bounds_vs_icr", groups=_CH3_SINGLE + ["table3_10"],
                     files=["iam", "lhnpso"],
                     title="Fig 3.13: bounds by IAM and LHNPSO vs ICR (single-point load)"),
}


def ch3_figure_cases(figure):
    spec = CH3_FIGURES[figure]
    if "cases" in spec:
        return [c for c in spec["cases"] if c in CH3]
    return [c for g in spec["groups"] for c in CH3_GROUPS.get(g, [])]


def _ch3_have_figure(figure):
    spec = CH3_FIGURES[figure]
    cases = ch3_figure_cases(figure)
    return bool(cases) and all(m in CH3[c]["methods"] for c in cases for m in spec["files"])


CH3_FIGURE_LIST = [f for f in CH3_FIGURES if _ch3_have_figure(f)]
_ch3_skipped = [x for x in list(CH3_TABLES) + list(CH3_FIGURES)
                if x not in CH3_TABLE_LIST + CH3_FIGURE_LIST]
if CH3 and _ch3_skipped:
    print(f"vbi: chapter3: skipping {', '.join(_ch3_skipped)} (their cases are not in the "
          "config)", file=sys.stderr)


def ch3_figure_inputs(wildcards):
    spec = CH3_FIGURES[wildcards.figure]
    return [result("chapter3", c, m) for c in ch3_figure_cases(wildcards.figure)
            for m in spec["files"]]


def ch3_figure_spec(wildcards):
    spec = dict(CH3_FIGURES[wildcards.figure], name=wildcards.figure)
    spec["cases"] = ch3_case_info(ch3_figure_cases(wildcards.figure))
    spec["thesis_midpoint"] = THESIS_MIDPOINT
    return spec


_CH3_METHODS = "IAM (Eqs 3.5-3.6, first order), the vertex method, LHNPSO and uniform MC"


def ch3_figure_caption(wildcards):
    return report_caption("chapter3", CH3_FIGURES[wildcards.figure]["title"],
                          ch3_figure_cases(wildcards.figure),
                          f"Ours: {_CH3_METHODS}, as drawn; decoupled modal solution. "
                          "Differences to the thesis: ERRATA.md of the chapter.")


def ch3_table_caption(wildcards):
    spec = CH3_TABLES[wildcards.table]
    n = wildcards.table[len("table_"):].replace("_", ".")
    return report_caption("chapter3", f"Table {n}: bounds of the midspan deflection, interval "
                          f"{spec['printed']}", ch3_table_cases(wildcards.table),
                          f"Ours ({_CH3_METHODS} where the table has it) beside the thesis's "
                          "values, at both evaluation rules (nominal peak; nominal = the "
                          "thesis's midpoint 6.038 mm), single-point and axle loads.")


# -- ERRATA ---------------------------------------------------------------------------------
def ch3_errata_cases():
    """The all-parameter cases at the smallest ICR (their IAM files carry the elasticities)."""
    out = []
    for g in ("table3_10", "table3_10_axles"):
        members = CH3_GROUPS.get(g, [])
        if members:
            out.append(min(members, key=ch3_icr))
    return out


def ch3_errata_spec(wildcards):
    cases = ch3_errata_cases()
    return dict(cases=ch3_case_info(cases),
                nominal={c: dict(vehicle=CH3[c]["vehicle"], bridge=CH3[c]["bridge"],
                                 speed=CH3[c]["speed"], x=CH3[c]["x"]) for c in cases},
                thesis_midpoint=THESIS_MIDPOINT)


localrules:
    chapter3,
    chapter3_figure,
    chapter3_table,
    chapter3_errata,


rule chapter3_table:
    """One of Tables 3.3-3.10 at both evaluation rules, single-point and axle loads, ours vs
    thesis."""
    input:
        ch3_table_inputs,
    output:
        csv=in_report(f"{CH3_DIR}/tables/{{table}}.csv", "chapter3", "Tables"),
        md=f"{CH3_DIR}/tables/{{table}}.md",
    params:
        spec=ch3_table_spec,
        caption=ch3_table_caption,
        vbi_version=VBI_VERSION,
    wildcard_constraints:
        table=_any_wildcard(CH3_TABLE_LIST),
    log:
        "results/logs/chapter3/tables/{table}.log",
    script:
        "../scripts/chapter3_table.py"


rule chapter3_figure:
    """Figs 3.3-3.13, PNG + PDF (deterministic metadata)."""
    input:
        ch3_figure_inputs,
    output:
        png=in_report(f"{CH3_DIR}/figures/{{figure}}.png", "chapter3", "Figures"),
        pdf=f"{CH3_DIR}/figures/{{figure}}.pdf",
    params:
        spec=ch3_figure_spec,
        caption=ch3_figure_caption,
        vbi_version=VBI_VERSION,
    wildcard_constraints:
        figure=_any_wildcard(CH3_FIGURE_LIST),
    log:
        "results/logs/chapter3/figures/{figure}.log",
    script:
        "../scripts/chapter3_figure.py"


rule chapter3_errata:
    """results/chapter3/ERRATA.md: each disagreement with the thesis, why, with our numbers."""
    input:
        tables=expand(f"{CH3_DIR}/tables/{{table}}.csv", table=CH3_TABLE_LIST),
        iam=[result("chapter3", c, "iam") for c in ch3_errata_cases()],
        mc=[result("chapter3", c, m) for c in CH3_FIGURES["fig_3_5"]["cases"] if c in CH3
            and "mcsm_interval" in CH3[c]["methods"] for m in ("iam", "vertex", "mcsm_interval")],
    output:
        in_report(f"{CH3_DIR}/ERRATA.md", "chapter3", "Errata"),
    params:
        spec=ch3_errata_spec,
        caption=errata_caption("chapter3"),
        vbi_version=VBI_VERSION,
    log:
        "results/logs/chapter3/errata.log",
    script:
        "../scripts/chapter3_errata.py"


rule chapter3:
    """Everything Chapter 3 promises: NetCDF per case and method, tables, figures, ERRATA."""
    input:
        [p for g in CH3_GROUPS for p in ch3_outputs(g)],
        expand(f"{CH3_DIR}/tables/{{table}}.{{ext}}", table=CH3_TABLE_LIST, ext=["csv", "md"]),
        expand(f"{CH3_DIR}/figures/{{figure}}.{{ext}}", figure=CH3_FIGURE_LIST,
               ext=["png", "pdf"]),
        [f"{CH3_DIR}/ERRATA.md"] if CH3_TABLE_LIST else [],
