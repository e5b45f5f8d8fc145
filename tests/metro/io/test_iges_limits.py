"""IGES reader limits (issue #18): byte cap and regular files, B-spline degree, long
transformation chains, non-finite or huge coordinates -- each a one-line InputError."""

from __future__ import annotations

import os
import time

import numpy as np
import pytest

from metro.errors import InputError
from metro.io import iges as iges_module
from metro.io.iges import read_iges
from tests.metro.io.test_iges import _bspline_params, _iges


def _write(tmp_path, text, name="t.igs"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_bspline_degree_limited(tmp_path):
    deg = 3000
    n = deg + 2
    knots = [0.0] * (deg + 1) + [0.5] + [1.0] * (deg + 1)
    cp = np.zeros((n, 3))
    cp[:, 0] = np.arange(n)
    text = _iges([(126, 0, _bspline_params(knots, [1.0] * n, cp, deg, 0.0, 1.0), 0)])
    t0 = time.perf_counter()
    with pytest.raises(InputError, match=f"t.igs.*degree 3000.*{iges_module.MAX_BSPLINE_DEGREE}"):
        read_iges(_write(tmp_path, text))
    assert time.perf_counter() - t0 < 5


def test_long_transformation_chain(tmp_path):
    shift = "1.,0.,0.,1.,0.,1.,0.,0.,0.,0.,1.,0."  # x + 1
    n = 1100
    ents = [(124, 0, shift, 2 * k + 3 if k + 1 < n else 0) for k in range(n)]
    ents.append((116, 0, "0.,0.,0.", 1))
    cloud = read_iges(_write(tmp_path, _iges(ents)))
    assert cloud.points_3d.tolist() == [[1100.0, 0.0, 0.0]]


def test_transformation_loop_still_refused(tmp_path):
    shift = "1.,0.,0.,1.,0.,1.,0.,0.,0.,0.,1.,0."
    text = _iges([(124, 0, shift, 3), (124, 0, shift, 1), (116, 0, "0.,0.,0.", 1)])
    with pytest.raises(InputError, match="t.igs.*loop"):
        read_iges(_write(tmp_path, text))


@pytest.mark.parametrize("value", ["1.E308", "-1.E308", "1.E7"])
def test_huge_coordinates_refused_with_the_entity(tmp_path, value):
    text = _iges([(116, 0, "0.,0.,0.", 0), (116, 0, f"{value},0.,0.", 0),
                  (116, 0, "0.,1.,0.", 0)])
    with pytest.raises(InputError, match=r"t.igs.*D 3.*1e\+06 mm"):
        read_iges(_write(tmp_path, text))


def test_huge_matrix_refused(tmp_path):
    big = "1.E300,0.,0.,0.,0.,1.,0.,0.,0.,0.,1.,0."
    text = _iges([(124, 0, big, 0), (116, 0, "1.,0.,0.", 1), (116, 0, "0.,1.,0.", 0)])
    with pytest.raises(InputError, match=r"t.igs.*D 3"):
        read_iges(_write(tmp_path, text))


def test_byte_cap_and_regular_files(tmp_path, monkeypatch):
    path = _write(tmp_path, _iges([(116, 0, "0.,0.,0.", 0)]))
    monkeypatch.setattr(iges_module, "MAX_IGES_BYTES", 100)
    with pytest.raises(InputError, match="t.igs.*100"):
        read_iges(path)
    monkeypatch.undo()
    fifo = tmp_path / "f.igs"
    os.mkfifo(fifo)
    with pytest.raises(InputError, match="f.igs"):
        read_iges(fifo)
    with pytest.raises(InputError, match="d.igs"):
        (tmp_path / "d.igs").mkdir()
        read_iges(tmp_path / "d.igs")
