# Chapter 4: hybrid probabilistic-interval dynamic analysis of VBI (half car of Table 4.1;
# rho, E, I Gaussian, m1, m2, m_v interval; RIMM and optimised bounds vs HSM).
#
# Jobs per case: `solve_chapter4_<case>` (every method but HSM, through solve_case.py) and the
# HSM job(s): with the chapter's `shards: N` (default 1) the outer loop of each case's HSM is
# split into N jobs (`chapter4_hsm`, wildcards case and i) writing temporary shard files
# results/chapter4/<case>/hsm.shard-<i>-of-<N>.nc, merged by `chapter4_hsm_merge` into
# hsm.nc (elementwise min of the lower, max of the upper bounds: exact, since every shard
# uses the same inner samples); with N = 1 `chapter4_hsm` writes hsm.nc itself. The table
# cases (those with `times`) also get `chapter4_optimised`: LHNPSO over the interval box of the
# first-order inner moments at the table times (vbi.uq.hybrid.optimised_bounds).
#
# Caching contract as in common.smk: each job's params hold only its own case section (minus
# label/thesis) and vbi_version; editing one case reruns that case's jobs and the products
# built from its files.

import math

CH4 = CASES.get("chapter4", {})
CH4_DIR = "results/chapter4"
CH4_SHARDS = int(VALID_CONFIG["chapters"].get("chapter4", {}).get("shards", 1))
TABLE4_TIMES = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]  # s, Tables 4.2 and 4.3

CH4_HSM = [c for c in CH4 if "hsm" in CH4[c]["methods"]]
#: cases that get LHNPSO-optimised bounds at their `times` (the Table 4.2 cases)
CH4_OPTIMISED = [c for c in CH4 if CH4[c].get("times") and "rimm_opt" in CH4[c]["methods"]]


def ch4_solver_outputs(case_id):
    """Every method of the case except HSM (its own jobs below)."""
    return {m: result("chapter4", case_id, m) for m in CH4[case_id]["methods"] if m != "hsm"}


def ch4_contact(case_id):
    return CH4[case_id]["vehicle"].get("contact", "axles")


def _ch4_n_time(case):
    """Number of time steps of a case (decoupled.time_grid: first axle on to last axle off)."""
    veh = case["vehicle"]
    offset = veh.get("S", 0.0) if veh.get("contact", "axles") == "axles" else 0.0
    return int(math.ceil((case["bridge"]["L"] + offset) / case["speed"] / case["dt"])) + 1


def _ch4_superposition(case):
    """HSM by superposition (vbi.uq.hybrid._linear_split): random parameters only of the
    bridge / axle geometry, interval parameters only in the loads, decoupled solver."""
    basis = {"L", "E", "I", "rho", "zeta", "S"}
    return (case["solver"] == "decoupled" and set(case["random"]) <= basis
            and not set(case["interval"]) & basis)


def ch4_hsm_mem_mb(wildcards):
    """Peak memory of one HSM job (measured: ~1 GB for a 1/3 shard and ~3 GB unsharded, full
    size, 8001 time steps): the (outer, time) moment arrays, a few copies, plus one inner
    batch of 1000 unit responses."""
    case = CH4[wildcards.case]
    nt = _ch4_n_time(case)
    n_outer = -(-case["samples"].get("hsm_outer", 10_000) // CH4_SHARDS)
    n_c = 2 if ch4_contact(wildcards.case) == "axles" else 1
    return int(500 + (5 * n_outer + 4 * 1000 * n_c) * nt * 8 / 2**20)


def ch4_hsm_runtime(wildcards):
    """Wall-time limit in minutes: superposition costs O((outer + inner) nt) (seconds here);
    the brute-force double loop O(outer x inner x nt), budgeted at ~1e8 point-evaluations/s."""
    case = CH4[wildcards.case]
    nt = _ch4_n_time(case)
    n_outer = -(-case["samples"].get("hsm_outer", 10_000) // CH4_SHARDS)
    n_inner = case["samples"].get("hsm_inner", 10_000)
    if _ch4_superposition(case):
        return 10
    return max(10, int(math.ceil(3 * n_outer * n_inner * nt / 1e8 / 60)))


def ch4_hsm_params(wildcards):
    return solver_case("chapter4", wildcards.case)


for _case_id in CH4:

    rule:
        name:
            solve_rule_name("chapter4", _case_id)
        output:
            **ch4_solver_outputs(_case_id),
        params:
            case=solver_case("chapter4", _case_id),
            case_id=_case_id,
            tasks=[[m, m, None] for m in ch4_solver_outputs(_case_id)],
            vbi_version=VBI_VERSION,
        log:
            f"results/logs/chapter4/{_case_id}/solve.log",
        benchmark:
            f"results/benchmarks/chapter4/{_case_id}.tsv"
        threads: 1
        script:
            "../scripts/solve_case.py"


if CH4_SHARDS == 1:

    rule chapter4_hsm:
        """HSM of one case (unsharded): outer interval samples x inner Monte Carlo."""
        output:
            f"{CH4_DIR}/{{case}}/hsm.nc",
        params:
            mode="shard",
            case=ch4_hsm_params,
            case_id=lambda wc: wc.case,
            shard=[0, 1],
            vbi_version=VBI_VERSION,
        wildcard_constraints:
            case=_any_wildcard(CH4_HSM),
        resources:
            mem_mb=ch4_hsm_mem_mb,
            runtime=ch4_hsm_runtime,
        threads: 1
        log:
            "results/logs/chapter4/{case}/hsm.log",
        benchmark:
            "results/benchmarks/chapter4/{case}/hsm.tsv"
        script:
            "../scripts/hsm.py"

else:

    rule chapter4_hsm:
        """One shard (slice of the outer samples) of the HSM of one case."""
        output:
            temp(f"{CH4_DIR}/{{case}}/hsm.shard-{{i}}-of-{CH4_SHARDS}.nc"),
        params:
            mode="shard",
            case=ch4_hsm_params,
            case_id=lambda wc: wc.case,
            shard=lambda wc: [int(wc.i), CH4_SHARDS],
            vbi_version=VBI_VERSION,
        wildcard_constraints:
            case=_any_wildcard(CH4_HSM),
            i=r"\d+",
        resources:
            mem_mb=ch4_hsm_mem_mb,
            runtime=ch4_hsm_runtime,
        threads: 1
        log:
            f"results/logs/chapter4/{{case}}/hsm.shard-{{i}}-of-{CH4_SHARDS}.log",
        benchmark:
            f"results/benchmarks/chapter4/{{case}}/hsm.shard-{{i}}-of-{CH4_SHARDS}.tsv"
        script:
            "../scripts/hsm.py"

    rule chapter4_hsm_merge:
        """Merge the HSM shards of one case: min of lower, max of upper bounds (exact)."""
        input:
            lambda wc: [f"{CH4_DIR}/{wc.case}/hsm.shard-{i}-of-{CH4_SHARDS}.nc"
                        for i in range(CH4_SHARDS)],
        output:
            f"{CH4_DIR}/{{case}}/hsm.nc",
        params:
            mode="merge",
            case_id=lambda wc: wc.case,
            vbi_version=VBI_VERSION,
        wildcard_constraints:
            case=_any_wildcard(CH4_HSM),
        threads: 1
        log:
            "results/logs/chapter4/{case}/hsm_merge.log",
        script:
            "../scripts/hsm.py"


rule chapter4_optimised:
    """LHNPSO-optimised bounds of the first-order inner moments at the case's `times`."""
    input:
        rimm_opt=f"{CH4_DIR}/{{case}}/rimm_opt.nc",
    output:
        f"{CH4_DIR}/{{case}}/rimm_opt_lhnpso.nc",
    params:
        case=ch4_hsm_params,
        case_id=lambda wc: wc.case,
        vbi_version=VBI_VERSION,
    wildcard_constraints:
        case=_any_wildcard(CH4_OPTIMISED),
    threads: 1
    log:
        "results/logs/chapter4/{case}/optimised.log",
    benchmark:
        "results/benchmarks/chapter4/{case}/optimised.tsv"
    script:
        "../scripts/chapter4_optimised.py"


# -- tables, figures, ERRATA ----------------------------------------------------------------
#: Tables 4.2/4.3: the thesis's case (single-point load) and its axle-load twin, shown beside
CH4_TABLE_CASES = {"single_point": "table4_2", "axles": "table4_2_axles"}
CH4_TABLE_CASES = {k: v for k, v in CH4_TABLE_CASES.items() if v in CH4}
CH4_TABLES = {"table_4_2": dict(quantity="mean", thesis="4.2"),
              "table_4_3": dict(quantity="std", thesis="4.3")}
CH4_TABLE_LIST = list(CH4_TABLES) if "single_point" in CH4_TABLE_CASES else []


def ch4_case_info(case_ids):
    return {c: dict(label=CH4[c].get("label", c), contact=ch4_contact(c),
                    speed=CH4[c]["speed"], random={k: v["cov"] for k, v in
                                                   CH4[c]["random"].items()},
                    interval={k: v["icr"] for k, v in CH4[c]["interval"].items()})
            for c in case_ids}


def _ch4_table_spec(name, **extra):
    cases = list(CH4_TABLE_CASES.values())
    return dict(extra, name=name, times=TABLE4_TIMES, cases=CH4_TABLE_CASES,
                info=ch4_case_info(cases), config_sha256=sections_sha256("chapter4", cases),
                seed=sorted({CH4[c]["seed"] for c in cases}))


def ch4_table_spec(wildcards):
    return _ch4_table_spec(wildcards.table, **CH4_TABLES[wildcards.table])


def ch4_comparison_spec(wildcards):
    return _ch4_table_spec("rimm_vs_optimised_vs_hsm", thesis="4.2")


def ch4_table_inputs(wildcards):
    return [result("chapter4", c, m) for c in CH4_TABLE_CASES.values() for m in ("rimm", "hsm")]


def ch4_comparison_inputs(wildcards):
    out = []
    for c in CH4_TABLE_CASES.values():
        out += [result("chapter4", c, m) for m in ("rimm", "rimm_opt", "hsm")]
        if c in CH4_OPTIMISED:
            out.append(result("chapter4", c, "rimm_opt_lhnpso"))
    return out


#: figure -> quantity and panel cases, (a)-(h) as the thesis's captions
CH4_FIGURES = {
    "fig_4_2": dict(quantity="mean",
                    panels=["fig4_2a", "fig4_2b", "fig4_2c", "fig4_2d", "table4_2", "fig4_2f",
                            "fig4_2g", "fig4_2h"],
                    title="Fig 4.2: bounds of the mean midspan deflection, RIMM vs HSM"),
    "fig_4_3": dict(quantity="std",
                    panels=["fig4_3a", "fig4_3b", "fig4_3c", "fig4_3d", "table4_2", "fig4_2f",
                            "fig4_2g", "fig4_2h"],
                    title="Fig 4.3: bounds of the std of the midspan deflection, RIMM vs HSM"),
}
CH4_FIGURE_LIST = [f for f, s in CH4_FIGURES.items() if all(c in CH4 for c in s["panels"])]
_ch4_skipped = [x for x in list(CH4_FIGURES) + list(CH4_TABLES)
                if x not in CH4_FIGURE_LIST + CH4_TABLE_LIST]
if CH4 and _ch4_skipped:
    print(f"vbi: chapter4: skipping {', '.join(_ch4_skipped)} (their cases are not in the "
          "config)", file=sys.stderr)


def ch4_figure_inputs(wildcards):
    return [result("chapter4", c, m) for c in CH4_FIGURES[wildcards.figure]["panels"]
            for m in ("deterministic", "rimm", "hsm") if m in CH4[c]["methods"]]


def ch4_figure_spec(wildcards):
    spec = dict(CH4_FIGURES[wildcards.figure], name=wildcards.figure)
    spec["info"] = ch4_case_info(spec["panels"])
    return spec


_CH4_NOTE = ("Ours: RIMM (first-order perturbation of the Gaussian rho, E, I; interval extremes "
             "of m1, m2, m_v), HSM (outer interval x inner Monte Carlo), decoupled modal "
             "solution. Differences to the thesis: ERRATA.md of the chapter.")


def ch4_table_caption(wildcards):
    spec = CH4_TABLES[wildcards.table]
    return report_caption("chapter4", f"Table {spec['thesis']}: bounds of the {spec['quantity']} "
                          f"of the midspan deflection at t = "
                          f"{', '.join(f'{t:g}' for t in TABLE4_TIMES)} s, RIMM vs HSM",
                          list(CH4_TABLE_CASES.values()),
                          _CH4_NOTE + " Ours beside the thesis's RIMM and HSM, differences "
                          "in %; the axle-load twin beside.")


def ch4_comparison_caption(wildcards):
    return report_caption("chapter4", "First-order RIMM vs optimised bounds (vertex, LHNPSO) vs "
                          "HSM for the Table 4.2 case (ours, beyond the thesis)",
                          list(CH4_TABLE_CASES.values()), _CH4_NOTE)


def ch4_figure_caption(wildcards):
    spec = CH4_FIGURES[wildcards.figure]
    return report_caption("chapter4", spec["title"], list(dict.fromkeys(spec["panels"])),
                          _CH4_NOTE + " Panels (a)-(h) as the thesis's caption.")


#: cases whose files the ERRATA checks read (mean independent of COV, E vs I, COV scaling)
CH4_ERRATA_CASES = [c for c in ("table4_2", "fig4_2h", "fig4_3b", "fig4_3c") if c in CH4]


def ch4_errata_spec(wildcards):
    return dict(info=ch4_case_info(CH4_ERRATA_CASES), table_cases=CH4_TABLE_CASES,
                times=TABLE4_TIMES)


localrules:
    chapter4,
    chapter4_table,
    chapter4_comparison,
    chapter4_figure,
    chapter4_errata,


rule chapter4_table:
    """Tables 4.2 (mean bounds) and 4.3 (std bounds) at t = 1..7 s: RIMM, HSM, thesis."""
    input:
        ch4_table_inputs,
    output:
        csv=in_report(f"{CH4_DIR}/tables/{{table}}.csv", "chapter4", "Tables"),
        md=f"{CH4_DIR}/tables/{{table}}.md",
    params:
        spec=ch4_table_spec,
        caption=ch4_table_caption,
        vbi_version=VBI_VERSION,
    wildcard_constraints:
        table=_any_wildcard(CH4_TABLE_LIST),
    log:
        "results/logs/chapter4/tables/{table}.log",
    script:
        "../scripts/chapter4_table.py"


rule chapter4_comparison:
    """First-order RIMM vs optimised bounds (vertex, LHNPSO) vs HSM for the Table 4.2 case."""
    input:
        ch4_comparison_inputs,
    output:
        csv=in_report(f"{CH4_DIR}/tables/rimm_vs_optimised_vs_hsm.csv", "chapter4", "Tables"),
        md=f"{CH4_DIR}/tables/rimm_vs_optimised_vs_hsm.md",
    params:
        spec=ch4_comparison_spec,
        caption=ch4_comparison_caption,
        vbi_version=VBI_VERSION,
    log:
        "results/logs/chapter4/tables/rimm_vs_optimised_vs_hsm.log",
    script:
        "../scripts/chapter4_comparison.py"


rule chapter4_figure:
    """Figs 4.2 and 4.3, panels (a)-(h), RIMM with HSM overlaid, PNG + PDF."""
    input:
        ch4_figure_inputs,
    output:
        png=in_report(f"{CH4_DIR}/figures/{{figure}}.png", "chapter4", "Figures"),
        pdf=f"{CH4_DIR}/figures/{{figure}}.pdf",
    params:
        spec=ch4_figure_spec,
        caption=ch4_figure_caption,
        vbi_version=VBI_VERSION,
    wildcard_constraints:
        figure=_any_wildcard(CH4_FIGURE_LIST),
    log:
        "results/logs/chapter4/figures/{figure}.log",
    script:
        "../scripts/chapter4_figure.py"


rule chapter4_errata:
    """results/chapter4/ERRATA.md: each disagreement with the thesis, why, with our numbers."""
    input:
        tables=expand(f"{CH4_DIR}/tables/{{table}}.csv", table=CH4_TABLE_LIST),
        comparison=f"{CH4_DIR}/tables/rimm_vs_optimised_vs_hsm.csv",
        results=[result("chapter4", c, m) for c in CH4_ERRATA_CASES for m in ("rimm", "hsm")],
    output:
        in_report(f"{CH4_DIR}/ERRATA.md", "chapter4", "Errata"),
    params:
        spec=ch4_errata_spec,
        caption=errata_caption("chapter4"),
        vbi_version=VBI_VERSION,
    log:
        "results/logs/chapter4/errata.log",
    script:
        "../scripts/chapter4_errata.py"


rule chapter4:
    """Everything Chapter 4 promises: NetCDF per case and method, tables, figures, ERRATA."""
    input:
        [p for c in CH4 for p in ch4_solver_outputs(c).values()],
        [result("chapter4", c, "hsm") for c in CH4_HSM],
        [result("chapter4", c, "rimm_opt_lhnpso") for c in CH4_OPTIMISED],
        expand(f"{CH4_DIR}/tables/{{table}}.{{ext}}", table=CH4_TABLE_LIST, ext=["csv", "md"]),
        expand(f"{CH4_DIR}/tables/rimm_vs_optimised_vs_hsm.{{ext}}", ext=["csv", "md"])
        if CH4_TABLE_LIST else [],
        expand(f"{CH4_DIR}/figures/{{figure}}.{{ext}}", figure=CH4_FIGURE_LIST,
               ext=["png", "pdf"]),
        [f"{CH4_DIR}/ERRATA.md"] if CH4_TABLE_LIST else [],
