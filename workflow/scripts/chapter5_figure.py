"""Figs 5.2-5.8 (bounds of the mean) and 5.9-5.17 (bounds of the std) of the midspan deflection
(rule ``chapter5_figure``): RIPM (first order, the thesis) shaded, our second-order RIPM2 and
the HSM overlaid, and, where the case has a two-axle twin, its RIPM bounds in grey.

``params.spec``: ``{name, number, quantity, case, twin, caption, role, info}``; ``role`` is
``table`` (the case of a thesis table: its HSM has the table size) or ``figure`` (a
figure-only case: a reduced HSM, said so in the caption). Deflections in mm, positive
downward.

Outside Snakemake::

    python workflow/scripts/chapter5_figure.py SPEC.json out.png out.pdf NC...
"""

import textwrap

from wfutil import figure_script_entry, load_results

from vbi.plotting import MM, STYLE, new_figure, save_figure

RIPM = dict(color="tab:blue", lw=1.5, ls="-")
RIPM2 = dict(color="tab:green", lw=1.1, ls=":")
HSM = dict(color="tab:orange", lw=1.1, ls="--")
TWIN = dict(color="0.45", lw=0.9, ls="-.")


def draw(spec, results):
    q = spec["quantity"]
    r = results[spec["case"]]
    fig, ax = new_figure(1, 1, width=6.6, height=4.6)
    t = r["ripm"]["time"].values
    if q == "mean":
        d = r["deterministic"]
        ax.plot(d["time"].values, MM * d["deflection"].values, label="nominal response",
                **dict(STYLE["deterministic"], lw=0.8))
    ax.fill_between(t, MM * r["ripm"][f"{q}_lower"].values, MM * r["ripm"][f"{q}_upper"].values,
                    color=RIPM["color"], alpha=0.15, lw=0)
    hsm = r.get("hsm")
    for b in ("lower", "upper"):
        first = b == "lower"
        ax.plot(t, MM * r["ripm"][f"{q}_{b}"].values,
                label="RIPM (first order, thesis)" if first else None, **RIPM)
        ax.plot(r["ripm2"]["time"].values, MM * r["ripm2"][f"{q}_{b}"].values,
                label="RIPM2 (second order, ours)" if first else None, **RIPM2)
        if hsm is not None:
            ax.plot(hsm["time"].values, MM * hsm[f"{q}_{b}"].values,
                    label=(f"HSM ({int(hsm.attrs.get('samples_hsm_outer', 0))} x "
                           f"{int(hsm.attrs.get('samples_hsm_inner', 0))})") if first else None,
                    **HSM)
        if spec.get("twin") and spec["twin"] in results:
            tw = results[spec["twin"]]["ripm"]
            ax.plot(tw["time"].values, MM * tw[f"{q}_{b}"].values,
                    label="RIPM, two-axle contact" if first else None, **TWIN)
    ax.set_xlim(0.0, max(float(t[-1]), float(results[spec["twin"]]["ripm"]["time"].values[-1])
                         if spec.get("twin") and spec["twin"] in results else float(t[-1])))
    ax.set_xlabel("time t since the front axle entered the bridge (s)")
    if q == "mean":
        ax.set_ylabel("mean midspan deflection (mm, positive downward)")
    else:
        ax.set_ylabel("std of the midspan deflection (mm)")
        ax.set_ylim(bottom=0)
    ax.legend(loc="best" if q == "std" else "upper left", fontsize=7)
    return fig, hsm


def caption_note(spec, hsm) -> str:
    info = spec["info"][spec["case"]]
    size = ("no HSM" if hsm is None else
            f"HSM {int(hsm.attrs.get('samples_hsm_outer', 0))} outer (interval vertices "
            f"first) x {int(hsm.attrs.get('samples_hsm_inner', 0))} inner samples")
    if hsm is not None and spec["role"] == "figure":
        size += " (reduced: figure-only case; the table cases use a larger inner sample)"
    elif hsm is not None:
        size += " (the case of a thesis table, its size)"
    return (f"Case {spec['case']} ({info['label']}): single-point load (the thesis's reading), "
            f"{info['n_elements']}-element FE beam ({info['n_modes']} modes), coupled Newmark, "
            f"dt = {info['dt']:g} s; {size}.")


def make_figure(spec: dict, input_paths, png, pdf) -> None:
    results = load_results(input_paths)
    fig, hsm = draw(spec, results)
    title = f"Fig {spec['number']}: {spec['caption']}"
    fig.suptitle("\n".join(textwrap.wrap(title, 95)), fontsize=8.5)
    fig.supxlabel("\n".join(textwrap.wrap(caption_note(spec, hsm), 125)), fontsize=6.5,
                  x=0.01, ha="left", color="0.25")
    save_figure(fig, png, pdf, title=title)


figure_script_entry(globals(), make_figure, "chapter5_figure")
