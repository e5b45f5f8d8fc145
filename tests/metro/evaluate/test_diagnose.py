"""Ballbar-style diagnostics: the servo-mismatch sign table checked by simulating two
first-order lags (exact zero-order-hold recursion), scale mismatch and squareness from exact
geometric distortions, reversal spikes/steps planted in synthetic profiles."""

import numpy as np
import pytest
from scipy.signal import lfilter, lfilter_zi

from metro.errors import InputError
from metro.evaluate.diagnose import diagnose, diagnose_pair
from metro.evaluate.roundness import radial_profile
from metro.fit.circle import fit_circle

R = 22.0
FEED = 2000.0  # mm/min, the thesis's circle feed
KV = 43.67  # 1/s, thesis Kv for Kp = 2730.7


def lsci_profile(pts):
    fit = fit_circle(pts)
    return radial_profile(pts, center_mm=fit.center_mm, radius_mm=fit.radius_mm)


def simulate(direction, tau_x, tau_y, *, n=720, h=1e-4):
    """Circle command through two first-order lags, integrated exactly for a zero-order
    hold of step h (scipy.signal.lfilter); keep the second revolution, n points.

    The hold delays both axes by h / 2 alike, so it does not change their difference.
    """
    s = 1.0 if direction == "ccw" else -1.0
    w = FEED / 60.0 / R
    t = np.arange(0.0, 2 * 2 * np.pi / w, h)
    out = []
    for tau, ref in ((tau_x, R * np.cos(s * w * t)), (tau_y, R * np.sin(s * w * t))):
        p = np.exp(-h / tau)
        zi = lfilter_zi([0.0, 1 - p], [1.0, -p]) * ref[0]
        out.append(lfilter([0.0, 1 - p], [1.0, -p], ref, zi=zi)[0])
    keep = np.flatnonzero(t > t[-1] / 2)
    keep = keep[np.linspace(0, keep.size - 1, n).astype(int)]
    return np.c_[out[0][keep], out[1][keep]]


@pytest.mark.parametrize("direction", ["ccw", "cw"])
@pytest.mark.parametrize("lagging", ["X", "Y"])
def test_servo_mismatch_sign_and_lag_from_simulation(direction, lagging):
    slow, fast = 1 / KV, 1 / (1.5 * KV)  # the thesis's Kpy = 1.5 Kpx experiment, reversed
    tau_x, tau_y = (slow, fast) if lagging == "X" else (fast, slow)
    found = diagnose(lsci_profile(simulate(direction, tau_x, tau_y)), direction=direction,
                     feed_mm_min=FEED)
    assert [d.kind for d in found] == ["servo_mismatch_or_squareness"]
    d = found[0]
    assert d.details["lagging_axis"] == lagging
    # the docstring's table: CCW + Y lags -> 135 degrees, CCW + X lags -> 45, CW swapped
    expected_axis = 135.0 if (direction == "ccw") == (lagging == "Y") else 45.0
    assert abs(d.details["major_axis_deg"] - expected_axis) < 3.0
    # dt = 2 a / v is first order in w*tau (here 0.035): within 1 % of tau_slow - tau_fast
    assert d.unit == "ms"
    assert abs(d.size - (slow - fast) * 1e3) < 0.01 * (slow - fast) * 1e3


def exact_points(transform, n=720):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return transform(np.c_[R * np.cos(t), R * np.sin(t)])


def test_scale_mismatch_on_axes():
    sx, sy = 100e-6, 10e-6  # 100 and 10 µm/m
    pts = exact_points(lambda p: p * [1 + sx, 1 + sy])
    found = diagnose(lsci_profile(pts))
    assert [d.kind for d in found] == ["scale_mismatch"]
    # first-order theory: a = R (sx - sy) / 2, reported as 2 a / R = sx - sy in µm/m
    assert abs(found[0].size - 90.0) < 0.2
    assert found[0].details["longer_axis"] == "X"


def test_squareness_diagonal_same_for_both_directions():
    alpha = 100e-6  # rad: x' = x + alpha y
    pts = exact_points(lambda p: np.c_[p[:, 0] + alpha * p[:, 1], p[:, 1]])
    one = diagnose(lsci_profile(pts))
    assert [d.kind for d in one] == ["servo_mismatch_or_squareness"]
    assert abs(one[0].details["major_axis_deg"] - 45.0) < 0.5
    assert abs(one[0].details["squareness_um_per_m"] - 100.0) < 0.5
    # the same shape in both directions: squareness, 100 µm/m
    pair = diagnose_pair(lsci_profile(pts), lsci_profile(pts[::-1]))
    assert [d.kind for d in pair] == ["squareness"]
    assert abs(pair[0].size - 100.0) < 0.5


def test_pair_detects_servo_mismatch():
    slow, fast = 1 / KV, 1 / (1.2 * KV)
    ccw = lsci_profile(simulate("ccw", fast, slow))
    cw = lsci_profile(simulate("cw", fast, slow))
    assert [d.kind for d in diagnose_pair(ccw, cw)] == ["servo_mismatch"]


def test_reversal_spike_and_backlash_step():
    rng = np.random.default_rng(1234)
    t = np.linspace(0, 2 * np.pi, 1440, endpoint=False)
    deg = np.degrees(t)
    dev = 0.0002 * rng.standard_normal(t.size)  # 0.2 µm noise
    rel90 = (deg - 90 + 180) % 360 - 180
    dev += 0.004 * np.exp(-0.5 * (rel90 / 0.7) ** 2)  # 4 µm spike where Y reverses
    rel180 = (deg - 180 + 180) % 360 - 180
    dev += np.where((rel180 > 0) & (rel180 < 90), 0.003, 0.0)  # 3 µm step after X reverses
    r = R + dev
    found = diagnose(lsci_profile(np.c_[r * np.cos(t), r * np.sin(t)]), threshold_um=1.0)
    kinds = {(d.kind, d.details.get("axis"), round(d.details.get("angle_deg", -1) / 90))
             for d in found}
    assert ("reversal_spike", "Y", 1) in kinds
    assert ("backlash_step", "X", 2) in kinds
    spike = next(d for d in found if d.kind == "reversal_spike")
    # the spike rides on a local quadratic: its height within 0.5 µm of 4 µm
    assert abs(spike.size - 4.0) < 0.5
    step = next(d for d in found if d.kind == "backlash_step")
    assert abs(step.size - 3.0) < 0.5


def test_clean_circle_has_no_findings():
    rng = np.random.default_rng(5)
    t = rng.uniform(0, 2 * np.pi, 600)
    r = R + 0.0003 * rng.standard_normal(t.size)
    assert diagnose(lsci_profile(np.c_[r * np.cos(t), r * np.sin(t)])) == []


def test_centre_offset_and_errors():
    prof = lsci_profile(exact_points(lambda p: p))
    found = diagnose(prof, center_offset_xy_um=[3.0, -4.0])
    assert [(d.kind, d.size) for d in found] == [("centre_offset", 5.0)]
    with pytest.raises(InputError, match="ccw, cw"):
        diagnose(prof, direction="clockwise")
    with pytest.raises(InputError, match="positive feed"):
        diagnose(prof, feed_mm_min=-1)
