"""Harmonic analysis 1..50 UPR on synthetic lobing with known amplitudes and phases."""

import numpy as np
import pytest

from metro.errors import InputError
from metro.evaluate.harmonics import harmonics

LOBES = ((2, 3.0, 40.0), (3, 1.5, 200.0), (15, 0.8, 10.0), (50, 0.2, 300.0))  # k, µm, deg


def profile(t):
    return sum(a * np.cos(k * t - np.radians(p)) for k, a, p in LOBES) * 1e-3 + 0.001


@pytest.mark.parametrize("kind", ["uniform", "shuffled", "random"])
def test_known_lobing(kind):
    rng = np.random.default_rng(1234)
    if kind == "random":
        t = rng.uniform(0, 2 * np.pi, 1500)
    elif kind == "arc270":
        t = np.linspace(0, 1.5 * np.pi, 1500)
    else:
        t = np.linspace(0, 2 * np.pi, 1024, endpoint=False) + 0.1
        if kind == "shuffled":
            t = t[rng.permutation(t.size)]
    h = harmonics(t, profile(t))
    assert h.upr.tolist() == list(range(1, 51))
    # noise-free model inside the fitted family: exact to rounding (1e-8 µm, 1e-6 deg)
    for k, a, p in LOBES:
        assert h.amplitude(k) == pytest.approx(a, abs=1e-8)
        assert h.phase(k) == pytest.approx(p, abs=1e-6)
    others = [h.amplitude(k) for k in range(1, 51) if k not in {x[0] for x in LOBES}]
    assert max(others) < 1e-8
    assert h.mean_um == pytest.approx(1.0, abs=1e-8)
    assert h.residual_rms_um < 1e-8
    assert h.coverage_deg == pytest.approx(360.0, abs=3.0)  # random: largest gap < 3 degrees


def test_partial_arc_stops_at_determinable_harmonic():
    # on 270 degrees the fit's condition number passes 1e4 between 10 and 15 UPR
    t = np.linspace(0, 1.5 * np.pi, 1500)
    e = (3.0 * np.cos(2 * t - 0.7) + 1.0 * np.cos(7 * t + 0.2)) * 1e-3
    h = harmonics(t, e)
    assert 10 <= h.upr.max() < 15
    assert h.amplitude(2) == pytest.approx(3.0, abs=1e-8)
    assert h.amplitude(7) == pytest.approx(1.0, abs=1e-8)
    assert h.coverage_deg == pytest.approx(270.0, abs=0.5)


def test_phase_convention_is_first_maximum():
    t = np.linspace(0, 2 * np.pi, 360, endpoint=False)
    h = harmonics(t, np.cos(2 * (t - np.radians(45))))  # major axis at 45 degrees
    assert h.phase(2) == pytest.approx(90.0, abs=1e-9)


def test_few_points_and_errors():
    t = np.linspace(0, 2 * np.pi, 21, endpoint=False)
    h = harmonics(t, np.cos(3 * t))
    assert h.upr.max() == 10
    assert h.to_list()[2] == {"upr": 3, "amplitude_um": pytest.approx(1000.0),
                              "phase_deg": pytest.approx(0.0, abs=1e-9)}
    with pytest.raises(InputError, match="matching"):
        harmonics([0, 1], [0, 1, 2])
    with pytest.raises(InputError, match="max_upr"):
        harmonics(t, t, max_upr=0)
