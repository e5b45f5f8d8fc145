"""Plots of a :class:`feeddrive.validate.report.ValidationReport`.

Each ``plot_x(report, *, ax=None) -> Axes`` draws into ``ax`` (a new figure when None)
and never saves or shows; the CLI saves them into the report folder.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from feeddrive.errors import InputError

__all__ = ["plot_verdicts", "plot_constants", "plot_table_5_5"]

_COLOURS = {"agrees": "tab:green", "differs": "tab:red"}


def _axes(ax: Any, figsize: tuple[float, float]) -> Any:
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=figsize)
    return ax


def plot_verdicts(report: Any, *, ax: Any = None) -> Any:
    """Stacked horizontal bars: rows that agree / differ, per kind."""
    ax = _axes(ax, (6, 2.5))
    counts = report.counts()
    kinds = list(counts)
    left = np.zeros(len(kinds))
    for v in ("agrees", "differs"):
        n = np.array([counts[k][v] for k in kinds], dtype=float)
        ax.barh(kinds, n, left=left, color=_COLOURS[v], label=v)
        left += n
    ax.set_xlabel("rows")
    ax.set_title(f"{report.machine}: the thesis reproduced")
    ax.legend(fontsize=8, loc="lower right")
    return ax


def plot_constants(report: Any, *, ax: Any = None) -> Any:
    """Relative difference ours/thesis - 1 of every constant [ppm], coloured by verdict.

    The printed digits bound what can agree: a value printed with 4 significant
    digits can differ by up to ~1e-4 relative (100 ppm) and still agree.
    """
    rows = [r for r in report.rows if r.kind == "constant"]
    if not rows:
        raise InputError("report: no constant rows to plot")
    ax = _axes(ax, (7, 0.25 * len(rows) + 1.5))
    rel = [(float(r.ours) / float(r.thesis) - 1.0) * 1e6 for r in rows]
    ax.barh([r.id for r in rows], rel, color=[_COLOURS[r.verdict] for r in rows])
    ax.axvline(0.0, color="black", lw=0.5)
    ax.invert_yaxis()
    ax.set_xscale("symlog", linthresh=1.0)
    ax.set_xlabel("ours / thesis - 1 [ppm]")
    ax.set_title("constants of chapters 3-4 (agree to the printed digits)")
    ax.grid(True, axis="x", lw=0.3)
    return ax


def plot_table_5_5(report: Any, *, ax: Any = None) -> Any:
    """Table 5.5 excerpt: radial deviation about (0, 0) against the polar angle.

    Points: the measured outlines 1-3 (µm, ``|p| - 22 mm``); lines: our circle study
    with each outline's Kpx, Kpy over the same angles (settled samples).
    """
    if not report.circles:
        raise InputError("report: no table 5.5 fits to plot")
    ax = _axes(ax, (7, 4))
    for i, name in enumerate(("1", "2", "3")):
        fit = report.circles.get(name)
        if fit is None:
            continue
        p = np.asarray(fit["points_mm"], dtype=float)
        th = np.degrees(np.arctan2(p[:, 1], p[:, 0]))
        colour = f"C{i}"
        ax.plot(th, fit["radial_deviation_about_origin_um"], "o", color=colour,
                label=f"outline {name} measured (Kpy = {fit['kp_y']})")
        st = report.studies.get(f"circle_t55_{name}")
        if st is not None:
            ts = np.degrees(np.arctan2(st.position_mm[:, 1], st.position_mm[:, 0]))
            sel = st.settled & (ts >= th.min() - 2.0) & (ts <= th.max() + 2.0)
            order = np.argsort(ts[sel])
            ax.plot(ts[sel][order], st.radial_error_um[sel][order], "-", color=colour,
                    label=f"outline {name} simulated")
    ax.axhline(0.0, color="black", lw=0.5)
    ax.set_xlabel("polar angle about (0, 0) [deg]")
    ax.set_ylabel("radial deviation from R = 22 mm [µm]")
    ax.set_title("table 5.5 excerpt beside the circle study")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7)
    return ax
