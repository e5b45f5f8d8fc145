"""The corner study beside the thesis (sec. 4.7, figs. 4.34-4.39; docs/thesis.md): the
figures the text reports, where the settings match, with our value and a verdict."""

from __future__ import annotations

from typing import Any

from feeddrive.studies.corner_settings import THESIS_FEED, THESIS_KP, CornerSettings

__all__ = ["thesis_comparison"]


# ------------------------------------------------------------------ thesis
def _entry(quantity: str, ours: Any, thesis: str, agree: bool | None, note: str) -> dict:
    return {"quantity": quantity, "ours": ours, "thesis": thesis, "agree": agree, "note": note}


def thesis_comparison(doc: dict[str, Any], st: CornerSettings) -> list[dict[str, Any]]:
    """The text's statements (sec. 4.7) beside our numbers, for Kp = 20480, F = 15000.

    The thesis's case is the exact-stop reference ("Y starts after X finishes"); the
    comparisons use that mode (empty when it was not simulated or the settings differ).
    """
    if "exact_stop" not in doc["runs"]:
        return []
    kpx, kpy = doc["controller"]["kp"]["x"], doc["controller"]["kp"]["y"]
    if not (abs(kpx - THESIS_KP) < 0.5 and abs(kpy - THESIS_KP) < 0.5
            and st.feed_mm_min == THESIS_FEED):
        return []
    sw = {r["label"]: r for r in doc["sweep"]["exact_stop"]}
    base, kd10, ff1, ff08 = (sw["kd0_kff0"], sw["kd10_kff0"], sw["kd10_kff0.1"],
                             sw["kd10_kff0.08"])
    y0, y1, y08 = (r["axis_deviation_um"]["y"]["max_abs"] for r in (kd10, ff1, ff08))
    has_y = y0 > 1e-6
    ff08_pct = 0.08 * doc["controller"]["ff_percent_per_kff"]["x"]
    outer = st.corner == "outer"
    want_x, want_y = ("undercut", "overcut") if outer else ("overcut", "undercut")
    out = [
        _entry("corner deviation, Kd = Kff = 0 [µm]", base["corner_deviation_um"], "under 1",
               base["corner_deviation_um"] < 1.0,
               "exact stop, max abs contour error at the corner (the thesis's initial setting)"),
        _entry("oscillation at the corner (reversals), Kd = 0", base["oscillation_count"],
               "an oscillation overlaps the deviation", base["oscillation_count"] >= 2,
               f"count of sign reversals beyond +-{base['oscillation_threshold_um']:.3g} µm; "
               "agree if >= 2"),
        _entry(f"X deviation sense ({st.corner} corner)", base["axis_deviation_um"]["x"]["sense"],
               want_x, base["axis_deviation_um"]["x"]["sense"] == want_x,
               f"extreme {base['axis_deviation_um']['x']['extreme']:.3g} µm (+ away from the "
               "material = undercut)"),
        _entry(f"Y deviation sense ({st.corner} corner)", base["axis_deviation_um"]["y"]["sense"],
               want_y, base["axis_deviation_um"]["y"]["sense"] == want_y,
               f"extreme {base['axis_deviation_um']['y']['extreme']:.3g} µm; the path is the "
               "same for inner and outer corners, only the material side flips"),
        _entry("oscillation (reversals), Kd = 10", kd10["oscillation_count"],
               "oscillation removed",
               kd10["oscillation_count"] < 2 if base["oscillation_count"] >= 2 else None,
               ("" if base["oscillation_count"] >= 2 else "no oscillation with Kd = 0 to "
                "remove; ") + _kd10_td(st, kpx)),
        _entry("corner deviation, Kd = 10 vs 0 [µm]", kd10["corner_deviation_um"],
               f"unchanged (Kd = 0: {base['corner_deviation_um']:.3g})",
               abs(kd10["corner_deviation_um"] - base["corner_deviation_um"])
               <= 0.1 * base["corner_deviation_um"] + 1e-9, "agree within 10 %"),
        _entry("Y deviation, Kd 10 + Kff 0.1 [µm]", y1, f"reduced (Kff 0: {y0:.3g})",
               y1 < 0.99 * y0 if has_y else None,
               "agree if 1 % lower" + ("" if has_y else "; no Y deviation with Kff 0")),
        _entry("Y deviation, Kd 10 + Kff 0.08 [µm]", y08, f"lowest (Kff 0.1: {y1:.3g})",
               y08 < 0.99 * min(y1, y0) if has_y else None,
               "agree if 1 % below both Kff 0 and 0.1; Kff is a % of F Umax/Fmax (3.23): "
               f"Kff = 0.08 is {ff08_pct:.2g} % of the ideal feed-forward"),
    ]
    # what Kff changes: the Y following error, and the corner in continuous mode
    out += _kff_entries("Y following error (exact stop)",
                        {k: r["following_error_um"]["y_max"] for k, r in
                         (("0", kd10), ("0.1", ff1), ("0.08", ff08))})
    if "continuous" in doc["sweep"]:
        cw = {r["label"]: r for r in doc["sweep"]["continuous"]}
        out += _kff_entries("corner contour error (continuous)",
                            {k: cw[lab]["corner_deviation_um"] for k, lab in
                             (("0", "kd10_kff0"), ("0.1", "kd10_kff0.1"),
                              ("0.08", "kd10_kff0.08"))})
    return out


def _kff_entries(what: str, by_kff: dict[str, float]) -> list[dict]:
    """The two Kff statements of sec. 4.7 judged on one measure (Kd = 10 throughout)."""
    y0, y1, y08 = by_kff["0"], by_kff["0.1"], by_kff["0.08"]
    return [
        _entry(f"{what}, Kd 10 + Kff 0.1 [µm]", y1, f"reduced (Kff 0: {y0:.4g})",
               y1 < 0.99 * y0, "agree if 1 % lower"),
        _entry(f"{what}, Kd 10 + Kff 0.08 [µm]", y08, f"lowest (Kff 0.1: {y1:.4g})",
               y08 < 0.99 * min(y1, y0), "agree if 1 % below both Kff 0 and 0.1"),
    ]


def _kd10_td(st: CornerSettings, kpx: float) -> str:
    """The thesis's Kd = 10 as a derivative time, under the study's reading of Kd."""
    from feeddrive.machine.units import kd_for_reading, kd_to_td_s

    td = kd_to_td_s(kd_for_reading(10.0, reading=st.kd_reading), kp=kpx)
    how = "10 ms * Kd / Kp" if st.kd_reading == "eq-3.23" else "10 s * Kd / Kp (Kd x1000)"
    return (f"Kd = 10 is a derivative time Td = {how} = "
            + (f"{td * 1e6:.3g} µs" if td < 1e-3 else f"{td * 1e3:.3g} ms")
            + " (feeddrive.machine.units)")
