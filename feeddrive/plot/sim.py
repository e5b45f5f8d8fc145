"""Plots of a :class:`feeddrive.drive.simresult.SimulationResult` (time histories)."""

from __future__ import annotations

from typing import Any

from feeddrive.drive.simresult import SIGNALS
from feeddrive.errors import InputError

__all__ = ["plot_signal", "plot_overview"]

_WITH_REFERENCE = {"position": "reference", "velocity": "reference_velocity"}
OVERVIEW = ("position", "velocity", "acceleration", "following_error", "current", "command")


def plot_signal(result: Any, name: str, *, axis: str | int | None = None, set_index: int = 0,
                reference: bool = True, ax: Any = None) -> Any:
    """Plot one signal of one set and axis against time.

    Parameters
    ----------
    result : SimulationResult
    name : str
        A key of :data:`feeddrive.drive.simresult.SIGNALS` (``"position"``,
        ``"following_error"``, ``"current"``, ...).
    axis : str or int, optional
        Axis name or index (default: the first).
    set_index : int
        Parameter set.
    reference : bool
        Also draw the reference for position and velocity.
    ax : matplotlib Axes, optional
        Draw into this; a new figure when None.

    Returns
    -------
    matplotlib.axes.Axes
    """
    import matplotlib.pyplot as plt

    if name not in SIGNALS:
        raise InputError(f"signal: expected one of {', '.join(SIGNALS)}, got {name!r}")
    if ax is None:
        _, ax = plt.subplots(figsize=(7, 3.2))
    t = result.t_s
    _, unit, label = SIGNALS[name]
    ref_name = _WITH_REFERENCE.get(name)
    if reference and ref_name is not None:
        ax.plot(t, result.signal(ref_name, axis=axis, set_index=set_index), color="black",
                lw=1.0, label="reference")
    ax.plot(t, result.signal(name, axis=axis, set_index=set_index), lw=1.0,
            label=f"axis {result.axes[result.axis_index(axis)]}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"{label} [{unit}]")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7)
    return ax


def plot_overview(result: Any, *, axis: str | int | None = None, set_index: int = 0,
                  fig: Any = None) -> Any:
    """Six stacked panels (position, velocity, acceleration, error, current, command).

    Returns
    -------
    ndarray of matplotlib.axes.Axes
    """
    import matplotlib.pyplot as plt

    if fig is None:
        fig = plt.figure(figsize=(7, 11))
    axes = fig.subplots(len(OVERVIEW), 1, sharex=True)
    for ax, name in zip(axes, OVERVIEW, strict=True):
        plot_signal(result, name, axis=axis, set_index=set_index, ax=ax)
        if ax is not axes[-1]:
            ax.set_xlabel("")
    return axes
