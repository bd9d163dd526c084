"""Matplotlib helpers for the thesis figures: one style, reproducible files.

Figures are built with the object-oriented API (:class:`matplotlib.figure.Figure` on the Agg
canvas, no pyplot state), saved as PNG and PDF without software or time stamps
(``metadata={"Software": None}`` for PNG, ``CreationDate``/``Producer``/``Creator`` removed
for PDF), so an unchanged rerun writes byte-identical files. Writes are atomic.

Conventions (docs/design.md): deflections are positive downward, plotted in millimetres; every axis
carries its unit; legends name the method and the Monte Carlo sample count.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from vbi._atomic import atomic_path

__all__ = ["new_figure", "save_figure", "plot_method_lines", "STYLE", "MM"]

MM = 1e3  #: metres -> millimetres

#: colour / line style per method, shared by every figure
STYLE = {
    "deterministic": dict(color="black", lw=1.4, ls="-"),
    "coupled": dict(color="tab:red", lw=1.1, ls="--"),
    "rvfmm": dict(color="tab:blue", lw=1.6, ls="-"),
    "rvfmm2": dict(color="tab:green", lw=1.2, ls=":"),
    "mcsm": dict(color="tab:orange", lw=1.1, ls="--"),
}

_RC = {
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.fontsize": 8,
    "legend.framealpha": 0.9,
    "svg.hashsalt": "vbi",
    "pdf.compression": 6,
}


def new_figure(nrows: int = 1, ncols: int = 1, *, width: float = 6.4, height: float = 4.0,
               sharex: bool = False):
    """``(fig, axes)`` on an Agg canvas with the vbi style; ``axes`` squeezed like pyplot."""
    import matplotlib as mpl

    with mpl.rc_context(_RC):
        fig = Figure(figsize=(width, height), layout="constrained")
        FigureCanvasAgg(fig)
        axes = fig.subplots(nrows, ncols, squeeze=True, sharex=sharex)
        for ax in np.atleast_1d(axes).ravel():
            ax.grid(True, alpha=0.3)
    return fig, axes


def _atomic_savefig(fig: Figure, path: Path, fmt: str, metadata: dict) -> None:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=fmt, dpi=150, metadata=metadata)


def save_figure(fig: Figure, png: str | os.PathLike, pdf: str | os.PathLike | None = None,
                title: str | None = None) -> None:
    """Save ``fig`` as PNG (and PDF) with deterministic metadata, atomically."""
    import matplotlib as mpl

    with mpl.rc_context(_RC):
        meta_png = {"Software": None}
        if title:
            meta_png["Title"] = title
        _atomic_savefig(fig, Path(png), "png", meta_png)
        if pdf is not None:
            # the layout the PNG's draw computed, kept for the PDF (constrained layout would
            # measure every text again: about a third of the time of a figure)
            fig.set_layout_engine("none")
            meta_pdf = {"CreationDate": None, "ModDate": None, "Producer": None,
                        "Creator": None}
            if title:
                meta_pdf["Title"] = title
            _atomic_savefig(fig, Path(pdf), "pdf", meta_pdf)


def plot_method_lines(ax, time, curves: dict, *, scale: float = MM, band=None,
                      band_label: str | None = None):
    """Plot ``{label: (method key, values)}`` with the method styles; ``band`` =
    ``(lower, upper)`` is shaded in the MCSM colour (e.g. +-2 standard errors)."""
    if band is not None:
        lo, hi = band
        ax.fill_between(time, scale * np.asarray(lo), scale * np.asarray(hi),
                        color=STYLE["mcsm"]["color"], alpha=0.25, lw=0, label=band_label)
    for label, (key, y) in curves.items():
        ax.plot(time, scale * np.asarray(y), label=label, **STYLE[key])
