"""The whole workflow as users run it (issue 6): ``all`` end to end on config/quick.yaml with
the HTML report, the caching contract across chapters, and interrupted runs that resume.

``quick_all`` (conftest.py) is the one ``snakemake -j2 all`` run; every run happens in a
temporary directory (tests/wfhelpers.py), never in the repository.
"""

import os
import re
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from wfhelpers import QUICK, planned_jobs, read_rows, snakemake, snakemake_command, write_config

CHAPTERS = ("chapter2", "chapter3", "chapter4", "chapter5")


@pytest.mark.slow
def test_report_holds_every_figure_and_table_with_a_caption(quick_all):
    work, _ = quick_all
    r = snakemake(work, "--report", "report.html")
    assert r.returncode == 0, r.stderr[-3000:]
    html = (work / "report.html").read_text(encoding="utf-8")
    assert len(html) > 1_000_000
    # self-contained: scripts, styles and results are embedded, nothing is fetched
    assert not re.search(r"<script[^>]+src=|<link[^>]+href=\"http", html)
    products = {}
    for chapter in CHAPTERS:
        products[chapter] = (sorted((work / "results" / chapter / "figures").glob("*.png"))
                             + sorted((work / "results" / chapter / "tables").glob("*.csv")))
        assert products[chapter], chapter
    n_products = sum(map(len, products.values()))
    assert n_products >= 16 + 8 + 2 + 16 + 7 + 8 + 2 + 8  # figures + tables of the thesis
    # every product is in the report, with its own caption: the thesis figure/table it
    # reproduces, then the parameters of its cases
    entries = re.findall(r'"results/(chapter\d)/(figures|tables)/([\w.]+)": \{(.*?)"caption": '
                         r'"(.*?)", "mime_type"', html)
    seen = {(ch, name): caption for ch, _, name, _, caption in entries}
    for chapter, files in products.items():
        for f in files:
            caption = seen.get((chapter, f.name))
            assert caption is not None, f"{chapter}/{f.name} missing from the report"
            assert "Parameters of the " in caption and "config sha256" in caption, f.name
            m = re.match(r"(fig|table)_(\d)_(\d+)", f.stem)
            if m:  # a thesis product: its caption names it
                kind = "Fig" if m[1] == "fig" else "Table"
                assert f"{kind} {m[2]}.{m[3]}" in caption, (f.name, caption[:200])
    for chapter in CHAPTERS:
        assert f"results/{chapter}/ERRATA.md" in html
    # a caption lists the case's own parameters, e.g. Table 2.6's E and its COV
    cap = seen[("chapter2", "table_2_6.csv")]
    assert "table2_6" in cap and "E cov=0.05" in cap and "speed: 5" in cap


@pytest.mark.slow
def test_editing_one_case_reruns_only_its_chain(quick_all):
    """Across the whole workflow (target ``all``): one parameter of one Chapter 5 case changed
    replans that case's solver and HSM jobs and the products built from its files, nothing of
    the other cases or chapters."""
    work, _ = quick_all
    r = snakemake(work, "-n", "all")
    assert "Nothing to be done" in r.stdout + r.stderr, planned_jobs(r.stdout + r.stderr)

    def edit(cfg):
        cfg["chapters"]["chapter5"]["cases"]["table5_10"]["speed"] = 6.0

    write_config(work / "cfg_all_edited.yaml", edit)
    r = snakemake(work, "-n", "all", configfile="cfg_all_edited.yaml")
    assert r.returncode == 0, r.stderr[-2000:]
    jobs = planned_jobs(r.stdout + r.stderr)
    shards = yaml.safe_load(QUICK.read_text())["chapters"]["chapter5"].get("shards", 1)
    hsm = ([("chapter5_hsm", f"case=table5_10, i={i}") for i in range(shards)]
           + [("chapter5_hsm_merge", "case=table5_10")]) if shards > 1 else [
        ("chapter5_hsm", "case=table5_10")]
    expected = [("solve_chapter5_table5_10", ""), *hsm,
                ("chapter5_table", "table=table_5_10"),  # the case's table
                ("chapter5_figure", "figure=fig_5_13"),  # and figure
                ("chapter5_orders", ""),  # RIPM vs RIPM2 vs HSM of every table case
                ("chapter5_fe_vs_decoupled", ""),  # every case's deterministic response
                ("chapter5_errata", ""),  # reads the tables
                ("all", "")]
    assert sorted(jobs) == sorted(expected), jobs


def _solver_pids(group: int, script: str) -> list[int]:
    """Processes of the process group ``group`` running the workflow script ``script``."""
    pids = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            if (script.encode() in (d / "cmdline").read_bytes()
                    and os.getpgid(int(d.name)) == group):
                pids.append(int(d.name))
        except (OSError, ProcessLookupError):
            pass
    return pids


def _mcsm_table(work: Path) -> list[float]:
    rows = read_rows(work / "results/chapter2/tables/table_2_10.csv")
    return [float(r["mcsm"]) for r in rows if r["quantity"] == "std"]


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/cmdline").exists(), reason="needs /proc (Linux)")
def test_interrupted_runs_leave_no_partial_output_and_resume(tmp_path):
    """Three interruptions of a solver job that has written some of its outputs (its Monte
    Carlo, the last, still running): (a) the job's process is killed (OOM killer, scancel),
    (b) Ctrl-C on Snakemake, (c) everything killed at once (power loss; Snakemake's lock then
    stays, and ``--unlock`` is the documented first step). After each: every NetCDF on disk
    is complete; ``snakemake -j2 chapter2`` alone resumes and completes; nothing is left to
    do; the results are the same in all three."""
    from vbi.io import read_dataset, stale_reason

    def trimmed(cfg):  # one Chapter 2 case, with a Monte Carlo long enough to be caught
        case = cfg["chapters"]["chapter2"]["cases"]["table2_10"]
        case["samples"]["mc"] = 150_000
        cfg["chapters"] = {"chapter2": {"cases": {"table2_10": case}}}

    results = {}
    for mode in ("job", "ctrl-c", "power-loss"):
        work = tmp_path / mode
        work.mkdir()
        write_config(work / "cfg.yaml", trimmed)
        out = work / "results/chapter2/table2_10"
        proc = subprocess.Popen(snakemake_command(work, "-j2", "chapter2"), cwd=work,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                                start_new_session=True, env=dict(os.environ, MPLBACKEND="Agg"))
        deadline = time.monotonic() + 300
        while not (out / "rvfmm.nc").exists() and proc.poll() is None:
            assert time.monotonic() < deadline
            time.sleep(0.02)
        pids = _solver_pids(proc.pid, "solve_case.py")
        assert proc.poll() is None and pids and not (out / "mcsm.nc").exists(), mode
        if mode == "job":
            for pid in pids:
                os.kill(pid, signal.SIGKILL)
        elif mode == "ctrl-c":
            os.kill(proc.pid, signal.SIGINT)
        else:
            os.killpg(proc.pid, signal.SIGKILL)
        _, err = proc.communicate(timeout=300)
        assert proc.returncode != 0, mode
        if mode == "job":
            assert "Removing output files of failed job solve_chapter2_table2_10" in err
        # no partial output: every NetCDF present is a complete vbi file
        for nc in (work / "results").rglob("*.nc"):
            assert stale_reason(nc) is None, (mode, nc)
        if mode == "power-loss":
            r = snakemake(work, "-j2", "chapter2")
            assert r.returncode != 0 and "--unlock" in r.stderr, mode
            assert snakemake(work, "--unlock", "chapter2").returncode == 0
        r = snakemake(work, "-j2", "chapter2")
        assert r.returncode == 0, (mode, r.stderr[-3000:])
        r = snakemake(work, "-n", "chapter2")
        assert "Nothing to be done" in r.stdout + r.stderr, (mode, r.stdout[-2000:])
        assert not list((work / "results").rglob("*.tmp")), mode
        names = {p.name for p in out.glob("*.nc")}
        assert names == {"deterministic.nc", "rvfmm.nc", "rvfmm2.nc", "mcsm.nc",
                         "deterministic_coupled.nc"}, (mode, names)
        mcsm = read_dataset(out / "mcsm.nc")
        assert int(mcsm.attrs["samples_mc"]) == 150_000
        results[mode] = (mcsm["std"].values, _mcsm_table(work))
    for mode in ("ctrl-c", "power-loss"):
        np.testing.assert_array_equal(results[mode][0], results["job"][0])
        assert results[mode][1] == results["job"][1]
