# Shared by every chapter: the validated case table, result paths, and one solver rule per case.
#
# Caching contract (DESIGN.md): a job sees, through `params:`, only its own case section (plain
# JSON data, keys sorted) and vbi.__version__; scripts never read snakemake.config. Snakemake 9
# reruns a job when its params change, so editing one case reruns that case's solver job and
# what is built from its files, nothing else. The descriptive keys `label` and `thesis` are
# left out of the solver params: relabelling a case re-renders, it never recomputes.
#
# One solver job per case (not per method): every method of a case gets the same params, so
# the case is the unit of caching either way, and a job costs ~2 s of interpreter and import
# time (numpy, scipy.stats, xarray) before any work; per-method jobs would double the quick
# run. Each method still writes its own NetCDF, results/<chapter>/<case>/<method>.nc, with its
# wall time in the `wall_time_s` attribute; the job's benchmark is results/benchmarks/.

import json
import re

import vbi
from vbi.config import canonical_json, config_sha256, iter_cases

VBI_VERSION = vbi.__version__

#: keys of a case that describe it but do not change any result
DESCRIPTIVE_KEYS = ("label", "thesis")

#: {chapter: {case_id: validated case (seed resolved), plain JSON data}}
CASES = {}
for _chapter, _case_id, _case in iter_cases(VALID_CONFIG):
    CASES.setdefault(_chapter, {})[_case_id] = json.loads(canonical_json(_case))


def case_section(chapter, case_id):
    """The whole validated section of one case (for provenance hashes and labels)."""
    return CASES[chapter][case_id]


def solver_case(chapter, case_id):
    """What a solver job receives: the case section minus its descriptive keys."""
    return {k: v for k, v in CASES[chapter][case_id].items() if k not in DESCRIPTIVE_KEYS}


def sections_sha256(chapter, case_ids):
    """SHA-256 of the case sections a table or figure is built from."""
    return config_sha256({c: CASES[chapter][c] for c in case_ids})


def result(chapter, case_id, name):
    """results/<chapter>/<case>/<name>.nc (name: a method, or deterministic_<solver>)."""
    return f"results/{chapter}/{case_id}/{name}.nc"


def solver_tasks(chapter, case_id):
    """[[output name, method, solver override or None], ...] of one case's solver job.

    Every method the case lists, plus the deterministic response of the fully coupled solver
    (the thesis approximates it) and, where the case's own `deterministic` output is not a
    decoupled one, the decoupled response, for the coupled-vs-decoupled comparison.
    """
    case = CASES[chapter][case_id]
    tasks = [[m, m, None] for m in case["methods"]]
    tasks.append(["deterministic_coupled", "deterministic", "coupled"])
    if case["solver"] != "decoupled" or "deterministic" not in case["methods"]:
        tasks.append(["deterministic_decoupled", "deterministic", "decoupled"])
    return tasks


def solver_outputs(chapter, case_id):
    return {name: result(chapter, case_id, name) for name, _, _ in solver_tasks(chapter, case_id)}


def reference(chapter, case_id, solver):
    """Path of the case's deterministic response computed with `solver`."""
    case = CASES[chapter][case_id]
    if solver == "decoupled" and case["solver"] == "decoupled" and (
            "deterministic" in case["methods"]):
        return result(chapter, case_id, "deterministic")
    return result(chapter, case_id, f"deterministic_{solver}")


def case_results(chapter, case_id, names):
    """Paths of the named outputs of one case (names not produced by the case are skipped)."""
    have = solver_outputs(chapter, case_id)
    return [have[n] for n in names if n in have]


def solve_rule_name(chapter, case_id):
    return "solve_" + re.sub(r"\W", "_", f"{chapter}_{case_id}")


#: chapters whose rules file defines its own solver jobs (chapter3.smk: several cases per job;
#: chapter4.smk, chapter5.smk: HSM in shards); every other chapter gets one generic job per
#: case below
OWN_SOLVER_RULES = ("chapter3", "chapter4", "chapter5")

for _chapter, _cases in CASES.items():
    if _chapter in OWN_SOLVER_RULES:
        continue
    for _case_id in _cases:

        rule:
            name:
                solve_rule_name(_chapter, _case_id)
            output:
                **solver_outputs(_chapter, _case_id),
            params:
                case=solver_case(_chapter, _case_id),
                case_id=_case_id,
                tasks=solver_tasks(_chapter, _case_id),
                vbi_version=VBI_VERSION,
            log:
                f"results/logs/{_chapter}/{_case_id}/solve.log",
            benchmark:
                f"results/benchmarks/{_chapter}/{_case_id}.tsv"
            threads: 1
            script:
                "../scripts/solve_case.py"


# -- report ---------------------------------------------------------------------------------
# `snakemake --report report.html` collects every figure (PNG), table (CSV) and ERRATA.md
# marked with report() below, grouped by chapter. Each product's rule carries its caption as
# the param `caption` (reStructuredText built here: the thesis figure/table it reproduces, what
# it shows, and the parameters of every case it is built from); workflow/report/caption.rst
# prints it. A caption is part of the params, so editing a case's label re-renders, never
# recomputes, as for the products themselves.
CAPTION = "../report/caption.rst"  # relative to workflow/rules/


def in_report(path, chapter, subcategory):
    """``path`` flagged for the report under "Chapter N" / ``subcategory``."""
    return report(path, caption=CAPTION, category=chapter.replace("chapter", "Chapter "),
                  subcategory=subcategory)


def _rst_escape(text):
    return re.sub(r"([\\*`|_])", r"\\\1", str(text))


def _fmt(value):
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, list):
        return "[" + ", ".join(_fmt(v) for v in value) + "]"
    return "none" if value is None else str(value)


def _case_leaves(case):
    """{section: {name: "value"}} of one case's parameters (label/thesis and empty sections
    left out; a vehicle's model first)."""
    out = {}
    for key, value in case.items():
        if key in DESCRIPTIVE_KEYS or value is None or value == {}:
            continue
        if not isinstance(value, dict):
            out[key] = {"": _fmt(value)}
            continue
        leaves = {}
        for k, v in sorted(value.items(), key=lambda kv: kv[0] != "model"):
            leaves[k] = (" ".join(f"{a}={_fmt(b)}" for a, b in v.items())  # E: {cov: 0.05}
                         if isinstance(v, dict) else _fmt(v))
        out[key] = leaves
    return out


def _caption_lines(leaves, indent):
    import textwrap

    lines = []
    for section, items in leaves.items():
        text = ", ".join(f"{k}={v}" if k and "=" not in v else f"{k} {v}".strip()
                         for k, v in items.items())
        lines += textwrap.wrap(f"{section}: {text}", width=96, initial_indent=indent,
                               subsequent_indent=indent + "    ", break_on_hyphens=False)
    return lines


def report_caption(chapter, title, case_ids, note=""):
    """Caption of one product: ``title`` (names the thesis figure/table), ``note``, then the
    case parameters (SI units; those shared by all cases once, then each case's own)."""
    leaves = {c: _case_leaves(CASES[chapter][c]) for c in case_ids}
    first = leaves[case_ids[0]]
    shared = {sec: {k: v for k, v in items.items()
                    if all(other.get(sec, {}).get(k, None) == v for other in leaves.values())}
              for sec, items in first.items()} if len(case_ids) > 1 else {}
    shared = {sec: items for sec, items in shared.items() if items}
    lines = [f"**{_rst_escape(title)}**", ""]
    if note:
        lines += [_rst_escape(note), ""]
    lines += [f"Parameters of the {len(case_ids)} case(s) it is built from (config "
              f"chapters.{chapter}.cases, SI units), vbi {VBI_VERSION}, config sha256 of these "
              f"sections {sections_sha256(chapter, case_ids)[:16]}:", "", "::", ""]
    if shared:
        lines += ["  common to all:"] + _caption_lines(shared, "    ")
    for c in case_ids:
        own = {sec: {k: v for k, v in items.items() if shared.get(sec, {}).get(k) != v}
               for sec, items in leaves[c].items()}
        lines.append(f"  {c}: {CASES[chapter][c].get('label', c)}")
        lines += _caption_lines({sec: items for sec, items in own.items() if items}, "    ")
    return "\n".join(lines) + "\n"


def errata_caption(chapter):
    n = chapter[len("chapter"):]
    return (f"**Chapter {n} errata**\n\nEach disagreement between our results and the "
            f"thesis's Chapter {n} tables and figures, why it arises, with our numbers "
            "(the README's Errata section summarises them).\n")


# -- stale outputs -------------------------------------------------------------------------
# Snakemake trusts any existing output file. A NetCDF result that is unreadable (e.g. a disk
# filled up mid-write by another tool), lacks vbi's provenance, or was written by another vbi
# version must not be reused: before planning, such a file is moved aside to <file>.stale
# (kept for inspection, never deleted) so that the job that makes it runs again. Temporary
# files of writers that were killed outright (every vbi output is written under a temporary
# name, then renamed) are deleted; those of writers still running are left alone.
def _quarantine_stale_results(root="results"):
    from pathlib import Path

    from vbi._atomic import remove_orphans
    from vbi.io import stale_reason

    if Path(root).is_dir():
        for path in remove_orphans(root):
            print(f"vbi: removed {path}, left by an interrupted writer", file=sys.stderr)
    for path in sorted(Path(root).glob("*/*/*.nc")):
        reason = stale_reason(path)
        if reason is not None:
            path.replace(path.with_name(path.name + ".stale"))
            print(f"vbi: {path} will be rebuilt: {reason}", file=sys.stderr)


_quarantine_stale_results()
