"""The Chapter 3 and 4 workflow end to end on config/quick.yaml (SPEC.md: outputs, caching),
the exact merge of sharded HSM runs, and the caching contract of both chapters.

The end-to-end tests read the one ``snakemake -j2 all`` run of conftest.py's ``quick_all``;
every run happens in a temporary directory (tests/wfhelpers.py), never in the repository.
"""

import copy

import numpy as np
import pytest
import xarray as xr
from wfhelpers import (
    REPO,
    check_dataset,
    check_figure,
    planned_jobs,
    read_rows,
    snakemake,
    write_config,
)

CH3 = "results/chapter3"
CH4 = "results/chapter4"
VARIABLES = {
    "iam": {"midpoint", "lower", "upper"},
    "vertex": {"midpoint", "lower", "upper"},
    "lhnpso": {"lower", "upper", "history_lower", "history_upper"},
    "mcsm_interval": {"lower", "upper"},
    "deterministic": {"deflection", "contact_force"},
    "rimm": {"mean_lower", "mean_upper", "std_lower", "std_upper"},
    "rimm_opt": {"mean_lower", "mean_upper", "std_lower", "std_upper"},
    "hsm": {"mean_lower", "mean_upper", "std_lower", "std_upper"},
    "rimm_opt_lhnpso": {"mean_lower", "mean_upper", "std_lower", "std_upper"},
}
CH3_TABLES = [f"table_3_{n}" for n in range(3, 11)]
CH3_FIGURES = [f"fig_3_{n}" for n in range(3, 14)]
CH4_FIGURES = ["fig_4_2", "fig_4_3"]
CH3_COLUMNS = {"contact", "rule", "time_s", "icr", "bound", "midpoint", "iam", "vertex", "lhnpso",
               "lhnpso_vs_iam_pct", "thesis_iam", "thesis_lhnpso", "iam_vs_thesis_pct",
               "lhnpso_vs_thesis_pct", "vbi_version", "config_sha256"}
CH4_COLUMNS = {"quantity", "time_s", "bound", "rimm", "hsm", "rimm_vs_hsm_pct", "thesis_rimm",
               "thesis_hsm", "rimm_vs_thesis_pct", "hsm_vs_thesis_pct", "axles_rimm",
               "axles_hsm", "vbi_version", "config_sha256"}


@pytest.mark.slow
def test_chapter3_end_to_end(quick_all):
    work, cfg = quick_all
    cases = cfg["chapters"]["chapter3"]["cases"]
    for case_id, case in cases.items():
        for method in case["methods"]:
            attrs = check_dataset(work / CH3 / case_id / f"{method}.nc", VARIABLES[method],
                                  case_id).attrs
            assert 0 < attrs["rule_b_time_s"] < attrs["rule_a_time_s"], (case_id, attrs)
            if method == "lhnpso":
                assert attrs["pso_particles"] == case["samples"]["pso_particles"]
                assert attrs["peak_lower"] <= attrs["peak_upper"]
    for table in CH3_TABLES:
        rows = read_rows(work / CH3 / "tables" / f"{table}.csv")
        assert CH3_COLUMNS <= set(rows[0]), table
        n_icr = 3 if table == "table_3_3" else 6
        assert len(rows) == n_icr * 2 * 2 * 2, (table, len(rows))  # ICR x rule x bound x contact
        assert {r["contact"] for r in rows} == {"single_point", "axles"}
        assert {r["rule"] for r in rows} == {"a", "b"}
        for r in rows:
            lo_ok = float(r["iam"]) < float(r["midpoint"])
            assert lo_ok == (r["bound"] == "lower"), (table, r)
            assert float(r["thesis_lhnpso"]) > 0
            if table == "table_3_3":
                assert r["mcsm"] and r["thesis_mcsm"]
        md = (work / CH3 / "tables" / f"{table}.md").read_text()
        assert "## single_point, rule (a)" in md and "## axles, rule (b)" in md
        assert rows[0]["config_sha256"] in md
    # linear in each mass: IAM, vertex and LHNPSO coincide (the thesis's do not)
    for table in ("table_3_4", "table_3_5", "table_3_6"):
        for r in read_rows(work / CH3 / "tables" / f"{table}.csv"):
            np.testing.assert_allclose(float(r["lhnpso"]), float(r["iam"]), rtol=1e-9)
            np.testing.assert_allclose(float(r["vertex"]), float(r["iam"]), rtol=1e-9)
    # W depends on EI only: Tables 3.8 (E) and 3.9 (I) are equal
    for a, b in zip(read_rows(work / CH3 / "tables" / "table_3_8.csv"),
                    read_rows(work / CH3 / "tables" / "table_3_9.csv"), strict=True):
        for col in ("iam", "vertex", "lhnpso"):
            np.testing.assert_allclose(float(a[col]), float(b[col]), rtol=1e-9)
    for fig in CH3_FIGURES:
        check_figure(work / CH3 / "figures" / f"{fig}.png", work / CH3 / "figures" / f"{fig}.pdf")
    errata = (work / CH3 / "ERRATA.md").read_text()
    assert errata.startswith("# Chapter 3") and "E + rho: -1.000000" in errata
    assert (work / "results" / "benchmarks" / "chapter3" / "table3_10.tsv").is_file()


@pytest.mark.slow
def test_chapter4_end_to_end(quick_all):
    work, cfg = quick_all
    cases = cfg["chapters"]["chapter4"]["cases"]
    for case_id, case in cases.items():
        for method in case["methods"]:
            attrs = check_dataset(work / CH4 / case_id / f"{method}.nc", VARIABLES[method],
                                  case_id).attrs
            if method == "hsm":
                assert attrs["samples_hsm_outer"] == case["samples"]["hsm_outer"]
                assert attrs["shard"] == "0/1"
        if case.get("times"):
            attrs = check_dataset(work / CH4 / case_id / "rimm_opt_lhnpso.nc",
                                  VARIABLES["rimm_opt_lhnpso"], case_id).attrs
            assert attrs["check_max_rel_dev"] <= 1e-9
        assert not list((work / CH4 / case_id).glob("hsm.shard-*")), case_id
    for table, q in (("table_4_2", "mean"), ("table_4_3", "std")):
        rows = read_rows(work / CH4 / "tables" / f"{table}.csv")
        assert CH4_COLUMNS <= set(rows[0]), table
        assert [r["quantity"] for r in rows] == [q] * 14 + ["wall_time"]
        assert sorted({float(r["time_s"]) for r in rows[:14]}) == [1, 2, 3, 4, 5, 6, 7]
        assert all(float(r["thesis_rimm"]) > 0 and float(r["rimm"]) > 0 for r in rows[:14])
        md = (work / CH4 / "tables" / f"{table}.md").read_text()
        assert "| thesis RIMM" in md and rows[0]["config_sha256"] in md
        if q == "mean":  # single-point load: W proportional to m1 + m2 + m_v, ICR 0.2
            up = [float(r["rimm"]) for r in rows[:14] if r["bound"] == "upper"]
            lo = [float(r["rimm"]) for r in rows[:14] if r["bound"] == "lower"]
            np.testing.assert_allclose(np.divide(up, lo), 1.5, rtol=1e-9)
    rows = read_rows(work / CH4 / "tables" / "rimm_vs_optimised_vs_hsm.csv")
    assert len(rows) == 2 * 2 * 7 * 2  # contact x quantity x time x bound
    assert {r["rimm_verdict"] for r in rows} <= {"conservative", "within HSM noise",
                                                 "NOT conservative"}
    for fig in CH4_FIGURES:
        check_figure(work / CH4 / "figures" / f"{fig}.png", work / CH4 / "figures" / f"{fig}.pdf")
    assert (work / CH4 / "ERRATA.md").read_text().startswith("# Chapter 4")
    assert (work / "results" / "benchmarks" / "chapter4" / "table4_2" / "hsm.tsv").is_file()


@pytest.mark.slow
def test_hsm_shards_merge_exactly(quick_all, tmp_path):
    """shards: 3 -> three temporary shard files and a merge equal to the unsharded run."""
    work, _ = quick_all

    def three(cfg):
        cfg["chapters"]["chapter4"]["shards"] = 3

    write_config(tmp_path / "cfg.yaml", three)
    targets = [f"{CH4}/{c}/hsm.nc" for c in ("table4_2", "table4_2_axles")]
    r = snakemake(tmp_path, "-j2", *targets)
    assert r.returncode == 0, r.stderr[-4000:]
    jobs = planned_jobs(r.stdout + r.stderr)
    assert sorted(j[0] for j in jobs).count("chapter4_hsm") == 6, jobs
    assert sorted(j[0] for j in jobs).count("chapter4_hsm_merge") == 2, jobs
    for target in targets:
        assert not list((tmp_path / target).parent.glob("hsm.shard-*"))  # temp(): removed
        with xr.open_dataset(tmp_path / target) as merged, \
                xr.open_dataset(work / target) as whole:
            assert merged.attrs["shard"] == "merged 3"
            for v in VARIABLES["hsm"]:
                assert np.array_equal(merged[v].values, whole[v].values), (target, v)
            np.testing.assert_array_equal(merged["time"].values, whole["time"].values)


@pytest.mark.slow
def test_caching(quick_all):
    """Nothing to do after the run; then edit one case of each kind (one dry run, since each
    costs ~7 s of DAG building) and check the exact set of planned jobs, edit by edit."""
    work, cfg0 = quick_all
    r = snakemake(work, "-n", "chapter3", "chapter4")
    assert r.returncode == 0, r.stderr[-2000:]
    assert "Nothing to be done" in r.stdout + r.stderr, planned_jobs(r.stdout + r.stderr)

    def edit(cfg):
        c4 = cfg["chapters"]["chapter4"]["cases"]
        c4["fig4_2b"] = copy.deepcopy(c4["fig4_2b"])
        c4["fig4_2b"]["bridge"]["E"] = 3.4e10
        c4["table4_2"]["speed"] = 5.5
        c3 = cfg["chapters"]["chapter3"]["cases"]
        c3["table3_4_icr0.05"]["vehicle"] = dict(c3["table3_4_icr0.05"]["vehicle"], m1=1100.0)
        c3["table3_10_icr0.1"]["label"] = "renamed"

    write_config(work / "cfg_edited.yaml", edit)
    assert cfg0["chapters"]["chapter3"]["cases"]["table3_10_icr0.1"]["label"] != "renamed"
    r = snakemake(work, "-n", "chapter3", "chapter4", configfile="cfg_edited.yaml")
    assert r.returncode == 0, r.stderr[-2000:]
    jobs = planned_jobs(r.stdout + r.stderr)
    expected = [
        # chapter 4, fig4_2b (bridge E): its solver job, its HSM, the figure it is a panel of
        ("solve_chapter4_fig4_2b", ""),
        ("chapter4_hsm", "case=fig4_2b"),
        ("chapter4_figure", "figure=fig_4_2"),
        # chapter 4, table4_2 (speed): + LHNPSO bounds, tables, comparison, ERRATA, Fig 4.3
        ("solve_chapter4_table4_2", ""),
        ("chapter4_hsm", "case=table4_2"),
        ("chapter4_optimised", "case=table4_2"),
        ("chapter4_table", "table=table_4_2"),
        ("chapter4_table", "table=table_4_3"),
        ("chapter4_comparison", ""),
        ("chapter4_errata", ""),
        ("chapter4_figure", "figure=fig_4_3"),
        ("chapter4", ""),
        # chapter 3, table3_4_icr0.05 (m1): its group's job and what reads the group's files
        ("solve_chapter3_table3_4", ""),
        ("chapter3_table", "table=table_3_4"),
        ("chapter3_figure", "figure=fig_3_3"),
        ("chapter3_figure", "figure=fig_3_4"),
        ("chapter3_figure", "figure=fig_3_6"),  # reads table3_4_icr0.1, rewritten by the group
        ("chapter3_figure", "figure=fig_3_13"),
        ("chapter3_errata", ""),
        ("chapter3", ""),
        # chapter 3, table3_10_icr0.1 relabelled: what shows its label is re-rendered (Figs
        # 3.5 and 3.12, Table 3.10), nothing is recomputed
        ("chapter3_figure", "figure=fig_3_5"),
        ("chapter3_figure", "figure=fig_3_12"),
        ("chapter3_table", "table=table_3_10"),
    ]
    assert sorted(jobs) == sorted(expected), jobs


def test_configs_have_chapters_3_and_4():
    from vbi.config import iter_cases, load_config
    from vbi.report import thesis_bounds

    for name in ("config.yaml", "quick.yaml"):
        cases = {(ch, c): case for ch, c, case in iter_cases(load_config(REPO / "config" / name))}
        ch3 = {c: v for (ch, c), v in cases.items() if ch == "chapter3"}
        ch4 = {c: v for (ch, c), v in cases.items() if ch == "chapter4"}
        assert len(ch3) == 84 and len(ch4) == 13
        for c, v in ch3.items():
            assert v["bridge"]["zeta"] == 0.05 and v["speed"] == 10.0
            assert v["vehicle"]["contact"] == ("axles" if c.endswith("_axles") else
                                               "single_point")
        # every thesis ICR row has its case
        for n, p in zip(range(4, 11), ["m1", "m2", "m_v", "rho", "E", "I", None], strict=True):
            icrs = {max(x["icr"] for x in v["interval"].values()) for c, v in ch3.items()
                    if c.startswith(f"table3_{n}_") and not c.endswith("_axles")}
            assert icrs == set(thesis_bounds(f"3.{n}")), n
            if p:
                assert all(list(v["interval"]) == [p] for c, v in ch3.items()
                           if c.startswith(f"table3_{n}_"))
        assert ch4["table4_2"]["times"] == [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
        assert ch4["table4_2"]["vehicle"]["contact"] == "single_point"
        assert ch4["table4_2_axles"]["vehicle"]["contact"] == "axles"
