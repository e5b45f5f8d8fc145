"""Plots of :func:`feeddrive.tune.search.tune`: the objective maps of the grid stage."""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["MAPS", "plot_tune_map"]

MAPS = ("kp", "kd_kff")


def plot_tune_map(result: Any, *, which: str = "kp", ax: Any = None) -> Any:
    """Filled contours of the objective [µm] over a grid map, in panel units of X.

    ``which="kp"``: Kp of X against Kp of Y (at the current Kd, Kff); ``"kd_kff"``: Kd
    against Kff (both axes, at the best Kp pair of the first map). Infeasible grid points
    are marked with grey crosses, the recommendation with a star, the current settings
    with a circle (when inside the map).

    Returns
    -------
    matplotlib.axes.Axes
    """
    from feeddrive.errors import InputError

    if which not in MAPS:
        raise InputError(f"which: expected one of {', '.join(MAPS)}, got {which!r}")
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots()
    m = {mp.name: mp for mp in result.maps}[which]
    conv = result.panel_factors

    def px(s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if which == "kp":
            return s[..., 0] * conv["kp_per_kv"]["x"], s[..., 1] * conv["kp_per_kv"]["y"]
        kp = s[..., 0] * conv["kp_per_kv"]["x"]
        return s[..., 2] * kp * conv["kd_per_td_kp"], s[..., 4] * conv["kff_per_ff"]["x"]

    grid = m.settings.reshape(m.u.size, m.v.size, 6)
    gu, gv = px(grid)
    z = np.where(np.isfinite(m.objective_um), m.objective_um, np.nan)
    if m.u.size > 1 and m.v.size > 1:
        cs = ax.contourf(gu, gv, z, levels=12, cmap="viridis")
        ax.figure.colorbar(cs, ax=ax, label="objective [µm]")
    else:
        ax.scatter(gu.ravel(), gv.ravel(), c=z.ravel(), cmap="viridis")
    bad = ~m.feasible
    ax.plot(gu[bad], gv[bad], "x", color="0.5", label="infeasible")
    ru, rv = px(result.recommended_settings)
    ax.plot([ru], [rv], "*", color="red", markersize=14, label="recommended")
    cu, cv = px(result.current_settings)
    ax.plot([cu], [cv], "o", mfc="none", color="white", markersize=10, label="current")
    if which == "kp":
        ax.set_xlabel("Kp X [bit/mm]")
        ax.set_ylabel("Kp Y [bit/mm]")
        ax.set_title("objective over Kp X / Kp Y")
    else:
        ax.set_xlabel("Kd (X)")
        ax.set_ylabel("Kff (X) [bit/V]")
        ax.set_title("objective over Kd / Kff")
    ax.legend(loc="best", fontsize="small")
    return ax
