"""Fig 4.2 (bounds of the mean) or Fig 4.3 (bounds of the std) of the midspan deflection,
panels (a)-(h) as the thesis's captions, RIMM with HSM overlaid (rule ``chapter4_figure``).

One multi-panel figure per thesis figure (``fig_4_2``, ``fig_4_3``), 4 x 2 panels.
``params.spec``: ``{name, quantity, panels: [case ids], title, info: {case: {label, ...}}}``.
Deflections in mm, positive downward.

Outside Snakemake::

    python workflow/scripts/chapter4_figure.py SPEC.json out.png out.pdf NC...
"""


import numpy as np
from wfutil import figure_script_entry, load_results

from vbi.plotting import MM, STYLE, new_figure, save_figure

RIMM = dict(color="tab:blue", lw=1.5, ls="-")
HSM = dict(color="tab:orange", lw=1.1, ls="--")


def draw(spec, results):
    q = spec["quantity"]
    panels = spec["panels"]
    fig, axes = new_figure(4, 2, width=8.6, height=10.5, sharex=False)
    axes = np.atleast_1d(axes).ravel()
    for i, case in enumerate(panels):
        ax = axes[i]
        r = results[case]
        t = r["rimm"]["time"].values
        if q == "mean" and "deterministic" in r:
            d = r["deterministic"]
            ax.plot(d["time"].values, MM * d["deflection"].values, label="nominal response",
                    **dict(STYLE["deterministic"], lw=0.8))
        ax.fill_between(t, MM * r["rimm"][f"{q}_lower"].values, MM * r["rimm"][f"{q}_upper"].values,
                        color=RIMM["color"], alpha=0.15, lw=0)
        for b in ("lower", "upper"):
            ax.plot(t, MM * r["rimm"][f"{q}_{b}"].values,
                    label="RIMM (first order)" if b == "lower" else None, **RIMM)
            ax.plot(r["hsm"]["time"].values, MM * r["hsm"][f"{q}_{b}"].values,
                    label=(f"HSM ({int(r['hsm'].attrs.get('samples_hsm_outer', 0))} x "
                           f"{int(r['hsm'].attrs.get('samples_hsm_inner', 0))})")
                    if b == "lower" else None, **HSM)
        ax.set_title(f"({'abcdefgh'[i]}) {spec['info'][case]['label']}", fontsize=8, loc="left")
        ax.set_xlim(t[0], t[-1])
        ax.set_ylabel(("mean" if q == "mean" else "std") + " (mm" + (", + down)" if q == "mean"
                                                                    else ")"))
        if q == "std":
            ax.set_ylim(bottom=0)
            if float(np.max(r["rimm"]["std_upper"].values)) == 0.0:
                ax.text(0.5, 0.5, "std = 0: no random parameter (a pure interval problem)",
                        transform=ax.transAxes, ha="center", va="center", fontsize=8)
        if i >= len(panels) - 2:
            ax.set_xlabel("time t since the vehicle entered the bridge (s)")
    for ax in axes[len(panels):]:
        ax.set_visible(False)
    handles, labels = axes[0].get_legend_handles_labels()
    if q == "std":  # panel (a) of Fig 4.3 has zero std: take the legend from (e)
        handles, labels = axes[min(4, len(panels) - 1)].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=3, frameon=False)
    return fig


def make_figure(spec: dict, input_paths, png, pdf) -> None:
    results = load_results(input_paths)
    fig = draw(spec, results)
    fig.suptitle(spec["title"], fontsize=9)
    save_figure(fig, png, pdf, title=spec["title"])


figure_script_entry(globals(), make_figure, "chapter4_figure")
