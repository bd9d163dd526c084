"""Tables of results beside the thesis's numbers: thesis data access, comparisons, writers.

The thesis's tables are transcribed, exactly as printed, in the package data
``vbi/data/thesis/table_X_Y.csv`` (long format, see its README.md); they are read here through
:mod:`importlib.resources`, so an installed ``vbi`` never needs the thesis sources.

Writers are atomic (temporary file in the target directory, then :func:`os.replace`), so an
interrupted job never leaves a half-written table.
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from importlib import resources
from pathlib import Path

from vbi._atomic import atomic_path

__all__ = ["thesis_rows", "thesis_values", "thesis_bounds", "thesis_compute_times", "pct_diff",
           "fmt_sig", "atomic_write_text", "write_csv", "markdown_table", "nearest_index"]

#: thesis compute-time units as printed -> seconds
_UNIT_SECONDS = {"seconds": 1.0, "hours": 3600.0}


def _thesis_dir():
    try:
        return resources.files("vbi.data.thesis")
    except (ModuleNotFoundError, TypeError):  # pragma: no cover - older importlib
        return resources.files("vbi").joinpath("data", "thesis")


def thesis_rows(table: str) -> list[dict[str, str]]:
    """All rows of the transcribed thesis table ``table`` (e.g. ``"2.4"``), as printed."""
    name = "table_" + table.replace(".", "_") + ".csv"
    text = _thesis_dir().joinpath(name).read_text(encoding="utf-8")
    return list(csv.DictReader(io.StringIO(text)))


def thesis_values(table: str, quantity: str = "std") -> dict[str, dict[float, float]]:
    """``{method: {time_s: value}}`` for one quantity of a thesis table (printed values).

    For ``quantity="difference_percent"`` the method key is ``""`` (the printed difference
    row compares the table's two methods).
    """
    out: dict[str, dict[float, float]] = {}
    for r in thesis_rows(table):
        if r["quantity"] != quantity or not r["time_s"]:
            continue
        out.setdefault(r["method"], {})[float(r["time_s"])] = float(r["value"])
    return out


#: method headers of the Chapter 3 tables as printed -> one name ("PSO" is LHNPSO, Sec 3.6.2)
_CH3_METHODS = {"PSO": "LHNPSO", "LHNPSO": "LHNPSO", "IAM": "IAM", "MCSM": "MCSM"}


def thesis_bounds(table: str) -> dict[float, dict[str, dict[str, float]]]:
    """Bounds of a Chapter 3 interval table (3.3-3.10) by ICR row, ordered by value.

    Returns ``{icr: {method: {"lower": v, "upper": v}, "difference": {"lower": %, "upper": %},
    "swapped": bool}}`` with ``method`` one of ``IAM``, ``LHNPSO`` (printed "PSO" or
    "LHNPSO"), ``MCSM``. Each method's pair is ordered ``lower <= upper``; ``swapped`` is True
    where the printed block headers say the opposite (Tables 3.4-3.6, README item 7), and the
    printed differences follow their values.
    """
    printed: dict[float, dict] = {}
    for r in thesis_rows(table):
        icr = float(r["param_value"])
        row = printed.setdefault(icr, {})
        if r["quantity"] in ("lower_bound", "upper_bound"):
            m = _CH3_METHODS[r["method"]]
            row.setdefault(m, {})[r["bound"]] = float(r["value"])
        elif r["quantity"] == "difference_percent":
            row.setdefault("difference", {})[r["bound"]] = float(r["value"])
    out = {}
    for icr, row in printed.items():
        methods = [m for m in row if m != "difference"]
        swapped = all(row[m]["lower"] > row[m]["upper"] for m in methods)
        flip = {"lower": "upper", "upper": "lower"} if swapped else {"lower": "lower",
                                                                     "upper": "upper"}
        entry: dict = {"swapped": swapped}
        for m in methods:
            entry[m] = {flip[b]: v for b, v in row[m].items()}
        entry["difference"] = {flip[b]: v for b, v in row.get("difference", {}).items()}
        out[icr] = entry
    return out


def thesis_compute_times(table: str) -> dict[str, tuple[float, str, float]]:
    """``{method: (value as printed, printed unit, value in seconds)}`` of a thesis table.

    The unit is read from the row note (``printed '6.25s' (seconds)``).
    """
    out = {}
    for r in thesis_rows(table):
        if r["quantity"] != "compute_time":
            continue
        note = r["notes"]
        unit = next((u for u in _UNIT_SECONDS if f"({u})" in note), "seconds")
        value = float(r["value"])
        out[r["method"]] = (value, unit, value * _UNIT_SECONDS[unit])
    return out


def pct_diff(ours: float, ref: float) -> float:
    """``100 (ours - ref) / |ref|`` (NaN when ``ref`` is 0 or not finite)."""
    if ref is None or not math.isfinite(ref) or ref == 0 or ours is None:
        return math.nan
    return 100.0 * (ours - ref) / abs(ref)


def fmt_sig(x: float | None, digits: int = 3) -> str:
    """``1.23e-04`` style (the thesis's tables), ``-`` for missing / NaN."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return f"{x:.{digits - 1}e}"


def nearest_index(times: Sequence[float], t: float, tol: float) -> int:
    """Index of the time point nearest ``t``; ``ValueError`` if it is farther than ``tol``."""
    best = min(range(len(times)), key=lambda i: abs(times[i] - t))
    if abs(times[best] - t) > tol:
        raise ValueError(f"time {t} s is not on the time grid (nearest {times[best]} s)")
    return best


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` to ``path`` through a temporary file and :func:`os.replace`."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8", newline="")
    return Path(path)


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return "" if not math.isfinite(v) else repr(v)
    return str(v)


def write_csv(path: str | os.PathLike, columns: Sequence[str],
              rows: Iterable[Mapping[str, object]]) -> Path:
    """Atomic CSV with a header row; floats at full precision, NaN/None as empty cells."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([_cell(r.get(c)) for c in columns])
    return atomic_write_text(path, buf.getvalue())


def markdown_table(header: Sequence[str], rows: Iterable[Sequence[object]],
                   align: str | None = None) -> str:
    """A GitHub-flavoured Markdown table; ``align`` is one char per column (``l``/``r``)."""
    header = [str(h) for h in header]
    align = align or "l" + "r" * (len(header) - 1)
    sep = ["---:" if a == "r" else ":---" for a in align]
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join(sep) + " |"]
    for r in rows:
        lines.append("| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |")
    return "\n".join(lines) + "\n"
