"""Plots of a simulated part program (matplotlib; imported only when plotting).

``plot_x(result, *, ax=None) -> Axes``: a fresh figure when ``ax`` is None; the CLI saves
and closes the figures.

Cost: linear in samples + elements. A figure cannot show millions of points, so the
deviation map draws at most ``max_points`` (default :data:`MAX_POINTS`) samples: the
samples in time order cut into that many runs, of each run the one of largest
|contour error| (the peaks stay). Programmed paths are drawn from the elements, one
line per kind of move.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.cnc.arc import Arc

__all__ = ["MAX_POINTS", "decimate_peaks", "deviation_map_points", "plot_deviation_map",
           "plot_program_path"]

#: samples drawn at most in a deviation map
MAX_POINTS = 40_000


def _axes(ax: Any) -> Any:
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(8, 6))
    return ax


def _left_normals(sim: Any, sel: NDArray[np.intp]) -> NDArray[np.float64]:
    """Left normal of the nearest element's direction of travel at each selected sample.

    Vectorised over the samples through per-element tables (linear in samples + elements).
    """
    moves = sim.plan.moves
    n = len(moves)
    is_arc = np.zeros(n, dtype=bool)
    centre = np.zeros((n, 2))
    sign = np.ones(n)
    left = np.zeros((n, 2))
    for k, mv in enumerate(moves):
        seg = mv.move.segment
        if isinstance(seg, Arc):
            is_arc[k], centre[k], sign[k] = True, seg.centre_mm, seg.sign
        else:
            u = seg.direction_vector
            left[k] = (-u[1], u[0])
    el = sim.contour_element[sel]
    out = left[el]
    arc = is_arc[el]
    if arc.any():
        i = np.flatnonzero(arc)
        e = el[i]
        a = np.arctan2(sim.y_mm[sel][i] - centre[e, 1], sim.x_mm[sel][i] - centre[e, 0])
        # tangent sign*(-sin, cos); left of it: sign*(-cos, -sin)
        out[i] = sign[e][:, None] * np.column_stack([-np.cos(a), -np.sin(a)])
    return out


def decimate_peaks(values: NDArray[np.float64], max_points: int | None) -> NDArray[np.intp]:
    """Indices of at most ``max_points`` values: of each of that many consecutive runs, the
    one of largest magnitude (all indices when there are no more than ``max_points``)."""
    n = values.shape[0]
    if max_points is None or n <= max_points:
        return np.arange(n)
    if max_points < 1:
        raise ValueError(f"max_points: expected an integer >= 1, got {max_points!r}")
    b = -(-n // int(max_points))
    mag = np.full(-(-n // b) * b, -1.0)
    mag[:n] = np.abs(values)
    idx = np.argmax(mag.reshape(-1, b), axis=1) + np.arange(0, mag.size, b)
    return idx[idx < n]


def deviation_map_points(sim: Any, magnification: float, *,
                         max_points: int | None = None) -> NDArray[np.float64]:
    """Cut samples drawn at their nearest programmed point + magnification x error.

    Parameters
    ----------
    sim : feeddrive.studies.program.ProgramSimulation
    magnification : float
    max_points : int, optional
        At most this many samples (:func:`decimate_peaks`); default: all.

    Returns
    -------
    (N, 2) mm
        For the cutting samples (``sim.cutting``) in time order: ``p + (M - 1) e n``
        with ``p`` the simulated point, ``e`` the signed contour error [mm] and ``n`` the
        left normal of the nearest element (so ``p - e n`` is the foot point).
    """
    sel = _map_samples(sim, max_points)
    n = _left_normals(sim, sel)
    e_mm = sim.contour_error_um[sel] / 1000.0
    pts = np.column_stack([sim.x_mm[sel], sim.y_mm[sel]])
    return pts + (magnification - 1.0) * e_mm[:, None] * n


def _map_samples(sim: Any, max_points: int | None) -> NDArray[np.intp]:
    sel = np.flatnonzero(sim.cutting)
    return sel[decimate_peaks(sim.contour_error_um[sel], max_points)]


def _polyline(moves: Any) -> NDArray[np.float64]:
    """The elements as one (P, 2) polyline, NaN rows where consecutive ones do not join."""
    parts: list[NDArray[np.float64]] = []
    end = None
    for seg in moves:
        s = np.linspace(0.0, seg.length_mm, max(2, int(seg.length_mm * 2) + 2)) \
            if isinstance(seg, Arc) else np.array([0.0, seg.length_mm])
        p = seg.point_at(s)
        joined = end is not None and bool(np.all(np.abs(p[0] - end) <= 1e-9))
        if end is not None and not joined:
            parts.append(np.full((1, 2), np.nan))
        parts.append(p[1:] if joined else p)
        end = p[-1]
    return np.concatenate(parts) if parts else np.empty((0, 2))


def plot_deviation_map(sim: Any, *, magnification: float | None = None,
                       max_points: int | None = MAX_POINTS, ax: Any = None) -> Any:
    """The cut path coloured by contour error, with the error magnified.

    Parameters
    ----------
    sim : feeddrive.studies.program.ProgramSimulation
    magnification : float, optional
        Default: the largest error drawn as about 3 % of the part's extent (rounded down
        to 1, 2 or 5 times a power of ten).
    max_points : int, optional
        Samples drawn at most (module docstring; None: every cut sample).
    ax : matplotlib Axes, optional

    Returns
    -------
    Axes
        Grey: programmed cut path; coloured points: the simulated tool path at
        ``magnification`` times its contour error (colour: the error in µm, + left of the
        direction of travel). Rapid moves are not drawn. Equal aspect.
    """
    ax = _axes(ax)
    cut = sim.cutting
    r = sim.reference
    e = sim.contour_error_um[cut]
    peak = float(np.max(np.abs(e))) if e.size else 0.0
    xs, ys = r.x_mm[cut], r.y_mm[cut]
    extent = float(max(np.ptp(xs), np.ptp(ys))) if xs.size else 1.0
    if magnification is None:
        if peak > 0:
            raw = 0.03 * extent / (peak / 1000.0)
            decade = 10.0 ** np.floor(np.log10(raw)) if raw >= 1 else 1.0
            magnification = float(max(m * decade for m in (1, 2, 5) if m * decade <= raw)
                                  if raw >= 1 else 1.0)
        else:
            magnification = 1.0
    line = _polyline([pm.move.segment for pm in sim.plan.moves if pm.move.cutting])
    ax.plot(line[:, 0], line[:, 1], color="0.6", lw=0.7, label="programmed (cut)")
    sel = _map_samples(sim, max_points)
    pts = deviation_map_points(sim, magnification, max_points=max_points)
    lim = peak or 1.0
    sc = ax.scatter(pts[:, 0], pts[:, 1], c=sim.contour_error_um[sel], s=1.5,
                    cmap="coolwarm", vmin=-lim, vmax=lim,
                    label=f"simulated, deviation x{magnification:g}")
    ax.figure.colorbar(sc, ax=ax, label="contour error [µm] (+ left of travel)")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"deviation map, contour error magnified x{magnification:g} "
                 f"(max |e| = {peak:.3g} µm)")
    ax.legend(loc="upper right", fontsize="small", markerscale=6)
    return ax


def plot_program_path(program: Any, *, ax: Any = None) -> Any:
    """The programmed path: cutting moves solid, other feed moves dashed, rapids dotted.

    Parameters
    ----------
    program : feeddrive.cnc.gcode.Program
    ax : matplotlib Axes, optional

    Returns
    -------
    Axes
    """
    ax = _axes(ax)
    styles = {"cut": dict(color="tab:blue", lw=1.0, ls="-"),
              "feed": dict(color="tab:green", lw=0.8, ls="--"),
              "rapid": dict(color="0.5", lw=0.6, ls=":")}
    kinds: dict[str, list[Any]] = {}       # in the order of first appearance
    for m in program.moves:
        kinds.setdefault("rapid" if m.rapid else ("cut" if m.beam_on else "feed"),
                         []).append(m.segment)
    for kind, segs in kinds.items():
        p = _polyline(segs)
        ax.plot(p[:, 0], p[:, 1], **styles[kind], label=kind)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"{program.source}: programmed path")
    ax.legend(loc="upper right", fontsize="small")
    return ax


def plot_feed_profiles(references: dict[str, Any], *, t_range_s: tuple[float, float] | None = None,
                       ax: Any = None) -> Any:
    """Path speed [mm/min] against time of sampled feed plans, one line each: how corner
    rules shape the feed (``references``: label -> :class:`feeddrive.cnc.reference.
    ReferencePath`); ``t_range_s`` zooms on a stretch."""
    ax = _axes(ax)
    for label, ref in references.items():
        t = np.asarray(ref.t_s)
        sel = slice(None) if t_range_s is None else (t >= t_range_s[0]) & (t <= t_range_s[1])
        ax.plot(t[sel], np.asarray(ref.speed_mm_s)[sel] * 60.0, lw=1.0, label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("path speed [mm/min]")
    ax.set_title("Feed profile by corner rule")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return ax.figure
