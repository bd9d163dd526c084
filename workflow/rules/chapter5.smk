# Chapter 5: hybrid random-interval dynamic analysis of VBI on a finite-element bridge (half
# car of Table 5.1 + Table 3.2's I_v, a1, a2, S; 50 Hermite elements, Table 5.2; fully coupled
# Newmark solver; rho, E, I Gaussian, m1, m2, m_v interval; RIPM vs HSM).
#
# Jobs per case:
#   solve_chapter5_<case>  every method of the case except HSM (deterministic = the FE coupled
#                          response, ripm = first-order RIPM, Eq 5.48), plus
#                          ripm2.nc (second order: vertex extremes of the second-order inner
#                          moments, vbi.uq.hybrid.optimised_bounds(order=2); ours, beyond the
#                          thesis) for every case listing ripm, and the deterministic response
#                          of an analytic-beam copy of the case with the decoupled solver (the
#                          Chapters 2-4 model) and with the coupled solver (which separates the
#                          FE discretisation from the interaction), for the comparison table;
#   chapter5_hsm           the HSM (outer interval samples, vertices first, x inner Monte Carlo
#                          of the random parameters, a real nested simulation of the coupled FE
#                          model), split by the chapter's `shards: N` into N jobs writing
#                          temporary results/chapter5/<case>/hsm.shard-<i>-of-<N>.nc, merged by
#                          `chapter5_hsm_merge` into hsm.nc (min of the lower, max of the upper
#                          bounds: exact, every shard uses the same inner samples; bit for bit
#                          the unsharded result when hsm_inner >= 1000, else to round-off);
#                          with N = 1 chapter5_hsm writes hsm.nc itself.
# Products: Tables 5.3-5.10 (the single-point case, as the thesis, with its two-axle twin
# `<case>_axles` beside), fe_coupled_vs_analytic_decoupled, ripm_first_vs_second_vs_hsm,
# Figures 5.2-5.17, ERRATA.md. A product whose cases are missing from the config is skipped
# with a warning, so a trimmed config still runs.
#
# Caching contract as in common.smk: each job's params hold only its own case section (minus
# label/thesis) and vbi_version; editing one case reruns that case's jobs and the products
# built from its files; relabelling re-renders only.

import math

CH5 = CASES.get("chapter5", {})
CH5_DIR = "results/chapter5"
CH5_SHARDS = int(VALID_CONFIG["chapters"].get("chapter5", {}).get("shards", 1))

CH5_HSM = [c for c in CH5 if "hsm" in CH5[c]["methods"]]
#: the deterministic references every case gets: output name -> (beam, solver)
CH5_REFERENCES = {"deterministic_analytic_coupled": ("analytic", "coupled"),
                  "deterministic_decoupled": ("analytic", "decoupled")}


def ch5_contact(case_id):
    return CH5[case_id]["vehicle"].get("contact", "axles")


def ch5_tasks(case_id):
    """[[output name, kind, method or solver], ...] of one case's solve job."""
    methods = CH5[case_id]["methods"]
    tasks = [[m, "method", m] for m in methods if m != "hsm"]
    if "deterministic" not in methods:
        tasks.append(["deterministic", "method", "deterministic"])
    if "ripm" in methods and "ripm2" not in methods:
        tasks.append(["ripm2", "method", "ripm2"])
    tasks += [[name, "analytic", solver] for name, (_, solver) in CH5_REFERENCES.items()]
    return tasks


def ch5_solver_outputs(case_id):
    return {name: result("chapter5", case_id, name) for name, _, _ in ch5_tasks(case_id)}


def _ch5_n_time(case):
    """Number of time steps (decoupled.time_grid: first axle on to last axle off)."""
    veh = case["vehicle"]
    offset = veh.get("S", 0.0) if veh.get("contact", "axles") == "axles" else 0.0
    return int(math.ceil((case["bridge"]["L"] + offset) / case["speed"] / case["dt"])) + 1


#: measured cost of one coupled FE run per time step and sample (batch 1000, one core, 10
#: modes): ~1.4e-7 s with the single-point load, ~4.7e-7 s with the two-axle half car
_CH5_STEP_COST = {"single_point": 1.5e-7, "axles": 5e-7}


def _ch5_shard_size(case):
    n_outer = case["samples"].get("hsm_outer", 10_000)
    return -(-n_outer // CH5_SHARDS), case["samples"].get("hsm_inner", 10_000)


def ch5_hsm_mem_mb(wildcards):
    """Peak memory of one HSM job: the coupled solver's batch of ~1000 histories and its few
    copies, the (outer, time) inner-moment arrays, plus the interpreter."""
    case = CH5[wildcards.case]
    nt = _ch5_n_time(case)
    n_outer, n_inner = _ch5_shard_size(case)
    batch = min(n_inner, 1000) * max(1, 1000 // min(n_inner, 1000))
    return int(400 + (6 * batch + 2 * n_outer) * nt * 8 / 2**20)


def ch5_hsm_runtime(wildcards):
    """Wall-time limit in minutes: outer x inner coupled runs, three times the measured cost."""
    case = CH5[wildcards.case]
    n_outer, n_inner = _ch5_shard_size(case)
    cost = _CH5_STEP_COST[ch5_contact(wildcards.case)]
    return max(10, int(math.ceil(3 * n_outer * n_inner * _ch5_n_time(case) * cost / 60)))


def ch5_case_params(wildcards):
    return solver_case("chapter5", wildcards.case)


for _case_id in CH5:

    rule:
        name:
            solve_rule_name("chapter5", _case_id)
        output:
            **ch5_solver_outputs(_case_id),
        params:
            case=solver_case("chapter5", _case_id),
            case_id=_case_id,
            tasks=ch5_tasks(_case_id),
            vbi_version=VBI_VERSION,
        log:
            f"results/logs/chapter5/{_case_id}/solve.log",
        benchmark:
            f"results/benchmarks/chapter5/{_case_id}.tsv"
        threads: 1
        script:
            "../scripts/chapter5_solve.py"


if CH5_SHARDS == 1:

    rule chapter5_hsm:
        """HSM of one case (unsharded): outer interval samples x inner Monte Carlo."""
        output:
            f"{CH5_DIR}/{{case}}/hsm.nc",
        params:
            mode="shard",
            case=ch5_case_params,
            case_id=lambda wc: wc.case,
            shard=[0, 1],
            vbi_version=VBI_VERSION,
        wildcard_constraints:
            case=_any_wildcard(CH5_HSM),
        resources:
            mem_mb=ch5_hsm_mem_mb,
            runtime=ch5_hsm_runtime,
        threads: 1
        log:
            "results/logs/chapter5/{case}/hsm.log",
        benchmark:
            "results/benchmarks/chapter5/{case}/hsm.tsv"
        script:
            "../scripts/hsm.py"

else:

    rule chapter5_hsm:
        """One shard (a slice of the outer samples) of the HSM of one case."""
        output:
            temp(f"{CH5_DIR}/{{case}}/hsm.shard-{{i}}-of-{CH5_SHARDS}.nc"),
        params:
            mode="shard",
            case=ch5_case_params,
            case_id=lambda wc: wc.case,
            shard=lambda wc: [int(wc.i), CH5_SHARDS],
            vbi_version=VBI_VERSION,
        wildcard_constraints:
            case=_any_wildcard(CH5_HSM),
            i=r"\d+",
        resources:
            mem_mb=ch5_hsm_mem_mb,
            runtime=ch5_hsm_runtime,
        threads: 1
        log:
            f"results/logs/chapter5/{{case}}/hsm.shard-{{i}}-of-{CH5_SHARDS}.log",
        benchmark:
            f"results/benchmarks/chapter5/{{case}}/hsm.shard-{{i}}-of-{CH5_SHARDS}.tsv"
        script:
            "../scripts/hsm.py"

    rule chapter5_hsm_merge:
        """Merge the HSM shards of one case: min of lower, max of upper bounds (exact)."""
        input:
            lambda wc: [f"{CH5_DIR}/{wc.case}/hsm.shard-{i}-of-{CH5_SHARDS}.nc"
                        for i in range(CH5_SHARDS)],
        output:
            f"{CH5_DIR}/{{case}}/hsm.nc",
        params:
            mode="merge",
            case_id=lambda wc: wc.case,
            vbi_version=VBI_VERSION,
        wildcard_constraints:
            case=_any_wildcard(CH5_HSM),
        threads: 1
        log:
            "results/logs/chapter5/{case}/hsm_merge.log",
        script:
            "../scripts/hsm.py"


# -- tables ---------------------------------------------------------------------------------
#: Tables 5.3-5.10: the thesis's case (single-point load) and its two-axle twin beside it
CH5_TABLE_SPECS = {
    "table_5_3": dict(case="table5_3", quantity="mean", thesis="5.3",
                      caption="mean, COV(E) = 0.05 (the text says COV(all)), ICR(all) = 0.2, "
                              "v = 5 m/s"),
    "table_5_4": dict(case="table5_4", quantity="std", thesis="5.4",
                      caption="std, COV(E) = 0.05, ICR(all) = 0.2, v = 10 m/s"),
    "table_5_5": dict(case="table5_5", quantity="std", thesis="5.5",
                      caption="std, COV(E) = 0.02, ICR(all) = 0.2, v = 5 m/s"),
    "table_5_6": dict(case="table5_6", quantity="std", thesis="5.6",
                      caption="std, COV(I) = 0.02, ICR(all) = 0.2, v = 5 m/s"),
    "table_5_7": dict(case="table5_7", quantity="std", thesis="5.7",
                      caption="std, COV(rho) = 0.05, ICR(all) = 0.2, v = 5 m/s"),
    "table_5_8": dict(case="table5_8", quantity="std", thesis="5.8",
                      caption="std, COV(rho, E, I) = 0.05, ICR(all) = 0.2, v = 5 m/s"),
    "table_5_9": dict(case="table5_9", quantity="std", thesis="5.9",
                      caption="std, COV(rho, E, I) = 0.02, ICR(all) = 0.2, v = 5 m/s"),
    "table_5_10": dict(case="table5_10", quantity="std", thesis="5.10",
                       caption="std, COV(rho, E, I) = 0.05, ICR(all) = 0.1, v = 5 m/s"),
}
CH5_TABLES = {t: dict(s, axles=s["case"] + "_axles") for t, s in CH5_TABLE_SPECS.items()
              if s["case"] in CH5 and CH5[s["case"]].get("times")
              and {"ripm", "hsm"} <= set(CH5[s["case"]]["methods"])}
#: the cases of ripm_first_vs_second_vs_hsm: every case with `times`, ripm and hsm
CH5_ORDER_CASES = [c for c in CH5 if CH5[c].get("times")
                   and {"ripm", "hsm"} <= set(CH5[c]["methods"])]


def ch5_case_info(case_ids):
    """What renderers need to know about each case (labels and settings, no physics)."""
    return {c: dict(label=CH5[c].get("label", c), contact=ch5_contact(c),
                    speed=CH5[c]["speed"], times=CH5[c].get("times"),
                    random={k: v["cov"] for k, v in CH5[c]["random"].items()},
                    interval={k: v["icr"] for k, v in CH5[c]["interval"].items()},
                    methods=CH5[c]["methods"], n_elements=CH5[c]["bridge"].get("n_elements"),
                    n_modes=CH5[c]["bridge"]["n_modes"], dt=CH5[c]["dt"])
            for c in case_ids}


def _ch5_axles(table):
    a = CH5_TABLES[table]["axles"]
    return a if a in CH5 and {"ripm", "hsm"} <= set(CH5[a]["methods"]) else None


def _ch5_table_cases(table):
    return [c for c in (CH5_TABLES[table]["case"], _ch5_axles(table)) if c]


def ch5_table_inputs(wildcards):
    return [result("chapter5", c, m) for c in _ch5_table_cases(wildcards.table)
            for m in ("ripm", "ripm2", "hsm")]


def ch5_table_spec(wildcards):
    t = wildcards.table
    cases = _ch5_table_cases(t)
    return dict(CH5_TABLES[t], name=t, axles=_ch5_axles(t),
                times=CH5[CH5_TABLES[t]["case"]]["times"], info=ch5_case_info(cases),
                config_sha256=sections_sha256("chapter5", cases),
                seed=sorted({CH5[c]["seed"] for c in cases}))


def ch5_comparison_inputs(wildcards):
    return [result("chapter5", c, n) for c in CH5
            for n in ["deterministic"] + list(CH5_REFERENCES)]


def ch5_comparison_spec(wildcards):
    return dict(info=ch5_case_info(list(CH5)),
                config_sha256=sections_sha256("chapter5", list(CH5)),
                seed=sorted({CH5[c]["seed"] for c in CH5}))


def ch5_orders_inputs(wildcards):
    return [result("chapter5", c, m) for c in CH5_ORDER_CASES for m in ("ripm", "ripm2", "hsm")]


def ch5_orders_spec(wildcards):
    return dict(info=ch5_case_info(CH5_ORDER_CASES),
                config_sha256=sections_sha256("chapter5", CH5_ORDER_CASES),
                seed=sorted({CH5[c]["seed"] for c in CH5_ORDER_CASES}))


# -- figures --------------------------------------------------------------------------------
_M = "Displacement response of bridge at mid-span"
_S = "Standard deviation of bridge displacement at mid-span"
#: figure -> quantity, case (and its two-axle twin, where one exists), thesis caption
CH5_FIGURE_SPECS = {
    "fig_5_2": ("mean", "fig5_2", "Mean value of displacement response of bridge at mid-span "
                "(all parameters random: COV(rho, E, I) = 0.05, ICR = 0, v = 5 m/s)"),
    "fig_5_3": ("mean", "fig5_3", f"{_M} (COV(rho, E, I) = 0.05, ICR(m1) = 0.1, v = 5 m/s)"),
    "fig_5_4": ("mean", "fig5_4", f"{_M} (COV(rho, E, I) = 0.05, ICR(m2) = 0.1, v = 5 m/s)"),
    "fig_5_5": ("mean", "fig5_5", f"{_M} (COV(rho, E, I) = 0.05, ICR(m_v) = 0.1, v = 5 m/s)"),
    "fig_5_6": ("mean", "fig5_6", f"{_M} (COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, "
                "v = 10 m/s)"),
    "fig_5_7": ("mean", "table5_8", f"{_M} (COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, "
                "v = 5 m/s; caption missing in the thesis text, read from Section 5.5)"),
    "fig_5_8": ("mean", "table5_9", f"{_M} (COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, "
                "v = 5 m/s)"),
    "fig_5_9": ("std", "fig5_9", f"{_S} (COV(E) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s)"),
    "fig_5_10": ("std", "table5_3", f"{_S} (COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s)"),
    "fig_5_11": ("std", "fig5_11", f"{_S} (COV(I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s)"),
    "fig_5_12": ("std", "table5_7", f"{_S} (COV(rho) = 0.05, ICR(m1, m2, m_v) = 0.2, "
                 "v = 5 m/s)"),
    "fig_5_13": ("std", "table5_10", f"{_S} (COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, "
                 "v = 5 m/s)"),
    "fig_5_14": ("std", "table5_8", f"{_S} (COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, "
                 "v = 5 m/s)"),
    "fig_5_15": ("std", "fig5_15", f"{_S} (COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.1, "
                 "v = 5 m/s)"),
    "fig_5_16": ("std", "table5_9", f"{_S} (COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, "
                 "v = 5 m/s)"),
    "fig_5_17": ("std", "fig5_17", f"{_S} (COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, "
                 "v = 10 m/s)"),
}
CH5_FIGURES = {f: s for f, s in CH5_FIGURE_SPECS.items()
               if s[1] in CH5 and "ripm" in CH5[s[1]]["methods"]}
_ch5_skipped = [x for x in list(CH5_FIGURE_SPECS) + list(CH5_TABLE_SPECS)
                if x not in list(CH5_FIGURES) + list(CH5_TABLES)]
if CH5 and _ch5_skipped:
    print(f"vbi: chapter5: skipping {', '.join(_ch5_skipped)} (their cases are not in the "
          "config)", file=sys.stderr)


def _ch5_figure_cases(figure):
    case = CH5_FIGURES[figure][1]
    twin = case + "_axles"
    return [case] + ([twin] if twin in CH5 and "ripm" in CH5[twin]["methods"] else [])


def _ch5_figure_files(case):
    names = ["deterministic", "ripm", "ripm2"] + (["hsm"] if case in CH5_HSM else [])
    return [result("chapter5", case, n) for n in names]


def ch5_figure_inputs(wildcards):
    cases = _ch5_figure_cases(wildcards.figure)
    out = _ch5_figure_files(cases[0])
    if len(cases) > 1:
        out += [result("chapter5", cases[1], n) for n in ("deterministic", "ripm")]
    return out


def ch5_figure_spec(wildcards):
    quantity, case, caption = CH5_FIGURES[wildcards.figure]
    cases = _ch5_figure_cases(wildcards.figure)
    role = "table" if CH5[case].get("times") else "figure"
    return dict(name=wildcards.figure, quantity=quantity, case=case,
                twin=cases[1] if len(cases) > 1 else None, caption=caption,
                number=wildcards.figure[len("fig_"):].replace("_", "."), role=role,
                info=ch5_case_info(cases))


_CH5_NOTE = ("Ours: RIPM (first order, Eq 5.48), RIPM2 (second order, ours), HSM (outer "
             "interval x inner Monte Carlo of the coupled FE model), fully coupled Newmark "
             "solution of the 50-element Hermite beam. Differences to the thesis: ERRATA.md of "
             "the chapter.")


def ch5_table_caption(wildcards):
    spec = CH5_TABLES[wildcards.table]
    return report_caption("chapter5", f"Table {spec['thesis']}: bounds of the {spec['caption']}",
                          _ch5_table_cases(wildcards.table),
                          _CH5_NOTE + " Ours beside the thesis's RIPM and HSM, differences in %; "
                          "the two-axle twin beside.")


def ch5_comparison_caption(wildcards):
    return report_caption("chapter5", "FE coupled (Chapter 5) vs analytic decoupled and analytic "
                          "coupled deterministic responses, every Chapter 5 case (ours, beyond "
                          "the thesis)", list(CH5), "What the Chapters 2-4 simplification costs.")


def ch5_orders_caption(wildcards):
    return report_caption("chapter5", "First-order RIPM vs second-order RIPM2 vs HSM for the "
                          "table cases (ours, beyond the thesis)", CH5_ORDER_CASES, _CH5_NOTE)


def ch5_figure_caption(wildcards):
    _, _, caption = CH5_FIGURES[wildcards.figure]
    n = wildcards.figure[len("fig_"):].replace("_", ".")
    return report_caption("chapter5", f"Fig {n}: {caption}", _ch5_figure_cases(wildcards.figure),
                          _CH5_NOTE)


# -- ERRATA ---------------------------------------------------------------------------------
#: cases whose NetCDF files the ERRATA checks read: E vs I (same W(EI)), COV scaling, mean
#: independent of COV, the dynamic part of the response
CH5_ERRATA_CASES = [c for c in ("table5_3", "fig5_11", "table5_5", "table5_6", "table5_8",
                                "table5_9", "table5_7") if c in CH5 and "ripm" in CH5[c]["methods"]]


def ch5_errata_spec(wildcards):
    nominal = {c: {k: CH5[c][k] for k in ("vehicle", "bridge", "speed", "x")}
               for c in CH5_ERRATA_CASES}
    return dict(info=ch5_case_info(CH5_ERRATA_CASES), tables=CH5_TABLES, nominal=nominal)


localrules:
    chapter5,
    chapter5_table,
    chapter5_fe_vs_decoupled,
    chapter5_orders,
    chapter5_figure,
    chapter5_errata,


rule chapter5_table:
    """Tables 5.3-5.10: RIPM and HSM bounds at the thesis's times, ours vs the thesis, with
    the two-axle twin beside."""
    input:
        ch5_table_inputs,
    output:
        csv=in_report(f"{CH5_DIR}/tables/{{table}}.csv", "chapter5", "Tables"),
        md=f"{CH5_DIR}/tables/{{table}}.md",
    params:
        caption=ch5_table_caption,
        spec=ch5_table_spec,
        vbi_version=VBI_VERSION,
    wildcard_constraints:
        table=_any_wildcard(CH5_TABLES),
    log:
        "results/logs/chapter5/tables/{table}.log",
    script:
        "../scripts/chapter5_table.py"


rule chapter5_fe_vs_decoupled:
    """FE coupled vs analytic decoupled (and analytic coupled) deterministic response per case:
    what the Chapters 2-4 simplification costs."""
    input:
        ch5_comparison_inputs,
    output:
        csv=in_report(f"{CH5_DIR}/tables/fe_coupled_vs_analytic_decoupled.csv", "chapter5",
                      "Tables"),
        md=f"{CH5_DIR}/tables/fe_coupled_vs_analytic_decoupled.md",
    params:
        caption=ch5_comparison_caption,
        spec=ch5_comparison_spec,
        vbi_version=VBI_VERSION,
    log:
        "results/logs/chapter5/tables/fe_coupled_vs_analytic_decoupled.log",
    script:
        "../scripts/chapter5_fe_vs_decoupled.py"


rule chapter5_orders:
    """First-order RIPM vs second-order RIPM2 vs HSM for the table cases."""
    input:
        ch5_orders_inputs,
    output:
        csv=in_report(f"{CH5_DIR}/tables/ripm_first_vs_second_vs_hsm.csv", "chapter5", "Tables"),
        md=f"{CH5_DIR}/tables/ripm_first_vs_second_vs_hsm.md",
    params:
        caption=ch5_orders_caption,
        spec=ch5_orders_spec,
        vbi_version=VBI_VERSION,
    log:
        "results/logs/chapter5/tables/ripm_first_vs_second_vs_hsm.log",
    script:
        "../scripts/chapter5_orders.py"


rule chapter5_figure:
    """Figs 5.2-5.8 (bounds of the mean) and 5.9-5.17 (bounds of the std), RIPM with RIPM2 and
    HSM overlaid, PNG + PDF."""
    input:
        ch5_figure_inputs,
    output:
        png=in_report(f"{CH5_DIR}/figures/{{figure}}.png", "chapter5", "Figures"),
        pdf=f"{CH5_DIR}/figures/{{figure}}.pdf",
    params:
        caption=ch5_figure_caption,
        spec=ch5_figure_spec,
        vbi_version=VBI_VERSION,
    wildcard_constraints:
        figure=_any_wildcard(CH5_FIGURES),
    log:
        "results/logs/chapter5/figures/{figure}.log",
    script:
        "../scripts/chapter5_figure.py"


rule chapter5_errata:
    """results/chapter5/ERRATA.md: each disagreement with the thesis, why, with our numbers."""
    input:
        tables=expand(f"{CH5_DIR}/tables/{{table}}.csv", table=list(CH5_TABLES)),
        comparison=f"{CH5_DIR}/tables/fe_coupled_vs_analytic_decoupled.csv",
        orders=f"{CH5_DIR}/tables/ripm_first_vs_second_vs_hsm.csv",
        results=[result("chapter5", c, m) for c in CH5_ERRATA_CASES
                 for m in ("deterministic", "ripm")],
    output:
        in_report(f"{CH5_DIR}/ERRATA.md", "chapter5", "Errata"),
    params:
        caption=errata_caption("chapter5"),
        spec=ch5_errata_spec,
        vbi_version=VBI_VERSION,
    log:
        "results/logs/chapter5/errata.log",
    script:
        "../scripts/chapter5_errata.py"


rule chapter5:
    """Everything Chapter 5 promises: NetCDF per case and method, tables, figures, ERRATA."""
    input:
        [p for c in CH5 for p in ch5_solver_outputs(c).values()],
        [result("chapter5", c, "hsm") for c in CH5_HSM],
        expand(f"{CH5_DIR}/tables/{{table}}.{{ext}}", table=list(CH5_TABLES),
               ext=["csv", "md"]),
        expand(f"{CH5_DIR}/tables/{{table}}.{{ext}}",
               table=["fe_coupled_vs_analytic_decoupled"]
               + (["ripm_first_vs_second_vs_hsm"] if CH5_ORDER_CASES else []),
               ext=["csv", "md"]) if CH5 else [],
        expand(f"{CH5_DIR}/figures/{{figure}}.{{ext}}", figure=list(CH5_FIGURES),
               ext=["png", "pdf"]),
        [f"{CH5_DIR}/ERRATA.md"] if CH5_TABLES else [],
