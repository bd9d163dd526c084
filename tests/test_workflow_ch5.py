"""The Chapter 5 workflow end to end, on config/quick.yaml (SPEC.md: outputs, caching), and the
exact merge of HSM shards.

The end-to-end tests read the one ``snakemake -j2 all`` run of conftest.py's ``quick_all``;
every run happens in a temporary directory (tests/wfhelpers.py), never in the repository.
"""

import re
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "workflow" / "scripts"))

from wfhelpers import (  # noqa: E402
    QUICK,
    REPO,
    check_dataset,
    check_figure,
    planned_jobs,
    read_rows,
    snakemake,
    write_config,
)

CH5 = "results/chapter5"
HYBRID = {"mean_lower", "mean_upper", "std_lower", "std_upper"}
VARIABLES = {
    "deterministic": {"deflection", "contact_force"},
    "deterministic_decoupled": {"deflection", "contact_force"},
    "deterministic_analytic_coupled": {"deflection", "contact_force"},
    "ripm": HYBRID, "ripm2": HYBRID, "hsm": HYBRID,
}
TABLES = [f"table_5_{n}" for n in range(3, 11)]
FIGURES = [f"fig_5_{n}" for n in range(2, 18)]
TABLE_COLUMNS = {"table", "quantity", "time_s", "bound", "ripm", "hsm", "ripm_vs_hsm_pct",
                 "ripm2", "thesis_ripm", "thesis_hsm", "thesis_difference_pct",
                 "ripm_vs_thesis_pct", "hsm_vs_thesis_pct", "axles_ripm", "axles_hsm",
                 "vbi_version", "config_sha256", "seed", "samples_hsm_outer",
                 "samples_hsm_inner"}


def _cases():
    return yaml.safe_load(QUICK.read_text())["chapters"]["chapter5"]["cases"]


@pytest.mark.slow
def test_chapter5_end_to_end(quick_all):
    work, cfg = quick_all
    cases = cfg["chapters"]["chapter5"]["cases"]
    for case_id, case in cases.items():
        names = ["deterministic", "deterministic_decoupled", "deterministic_analytic_coupled",
                 "ripm", "ripm2"] + (["hsm"] if "hsm" in case["methods"] else [])
        for name in names:
            ds = check_dataset(work / CH5 / case_id / f"{name}.nc", VARIABLES[name], case_id)
            if name in ("ripm", "ripm2", "hsm"):
                assert np.all(ds["mean_lower"] <= ds["mean_upper"] + 1e-15)
                assert np.all(ds["std_lower"] <= ds["std_upper"] + 1e-15)
                assert np.all(ds["std_lower"] >= 0)
            if name == "hsm":
                assert int(ds.attrs["samples_hsm_inner"]) == case["samples"]["hsm_inner"]
                assert int(ds.attrs["superposition"]) == 0  # the real nested loop
            if name == "ripm2":
                assert int(ds.attrs["perturbation_order"]) == 2
            if name == "deterministic_decoupled":
                assert ds.attrs["solver"] == "decoupled" and "analytic" in ds.attrs["beam"]
        assert not list((work / CH5 / case_id).glob("hsm.shard-*"))  # temporary, removed
    for table in TABLES:
        rows = read_rows(work / CH5 / "tables" / f"{table}.csv")
        assert TABLE_COLUMNS <= set(rows[0]), table
        data = [r for r in rows if r["quantity"] in ("mean", "std")]
        assert len(data) == 14 and rows[-1]["quantity"] == "wall_time"
        assert all(float(r["thesis_ripm"]) > 0 and float(r["ripm"]) > 0 for r in data)
        assert all(float(r["axles_ripm"]) >= 0 and float(r["hsm"]) > 0 for r in data)
        md = (work / CH5 / "tables" / f"{table}.md").read_text()
        assert md.startswith(f"# Table 5.{table.split('_')[-1]}:")
        assert "| thesis RIPM" in md and rows[0]["config_sha256"] in md
    rows = read_rows(work / CH5 / "tables" / "fe_coupled_vs_analytic_decoupled.csv")
    assert {r["case"] for r in rows} == set(cases)
    assert all(float(r["fe_coupled_max_m"]) > 0 for r in rows)
    rows = read_rows(work / CH5 / "tables" / "ripm_first_vs_second_vs_hsm.csv")
    assert {r["case"] for r in rows} == {c for c, v in cases.items() if v.get("times")}
    assert (work / CH5 / "tables" / "ripm_first_vs_second_vs_hsm.md").read_text().startswith(
        "# RIPM (first order)")
    for fig in FIGURES:
        check_figure(work / CH5 / "figures" / f"{fig}.png", work / CH5 / "figures" / f"{fig}.pdf")
    errata = (work / CH5 / "ERRATA.md").read_text()
    assert errata.startswith("# Chapter 5") and "Table 5.1 swaps" in errata
    bench = work / "results" / "benchmarks" / "chapter5"
    assert (bench / "table5_3.tsv").is_file() and (bench / "table5_3" / "hsm.tsv").is_file()


@pytest.mark.slow
def test_chapter5_tables_obey_the_model(quick_all):
    """What the thesis's tables violate, ours must satisfy (ERRATA.md)."""
    work, _ = quick_all

    def col(table, quantity, key, bound=None):
        return np.array([float(r[key]) for r in read_rows(work / CH5 / "tables" / f"{table}.csv")
                         if r["quantity"] == quantity and (bound is None or r["bound"] == bound)])

    # E and I act only as EI; first-order std is linear in the COV (0.05 / 0.02)
    np.testing.assert_allclose(col("table_5_5", "std", "ripm"), col("table_5_6", "std", "ripm"),
                               rtol=1e-9)
    np.testing.assert_allclose(col("table_5_8", "std", "ripm") / col("table_5_9", "std", "ripm"),
                               2.5, rtol=1e-9)
    # single-point load: W is proportional to m1 + m2 + m_v, so at ICR 0.2 upper/lower = 1.5
    up, lo = col("table_5_3", "mean", "ripm", "upper"), col("table_5_3", "mean", "ripm", "lower")
    np.testing.assert_allclose(up / lo, 1.2 / 0.8, rtol=1e-6)
    # the thesis's values are shown under the bound they are (Table 5.4's swapped headers)
    assert np.all(col("table_5_4", "std", "thesis_ripm", "upper")
                  > col("table_5_4", "std", "thesis_ripm", "lower"))


@pytest.mark.slow
def test_chapter5_caching(quick_all):
    work, _ = quick_all
    r = snakemake(work, "-n", "chapter5")
    assert r.returncode == 0, r.stderr[-2000:]
    assert "Nothing to be done" in r.stdout + r.stderr, planned_jobs(r.stdout + r.stderr)

    def edit(cfg):
        cfg["chapters"]["chapter5"]["cases"]["table5_10"]["random"]["E"]["cov"] = 0.04

    write_config(work / "cfg_edited.yaml", edit)
    r = snakemake(work, "-n", "chapter5", configfile="cfg_edited.yaml")
    assert r.returncode == 0, r.stderr[-2000:]
    jobs = planned_jobs(r.stdout + r.stderr)
    assert sorted(jobs) == sorted([
        ("solve_chapter5_table5_10", ""),
        ("chapter5_hsm", "case=table5_10"),
        ("chapter5_table", "table=table_5_10"),
        ("chapter5_figure", "figure=fig_5_13"),
        ("chapter5_fe_vs_decoupled", ""),
        ("chapter5_orders", ""),
        ("chapter5_errata", ""),
        ("chapter5", ""),
    ]), jobs

    def relabel(cfg):
        cfg["chapters"]["chapter5"]["cases"]["fig5_9"]["label"] = "renamed"

    write_config(work / "cfg_label.yaml", relabel)
    r = snakemake(work, "-n", "chapter5", configfile="cfg_label.yaml")
    jobs = planned_jobs(r.stdout + r.stderr)
    assert not [j for j in jobs if j[0].startswith("solve_") or j[0] == "chapter5_hsm"], jobs
    assert ("chapter5_figure", "figure=fig_5_9") in jobs


@pytest.mark.slow
def test_hsm_shard_merge_is_exact(tmp_path):
    """hsm.nc from 3 shard jobs + merge equals the unsharded job's, bit for bit.

    Bit for bit because every coupled-solver call then holds the same samples (one outer
    sample x 1000 inner, vbi.uq.hybrid.hsm's batch); with fewer inner samples several outer
    samples share a call, the grouping depends on the shard boundaries and the results agree
    to round-off only (the merge itself, a min/max, is always exact).
    """
    target = f"{CH5}/table5_8/hsm.nc"
    out = {}
    for shards in (1, 3):
        work = tmp_path / f"shards{shards}"
        work.mkdir()

        def edit(cfg, shards=shards):
            cfg["chapters"]["chapter5"]["shards"] = shards
            cfg["chapters"]["chapter5"]["cases"]["table5_8"]["samples"]["hsm_inner"] = 1000

        write_config(work / "cfg.yaml", edit)
        r = snakemake(work, "-j2", target)
        assert r.returncode == 0, r.stderr[-3000:]
        jobs = {j for j, _ in planned_jobs(r.stdout + r.stderr)}
        assert ("chapter5_hsm_merge" in jobs) == (shards > 1), jobs
        assert not list((work / CH5 / "table5_8").glob("hsm.shard-*"))
        with xr.open_dataset(work / target, engine="netcdf4") as ds:
            out[shards] = ds.load()
    for v in HYBRID:
        np.testing.assert_array_equal(out[3][v].values, out[1][v].values)
    assert out[3].attrs["shard"] == "merged 3" and out[1].attrs["shard"] == "0/1"
    assert out[3].attrs["config_sha256"] == out[1].attrs["config_sha256"]


def test_hsm_merge_checks_its_shards(half_car_case):
    """merge(): any order gives the same result; shards of different cases are refused."""
    import hsm as hsm_script

    from vbi.methods import run_method

    case = dict(half_car_case, solver="coupled",
                bridge=dict(half_car_case["bridge"], n_elements=6, n_modes=3),
                vehicle=dict(half_car_case["vehicle"], contact="single_point"),
                random={"E": {"cov": 0.05}}, interval={"m1": {"icr": 0.1}, "m_v": {"icr": 0.1}},
                samples={"hsm_outer": 6, "hsm_inner": 1000}, dt=0.05)
    from vbi.config import validate_case

    case = validate_case(case)
    whole = run_method(case, "hsm", case_id="c")
    parts = [run_method(case, "hsm", case_id="c", shard=(i, 3)) for i in range(3)]
    merged = hsm_script.merge(parts[::-1])
    for v in HYBRID:
        np.testing.assert_array_equal(merged[v].values, whole[v].values)
    other = run_method(dict(case, seed=8), "hsm", case_id="c", shard=(2, 3))
    with pytest.raises(ValueError, match="cannot be merged"):
        hsm_script.merge(parts[:2] + [other])
    with pytest.raises(ValueError, match="are not 0..2"):
        hsm_script.merge(parts[:2])


def test_optional_rough_case_is_valid():
    """The commented rough-road case of each config is a valid case when uncommented."""
    from vbi.config import validate_case

    for path in (REPO / "config" / "config.yaml", QUICK):
        text = path.read_text()
        block = re.search(r"# BEGIN optional rough case\n(.*?)\n\s*# END optional rough case",
                          text, re.S).group(1)
        lines = [re.sub(r"^\s*# ", "", ln) for ln in block.splitlines()]
        case = yaml.safe_load("\n".join(lines))["rough_axles"]
        case = validate_case(case)
        assert case["road"]["A_r"] > 0 and case["vehicle"]["contact"] == "axles"


def test_quick_chapter5_has_the_default_cases():
    default = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    assert set(default["chapters"]["chapter5"]["cases"]) == set(_cases())
    for c in _cases().values():
        assert c["solver"] == "coupled" and c["bridge"]["n_elements"] >= 1


def test_thesis_size_hsm_overlay_changes_only_the_table_cases_samples():
    """config/chapter5_thesis_hsm.yaml, merged onto config/config.yaml as Snakemake merges
    --configfile files, is a valid config whose only change is the eight table cases' HSM
    sizes (208 x 2000, the thesis's scale)."""
    from snakemake.common.configfile import load_configfile
    from snakemake.utils import update_config

    from vbi.config import validate_config

    main = load_configfile(REPO / "config" / "config.yaml")
    merged = load_configfile(REPO / "config" / "config.yaml")
    update_config(merged, load_configfile(REPO / "config" / "chapter5_thesis_hsm.yaml"))
    validate_config(merged)
    before, after = main["chapters"]["chapter5"]["cases"], merged["chapters"]["chapter5"]["cases"]
    changed = {c for c in before if before[c] != after[c]}
    assert changed == {f"table5_{n}" for n in range(3, 11)}
    for c in changed:
        assert after[c]["samples"] == {"hsm_outer": 208, "hsm_inner": 2000}
        assert {k: v for k, v in after[c].items() if k != "samples"} == {
            k: v for k, v in before[c].items() if k != "samples"}
    assert merged["chapters"]["chapter5"]["shards"] == main["chapters"]["chapter5"]["shards"]
