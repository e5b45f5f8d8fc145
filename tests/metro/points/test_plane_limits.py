"""The plane fit with coordinates near the float range (issue #18): no LinAlgError."""

import numpy as np

from metro.errors import InputError
from metro.points.plane import fit_plane


def test_huge_coordinates_fit_or_refuse_cleanly():
    rng = np.random.default_rng(1)
    p = rng.normal(size=(20, 3)) * 1e307
    p[:, 2] = p[:, 0] * 0.5
    try:
        fit = fit_plane(p)
    except InputError:
        return
    assert np.all(np.isfinite(fit.normal))


def test_plane_of_1e308_points():
    p = np.array([[0, 0, 0], [1e308, 0, 1e308], [0, 1e308, 0], [1e308, 1e308, 1e308]],
                 dtype=float)
    fit = fit_plane(p)
    assert np.all(np.isfinite(fit.normal))
    assert abs(abs(fit.normal @ np.array([1, 0, -1])) / np.sqrt(2) - 1) < 1e-9
