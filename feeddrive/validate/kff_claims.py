"""The thesis's Kff claims (sec. 4.7) judged on what Kff changes (see :mod:`.evaluators`).

"Kff = 0.1 and 0.08 reduce the Y deviation, 0.08 best". The exact-stop corner's Y contour
deviation is 0 in an ideal loop whatever Kff is (Y starts from rest on its own line), so
the claims are judged on the two measures that feed-forward does change (Kd = 10 in all
three sets, the outer corner at F = 15000 mm/min, Kp = 20480):

``corner-kff``
    the largest Y following error of the exact stop (ideal loop, Kff read as a fraction of
    the ideal feed-forward: 216.8 µm at Kff 0, 195.4 µm at 0.1; the independent review of
    issue 15);
``corner-kff-contour``
    the corner's contour error in continuous mode (G64: the velocity turns at the corner).

Each agrees if Kff = 0.08 is the lowest of Kff 0, 0.1, 0.08 by 1 %.
"""

from __future__ import annotations

from typing import Any

__all__ = ["corner_kff", "corner_kff_contour"]

_SETS = ((0.0, "kd10_kff0"), (0.1, "kd10_kff0.1"), (0.08, "kd10_kff0.08"))


def _judge(values: dict[float, float], what: str, pct: float) -> tuple[Any, bool, str]:
    best = min(values, key=values.get)
    unique = all(values[best] < 0.99 * v for k, v in values.items() if k != best)
    ours: Any = best if unique else "none (equal within 1 %)"
    text = ", ".join(f"Kff {k:g}: {v:.4g} µm" for k, v in values.items())
    return ours, unique and best == 0.08, (
        f"{what} with Kd = 10: {text}; agrees if Kff 0.08 is lowest by 1 %; Kff = 0.08 is "
        f"{pct:.2g} % of the ideal feed-forward")


def _pct(s: dict, name: str) -> float:
    """Kff = 0.08 in % of the ideal feed-forward, under the studies' reading of Kff."""
    if s.get("readings", {}).get("kff") == "fraction":
        return 8.0
    return s[name].summary["controller"]["ff_percent_per_kff"]["x"] * 0.08


def corner_kff(s: dict, m: Any, name: str = "corner_outer") -> tuple[Any, str, bool, str]:
    """``corner-kff``: the Y following error of the exact stop."""
    sw = {r["label"]: r for r in s[name].summary["sweep"]["exact_stop"]}
    y = {k: float(sw[lab]["following_error_um"]["y_max"]) for k, lab in _SETS}
    ours, ok, reason = _judge(y, "largest Y following error, exact stop,", _pct(s, name))
    return ours, "1", ok, reason


def corner_kff_contour(s: dict, m: Any, name: str = "corner_outer"
                       ) -> tuple[Any, str, bool, str]:
    """``corner-kff-contour``: the corner's contour error in continuous mode."""
    sweep = s[name].summary["sweep"]
    if "continuous" not in sweep:
        return None, "1", False, "not reproducible: the continuous corner was not simulated"
    sw = {r["label"]: r for r in sweep["continuous"]}
    c = {k: float(sw[lab]["corner_deviation_um"]) for k, lab in _SETS}
    ours, ok, reason = _judge(c, "max |contour error| at the corner, continuous mode,",
                              _pct(s, name))
    return ours, "1", ok, reason
