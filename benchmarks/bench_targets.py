"""Wall time of every study target at full size: `snakemake -j2 <study>` one after another in
a fresh working directory, then `all` (which then only renders results/SUMMARY.md); with
``--fresh-all`` first `snakemake -j2 all` alone in another fresh directory (the main job as a
user runs it: every study's jobs scheduled together).

    python benchmarks/bench_targets.py WORKDIR [--configfile F ...] [--cores 2]
                                       [--fresh-all] [--out timings.json]

WORKDIR must not exist (nothing is overwritten). Prints a Markdown table (target, jobs, wall
time, the machine's load average before and after) and, with ``--out``, writes the figures
as JSON: docs/results/timings.json is such a file, and the README's target table
(docs/render_readme.py) shows its times. The full run takes tens of minutes.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def _run(target: str, workdir: Path, configfiles: list[str], cores: int) -> dict:
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"),
           "--directory", str(workdir), f"-j{cores}", target, "--configfile", *configfiles]
    load0 = os.getloadavg()[0]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    log = proc.stdout + proc.stderr
    (workdir / f"bench_{target}.log").write_text(log, encoding="utf-8")
    if proc.returncode:
        raise SystemExit(f"{target}: snakemake failed (log: {workdir}/bench_{target}.log)")
    done = re.findall(r"(\d+) of (\d+) steps", log)
    return {"target": target, "jobs": int(done[-1][1]) if done else 0, "wall_s": wall,
            "load_before": load0, "load_after": os.getloadavg()[0]}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("workdir", type=Path)
    ap.add_argument("--configfile", nargs="+", default=[str(ROOT / "config" / "config.yaml")])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--fresh-all", action="store_true",
                    help="first `all` alone in WORKDIR/all (then the studies in WORKDIR/studies)")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args(argv)
    if args.workdir.exists():
        raise SystemExit(f"{args.workdir}: exists; give a new directory")
    configfiles = [str(Path(c).resolve()) for c in args.configfile]
    studies = {}
    for c in configfiles:
        studies.update((yaml.safe_load(Path(c).read_text()) or {}).get("studies") or {})
    args.workdir.mkdir(parents=True)
    fresh = None
    by_study = args.workdir
    if args.fresh_all:
        (args.workdir / "all").mkdir()
        fresh = _run("all", args.workdir / "all", configfiles, args.cores)
        print(f"all (fresh directory): {fresh['jobs']} jobs, {fresh['wall_s'] / 60:.1f} min",
              flush=True)
        by_study = args.workdir / "studies"
        by_study.mkdir()
    rows = []
    for target in [*studies, "all"]:
        rows.append(_run(target, by_study, configfiles, args.cores))
        r = rows[-1]
        print(f"{target}: {r['jobs']} jobs, {r['wall_s'] / 60:.1f} min", flush=True)
    total = sum(r["wall_s"] for r in rows)
    print("\n| target | jobs | wall time | load average before / after |\n|---|---|---|---|")
    for r in rows:
        print(f"| `{r['target']}` | {r['jobs']} | {r['wall_s'] / 60:.1f} min | "
              f"{r['load_before']:.1f} / {r['load_after']:.1f} |")
    print(f"| total | {sum(r['jobs'] for r in rows)} | {total / 60:.1f} min | |")
    if fresh is not None:
        print(f"| `all` alone, fresh directory | {fresh['jobs']} | {fresh['wall_s'] / 60:.1f} min "
              f"| {fresh['load_before']:.1f} / {fresh['load_after']:.1f} |")
    if args.out:
        out = {"machine": f"{platform.machine()}, {os.cpu_count()} CPUs, Python "
                          f"{platform.python_version()}", "cores": args.cores,
               "configfiles": [Path(c).name for c in configfiles], "targets": rows}
        if fresh is not None:
            out["all_fresh"] = fresh
        args.out.write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
