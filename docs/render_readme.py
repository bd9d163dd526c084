"""Re-render the generated blocks of README.md (maintainers' tool).

    python docs/render_readme.py [--checks results/checks.json]

* ``<!-- methods:begin/end -->``: the method table, ``vbi methods`` (the registry);
* ``<!-- targets:begin/end -->``: one row per study of config/config.yaml (cases, result
  files, tables, figures, from the workflow plan) with its wall time in
  docs/results/timings.json (``benchmarks/bench_targets.py --out``);
* ``<!-- summary:begin/end -->``: config/summary.md rendered with docs/results/checks.json.
  ``--checks`` / ``--timings`` first copy a run's results/checks.json / timings there (run
  them after a full-size run).

The tests check that both blocks are what this script writes (tests/test_study.py).
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

from vbi.methods import methods_table
from vbi.workflow import render_summary

ROOT = Path(__file__).resolve().parents[1]
RECORDED = ROOT / "docs" / "results" / "checks.json"
TIMINGS = ROOT / "docs" / "results" / "timings.json"


def targets_table(timings: dict) -> str:
    """The README's study-target table: what each target builds and how long it took."""
    from vbi.config import load_configfiles
    from vbi.products import product_type
    from vbi.tasks import parse_output
    from vbi.workflow import plan

    p = plan(load_configfiles([ROOT / "config" / "config.yaml"]), str(ROOT))
    wall = {r["target"]: r for r in timings["targets"]}
    rows = ["| target | study | methods | cases | result files | tables | figures | "
            f"wall time ({timings['cores']} cores) |", "|---|---|---|---|---|---|---|---|"]
    for name, st in p.studies.items():
        kinds = [product_type(spec) for spec in st.products.values()]
        files = [f for f in p.study_targets(name) if f.endswith(".nc")]
        what = " ".join(st.description.split()).split(": ")[0].split(" (")[0]
        methods = sorted({parse_output(o)[0] for job in p.solve if job.study == name
                          for outs in job.tasks.values() for o in outs})
        r = wall.get(name)
        rows.append(f"| `{name}` | {what} | {', '.join(methods)} | {len(st.cases)} | "
                    f"{len(files)} | "
                    f"{kinds.count('table')} | {kinds.count('figure')} | "
                    + (f"{r['wall_s'] / 60:.1f} min ({r['jobs']} jobs) |" if r else "not timed |"))
    total = sum(r["wall_s"] for r in timings["targets"])
    fresh = timings.get("all_fresh")
    rows.append("| `all` | every study, then `results/SUMMARY.md` | | | | | | "
                + (f"**{fresh['wall_s'] / 60:.1f} min** ({fresh['jobs']} jobs, a fresh "
                   f"directory); {total / 60:.1f} min " if fresh else f"{total / 60:.1f} min ")
                + "the targets one after another |")
    return ("\n".join(rows) + f"\n\nTimes measured on {timings['machine']} "
            "(`benchmarks/bench_targets.py --fresh-all`: `snakemake -j2 all` alone in a fresh "
            "directory, then the targets one after another in another).\n")


def _replace(text: str, name: str, block: str) -> str:
    begin, end = f"<!-- {name}:begin -->\n", f"<!-- {name}:end -->"
    if begin not in text or end not in text:
        raise SystemExit(f"README.md: the markers {begin.strip()} ... {end} are missing")
    head, rest = text.split(begin, 1)
    return head + begin + block + end + rest.split(end, 1)[1]


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--checks", type=Path, help="a run's results/checks.json to record first")
    ap.add_argument("--timings", type=Path, help="bench_targets.py --out JSON to record first")
    args = ap.parse_args(argv)
    if args.checks is not None:
        json.loads(args.checks.read_text(encoding="utf-8"))  # a broken file fails here
        shutil.copyfile(args.checks, RECORDED)
    if args.timings is not None:
        json.loads(args.timings.read_text(encoding="utf-8"))
        shutil.copyfile(args.timings, TIMINGS)
    readme = ROOT / "README.md"
    text = readme.read_text(encoding="utf-8")
    text = _replace(text, "methods", methods_table())
    text = _replace(text, "targets", targets_table(json.loads(TIMINGS.read_text("utf-8"))))
    summary = json.loads(RECORDED.read_text(encoding="utf-8"))
    text = _replace(text, "summary", render_summary(
        summary, (ROOT / "config" / "summary.md").read_text(encoding="utf-8")))
    readme.write_text(text, encoding="utf-8")
    print(f"README.md: methods, targets and summary blocks rendered (checks of vbi "
          f"{summary['vbi_version']})")


if __name__ == "__main__":
    main()
