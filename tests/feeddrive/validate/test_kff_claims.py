"""The thesis's Kff claims judged on what Kff changes (issue 15, item 3).

References: the independent rebuild of issue 15 (the ideal exact-stop corner, Kp = 20480,
F = 15000 mm/min: the Y following error is 216.8 µm without feed-forward and 195.4 µm at
10 % of the ideal feed-forward), and the closed form of the first-order lag: the peak
speed of a 20 mm leg at 0.25 m/s² is sqrt(a L) = 70.71 mm/s, its lag v/Kv = 215.9 µm.
"""

import math

import pytest

from feeddrive.machine import derived, units
from feeddrive.machine.params import load_machine
from feeddrive.studies.corner import corner_study
from feeddrive.studies.corner_settings import CornerSettings
from feeddrive.validate.evaluators import EVALUATORS
from feeddrive.validate.kff_claims import corner_kff, corner_kff_contour


@pytest.fixture(scope="module")
def mazak():
    return load_machine("mazak-stx48")


def _kff_for_percent(m, pct):
    c = derived.axis_constants(m, "x", kp=20480.0, kd=0.0, kff=0.0)
    return units.ff_percent_to_kff(pct, kc_v_per_bit=derived.kc_v_per_bit(m.dac),
                                   umax_v=m.dac.umax_v, fmax_mm_min=m.cnc.fmax_mm_min,
                                   k1_rad_per_v_s=c.k1_rad_per_v_s, kg_m_per_rad=c.kg_m_per_rad)


@pytest.mark.parametrize(("inertia", "want0", "want1"), [
    ("motor", 216.8, 195.4),   # issue 15's figures, under the thesis's tau = 3.0 ms
    ("total", 219.6, 198.2)])  # the default: the total inertia Jt
def test_the_corner_reports_the_y_following_error_that_kff_changes(mazak, inertia, want0,
                                                                    want1):
    base = corner_study(mazak, CornerSettings(kp=20480.0, kd=0.0, kff=0.0, ideal=True,
                                              inertia=inertia))
    ff = corner_study(mazak, CornerSettings(kp=20480.0, kd=0.0, ideal=True, inertia=inertia,
                                            kff=_kff_for_percent(mazak, 10.0)))
    y0 = base.summary["runs"]["exact_stop"]["following_error_um"]["y_max"]
    y1 = ff.summary["runs"]["exact_stop"]["following_error_um"]["y_max"]
    assert y0 == pytest.approx(want0, abs=0.05) and y1 == pytest.approx(want1, abs=0.05)
    # 10 % feed-forward takes 10 % off the lag v (1 - ff) / Kv of a P loop: within 0.5 %
    # (the overshoot of the lag at the apex of the profile scales with it)
    assert y1 / y0 == pytest.approx(0.9, abs=5e-3)
    v = math.sqrt(250.0 * 20.0)  # mm/s, the peak of the triangular feed profile
    lag = v / base.summary["kv_per_s"]["y"] * 1e3
    if inertia == "motor":  # tau = 3.0 ms: the peak is the ramp lag v/Kv within 1 %
        assert y0 == pytest.approx(lag, rel=0.01)
    else:  # tau = 6.7 ms on Y: the slower loop overshoots the ramp lag (by 1.7 %)
        assert lag < y0 < 1.02 * lag
    q = {e["quantity"]: e for e in base.summary["thesis"]}
    assert "Y following error (exact stop), Kd 10 + Kff 0.1 [µm]" in q


def test_both_measures_are_judged_and_need_the_continuous_run(mazak):
    st = corner_study(mazak, CornerSettings(kp=20480.0, kd=0.0, kff=0.0, mode="both"))
    q = {e["quantity"]: e for e in st.summary["thesis"]}
    cont = q["corner contour error (continuous), Kd 10 + Kff 0.08 [µm]"]
    sw = {r["label"]: r for r in st.summary["sweep"]["continuous"]}
    assert cont["ours"] == sw["kd10_kff0.08"]["corner_deviation_um"]
    # 3.23 as written: Kff = 0.08 is 3e-5 % feed-forward, so nothing changes: differs
    ours, _, ok, reason = corner_kff({"corner_outer": st}, mazak)
    assert ours == "none (equal within 1 %)" and not ok and "Y following error" in reason
    ours, _, ok, reason = corner_kff_contour({"corner_outer": st}, mazak)
    assert ours == "none (equal within 1 %)" and not ok and "continuous" in reason
    es = corner_study(mazak, CornerSettings(kp=20480.0, kd=0.0, kff=0.0))
    assert corner_kff_contour({"corner_outer": es}, mazak)[0] is None
    assert EVALUATORS["corner-kff-contour"] is corner_kff_contour
