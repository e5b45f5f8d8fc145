"""The bundled samples: regenerated from their parameters, and their known answers."""

import numpy as np
import pytest

from metro.errors import InputError
from metro.io import read_points
from metro.resources import data_path
from metro.samples import CornerSample, HoleSample, main, write_samples

NAMES = ["hole-d44.igs", "hole-d44.csv", "corner-inner.igs", "corner-inner.csv"]


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    folder = tmp_path_factory.mktemp("samples")
    write_samples(folder)
    return folder


@pytest.mark.parametrize("name", NAMES)
def test_checked_in_samples_match_their_generator(regenerated, name):
    bundled = read_points(data_path(f"samples/{name}"))
    fresh = read_points(regenerated / name)
    # both are rounded to 1e-6 mm when written; equal to the last digit
    np.testing.assert_allclose(bundled.points_3d, fresh.points_3d, rtol=0, atol=1e-9)
    assert bundled.skipped == () and bundled.units == "mm"


def test_iges_and_csv_hold_the_same_points():
    for stem in ("hole-d44", "corner-inner"):
        a = read_points(data_path(f"samples/{stem}.igs")).points_3d
        b = read_points(data_path(f"samples/{stem}.csv")).points_3d
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-12)


def test_hole_sample_known_answers():
    s = HoleSample()
    cloud = read_points(data_path("samples/hole-d44.csv"))
    assert 200 <= cloud.n_points <= 500 and cloud.plane.name == "xy"
    x, y = cloud.points.T
    # independent: algebraic (Kasa) circle by linear least squares
    a = np.column_stack([x, y, np.ones_like(x)])
    sol, *_ = np.linalg.lstsq(a, x**2 + y**2, rcond=None)
    cx, cy = sol[0] / 2, sol[1] / 2
    r = np.sqrt(sol[2] + cx**2 + cy**2)
    # centre: the spikes are the same in every quadrant, the lobes symmetric; 1 um noise
    # over 360 points -> within 0.5 um
    assert np.hypot(cx - s.center_mm[0], cy - s.center_mm[1]) < 0.5e-3
    # mean radius = R + dR + mean spike (4 um * 2 deg / 90 deg integral)
    spike_mean = s.spike_um * s.spike_width_deg / 90 * (1 - np.exp(-90 / s.spike_width_deg))
    assert (r - 22) * 1e3 == pytest.approx(s.radius_error_um + spike_mean, abs=0.3)
    # the 2-lobe: least-squares cos/sin 2 theta about the true centre
    th = np.arctan2(y - s.center_mm[1], x - s.center_mm[0])
    dev = (np.hypot(x - s.center_mm[0], y - s.center_mm[1]) - 22) * 1e3
    m = np.column_stack([np.ones_like(th), np.cos(2 * th), np.sin(2 * th)])
    c0, c2, s2 = np.linalg.lstsq(m, dev, rcond=None)[0]
    assert np.hypot(c2, s2) == pytest.approx(s.lobe_amplitude_um, abs=0.3)
    # r = -a cos(2 (theta - 45 deg)): the minimum radius on the 45-degree diagonal
    min_deg = np.degrees(np.arctan2(-s2, -c2)) / 2
    assert min_deg == pytest.approx(45.0, abs=3.0)
    assert s.lobe_amplitude_um == pytest.approx(2000 / 60 * 0.3e-3 / 2 * 1e3)   # a = v dt / 2
    assert s.truth()["lag_difference_s"] == pytest.approx(2 * 5e-3 / (2000 / 60))


def test_corner_sample_known_answers():
    s = CornerSample()
    assert s.bisector_deviation_um == pytest.approx(0.25 * (np.sqrt(2) - 1) * 1e3)
    pts = read_points(data_path("samples/corner-inner.csv")).points
    d = np.hypot(pts[:, 0] - 30, pts[:, 1] - 20)
    assert pts[:, 0].min() > 30 - 0.01 and pts[:, 1].min() > 20 - 0.01
    assert d.min() == pytest.approx(0.25 * (np.sqrt(2) - 1), abs=3e-3)


def test_module_entry_point_refuses_to_overwrite(tmp_path, capsys):
    assert main([str(tmp_path)]) == 0
    assert "hole-d44.igs" in capsys.readouterr().out
    with pytest.raises(InputError, match="exists; pass overwrite=True"):
        main([str(tmp_path)])
    assert main([str(tmp_path), "--overwrite"]) == 0


def test_parameters_are_validated():
    with pytest.raises(InputError, match="lagging_axis must be one of x, y"):
        HoleSample(lagging_axis="z")
    with pytest.raises(InputError, match="90 degrees apart"):
        CornerSample(leg2_direction_deg=45.0)
