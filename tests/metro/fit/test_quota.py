"""Quotas: line-to-line, point-to-line, centre-to-centre, centre-to-line (exact geometry)."""

import numpy as np
import pytest

from metro.errors import InputError
from metro.fit.line import fit_line
from metro.fit.quota import center_to_center, center_to_line, line_to_line, point_to_line


def _edge(y, angle_deg=0.0, n=100, noise_um=0.0, seed=0):
    rng = np.random.default_rng(seed)
    x = np.linspace(0, 40, n)
    a = np.radians(angle_deg)
    pts = np.column_stack([x, np.full(n, y)]) @ np.array([[np.cos(a), np.sin(a)],
                                                         [-np.sin(a), np.cos(a)]])
    return pts + 1e-3 * noise_um * rng.normal(size=pts.shape)


def test_thesis_quota_15_exact():
    # the thesis measured quota 15 as 15.2040 mm (nominal 15): two parallel edges
    q = line_to_line(fit_line(_edge(0.0, 30)), fit_line(_edge(15.204, 30)), nominal_mm=15.0)
    assert q.value_mm == pytest.approx(15.204, abs=1e-12)
    assert q.deviation_um == pytest.approx(204.0, abs=1e-8)
    assert q.angle_deg == pytest.approx(0.0, abs=1e-6)
    assert q.to_dict()["kind"] == "line-to-line"


def test_line_to_line_with_noise_and_slight_tilt():
    a = fit_line(_edge(0.0, noise_um=2, seed=1))
    b = fit_line(_edge(15.0, noise_um=2, seed=2))
    q = line_to_line(a, b)
    # 100 points at 2 um: the mean distance is known to ~2/sqrt(100) um per line
    assert abs(q.value_mm - 15.0) < 1e-3
    with pytest.raises(InputError, match="degrees from parallel"):
        line_to_line(a, fit_line(_edge(15.0, angle_deg=10)))


def test_point_center_distances():
    line = fit_line([[0, 0], [10, 10.0]])
    assert point_to_line([10, 0], line).value_mm == pytest.approx(np.sqrt(50), abs=1e-12)
    assert center_to_line([0, 10], line, nominal_mm=7).deviation_um == pytest.approx(
        (np.sqrt(50) - 7) * 1e3, abs=1e-9)
    assert center_to_center([1, 2], [4, 6]).value_mm == 5.0
    with pytest.raises(InputError, match="expected a finite point"):
        center_to_center([1, 2, 3], [0, 0])
