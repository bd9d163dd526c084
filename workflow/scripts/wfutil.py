"""Helpers shared by the workflow scripts (importable: Snakemake puts this directory on
``sys.path`` for ``script:`` jobs; outside Snakemake run the scripts from the repo root)."""

from __future__ import annotations

import logging
import math
import os
import sys
from pathlib import Path


def setup_logging(log_path: str | os.PathLike | None, name: str) -> logging.Logger:
    """Log to ``log_path`` (the rule's ``log:``) or to stderr; warnings are captured too."""
    logger = logging.getLogger(name)
    logger.setLevel(logging.INFO)
    logger.handlers.clear()
    if log_path:
        Path(log_path).parent.mkdir(parents=True, exist_ok=True)
        handler: logging.Handler = logging.FileHandler(log_path, mode="w", encoding="utf-8")
    else:
        handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
    logger.addHandler(handler)
    logging.captureWarnings(True)
    wlog = logging.getLogger("py.warnings")
    wlog.handlers.clear()
    wlog.addHandler(handler)
    return logger


def load_results(paths) -> dict[str, dict[str, object]]:
    """``{case_id: {name: Dataset}}`` from ``results/<chapter>/<case>/<name>.nc`` paths.

    Files are read with :func:`vbi.io.read_dataset`, which raises ``StaleOutputError`` for a
    corrupt file or one written by another vbi version.
    """
    from vbi.io import read_dataset

    out: dict[str, dict[str, object]] = {}
    for p in map(Path, paths):
        out.setdefault(p.parent.name, {})[p.stem] = read_dataset(p)
    return out


def read_rows(path) -> list[dict[str, str]]:
    """The rows of a CSV table (as the table scripts write them) as dicts."""
    import csv

    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def to_float(x) -> float:
    """A CSV cell as a float; an empty cell is NaN."""
    return float(x) if x not in ("", None) else math.nan


def value_range(vals, fmt: str = "{:.3g}") -> str:
    """"lo to hi" of the finite values (one value if they print alike; "n/a" if none)."""
    vals = [v for v in vals if math.isfinite(v)]
    if not vals:
        return "n/a"
    lo, hi = fmt.format(min(vals)), fmt.format(max(vals))
    return lo if lo == hi else f"{lo} to {hi}"


def max_rel_dev(a, b, floor: float = 1e-12) -> float:
    """Largest |a / b - 1| where |b| exceeds ``floor`` times its maximum (NaN if nowhere)."""
    import numpy as np

    a, b = np.asarray(a, float), np.asarray(b, float)
    ok = np.abs(b) > floor * np.max(np.abs(b))
    return float(np.max(np.abs(a[ok] / b[ok] - 1))) if ok.any() else math.nan


def run_logged(logger: logging.Logger, func, *args, **kwargs):
    """Call ``func``; log a traceback before re-raising, so the rule's log explains a failure."""
    try:
        return func(*args, **kwargs)
    except Exception:
        logger.exception("failed")
        raise


def workflow_case(case: dict) -> dict:
    """A validated case as a workflow job receives it (common.smk ``solver_case``): plain JSON
    data with sorted keys, without the descriptive ``label`` / ``thesis`` keys. Scripts run
    outside Snakemake use it so that they reproduce the workflow's numbers exactly (sampling
    methods assign random streams in the order of the ``random`` / ``interval`` keys)."""
    import json

    from vbi.config import canonical_json

    return {k: v for k, v in json.loads(canonical_json(case)).items()
            if k not in ("label", "thesis")}


def figure_script_entry(namespace, make_figure, name) -> None:
    """Entry point shared by the figure scripts, whose ``make_figure(spec, input_paths, png,
    pdf)`` all take the same arguments: under Snakemake (the ``snakemake`` object in the
    script's globals) or from the command line (``script.py SPEC.json OUT.png OUT.pdf
    INPUT...``, SPEC as the rule's ``params.spec``, for debugging)."""
    import json

    smk = namespace.get("snakemake")
    if smk is not None:
        logger = setup_logging(smk.log[0] if smk.log else None, name)
        logger.info("spec: %s", json.dumps(dict(smk.params.spec), sort_keys=True))
        run_logged(logger, make_figure, dict(smk.params.spec), list(smk.input),
                   smk.output.png, smk.output.pdf)
        logger.info("wrote %s, %s", smk.output.png, smk.output.pdf)
    elif namespace.get("__name__") == "__main__":
        spec_file, png, pdf, *paths = sys.argv[1:]
        make_figure(json.loads(Path(spec_file).read_text()), paths, png, pdf)


def table_script_entry(namespace, make_table, name) -> None:
    """Entry point shared by the table scripts, whose ``make_table(spec, input_paths,
    csv_path, md_path, vbi_version)`` all take the same arguments: under Snakemake (the
    ``snakemake`` object in the script's globals) or from the command line
    (``script.py SPEC.json OUT.csv OUT.md INPUT...`` for debugging)."""
    import json

    smk = namespace.get("snakemake")
    if smk is not None:
        logger = setup_logging(smk.log[0] if smk.log else None, name)
        logger.info("spec: %s", json.dumps(dict(smk.params.spec), sort_keys=True))
        run_logged(logger, make_table, dict(smk.params.spec), list(smk.input),
                   smk.output.csv, smk.output.md, smk.params.vbi_version)
    elif namespace.get("__name__") == "__main__":
        import vbi

        spec_file, csv_path, md_path, *paths = sys.argv[1:]
        make_table(json.loads(Path(spec_file).read_text()), paths, csv_path, md_path,
                   vbi.__version__)
