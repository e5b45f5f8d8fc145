"""MICI and MZCI are global optima: lobed profiles and partial arcs against exact references.

Independent references written here:

* MICI: brute force over the vertices of ``scipy.spatial.Voronoi`` (another Qhull run and
  no code of metro): the largest distance to the nearest point (``cKDTree``) among the
  vertices inside the convex hull; and a branch and bound over boxes with the Lipschitz
  bound ``f(box) <= f(centre) + half-diagonal`` restricted to the hull.
* MZCI: a branch and bound over boxes around the least-squares centre with the bound
  ``zone(box) >= zone(centre) - 2 x half-diagonal`` (each distance moves at most by the
  half-diagonal): no centre in the box gives a narrower zone than metro's minus 1e-6 mm.

The lobed cases are ones on which the local MICI (the linear programme from the
least-squares centre, metro before the global search) stopped short of the global one:
20.523019 vs 20.523158 mm, 20.697054 vs 20.697527 mm, 20.521928 vs 20.522529 mm.
"""

import numpy as np
import pytest
from scipy.spatial import ConvexHull, Voronoi, cKDTree

from metro.errors import InputError
from metro.fit.circle import fit_circle, reference_circles

from .test_circle import lobed, radial

LOCAL_TRAPS = [  # (n, lobes, noise, arc): the local MICI was below the global one
    (360, ((2, 1.5, 0.4), (3, 0.3, 1.0)), 0.0, 360.0),
    (90, ((2, 1.5, 0.4), (4, 0.5, 0.3)), 0.01, 360.0),
    (360, ((2, 1.5, 0.4), (4, 0.5, 0.3)), 0.1, 360.0),
]
ARCS = [  # partial arcs with lobing and noise: the centre is still enclosed
    (120, ((2, 0.5, 0.4), (3, 0.2, 1.0)), 0.02, 270.0),
    (80, ((2, 1.0, 0.4),), 0.05, 220.0),
    (200, ((3, 0.3, 0.1),), 0.01, 200.0),
]


def voronoi_mici(pts):
    vor = Voronoi(pts)
    hull = ConvexHull(pts)
    v = vor.vertices
    inside = np.all(v @ hull.equations[:, :2].T + hull.equations[:, 2] < -1e-12, axis=1)
    d, _ = cKDTree(pts).query(v[inside])
    k = int(np.argmax(d))
    return v[inside][k], float(d[k])


def bnb(pts, value, lipschitz, center, half, *, maximise, hull=None, tol=1e-7):
    """Global optimum of ``value(centres)`` over a box (and the hull) to ``tol`` mm."""
    boxes = np.array([center], dtype=float)
    sign = -1.0 if maximise else 1.0
    best = np.inf
    while len(boxes):
        if hull is not None:
            eq = hull.equations
            slack = boxes @ eq[:, :2].T + eq[:, 2] - half * np.abs(eq[:, :2]).sum(axis=1)
            boxes = boxes[np.all(slack <= 0, axis=1)]          # drop boxes outside the hull
            inside = np.all(boxes @ eq[:, :2].T + eq[:, 2] <= 0, axis=1)
        else:
            inside = np.ones(len(boxes), bool)
        vals = sign * value(boxes)
        if np.any(inside):
            best = min(best, float(vals[inside].min()))
        bound = vals - lipschitz * half * np.sqrt(2)
        boxes = boxes[bound < best - tol]
        half /= 2
        boxes = (boxes[:, None, :] + half * np.array([[-1, -1], [-1, 1], [1, -1], [1, 1]])
                 ).reshape(-1, 2)
    return sign * best


def distances(pts, centres):
    return np.hypot(pts[:, 0][None] - centres[:, :1], pts[:, 1][None] - centres[:, 1:])


@pytest.mark.parametrize("case", LOCAL_TRAPS + ARCS)
def test_mici_is_global(case):
    n, lobes, noise, arc = case
    pts = lobed(n, lobes=lobes, noise=noise, arc_deg=arc)
    fit = fit_circle(pts, method="mici")
    centre, r_ref = voronoi_mici(pts)
    assert fit.radius_mm == pytest.approx(r_ref, abs=1e-9)
    np.testing.assert_allclose(fit.center_mm, centre, atol=1e-7)
    assert radial(pts, fit.center_mm).min() == pytest.approx(fit.radius_mm, abs=1e-12)
    r_bnb = bnb(pts, lambda c: distances(pts, c).min(axis=1), 1.0, pts.mean(axis=0),
                float(np.ptp(pts, axis=0).max()), maximise=True, hull=ConvexHull(pts))
    assert fit.radius_mm == pytest.approx(r_bnb, abs=2e-7)
    assert reference_circles(pts).mici.radius_mm == pytest.approx(r_ref, abs=1e-9)


@pytest.mark.parametrize("case", LOCAL_TRAPS + ARCS)
def test_mzci_is_global(case):
    n, lobes, noise, arc = case
    pts = lobed(n, lobes=lobes, noise=noise, arc_deg=arc)
    fit = fit_circle(pts, method="mzci")

    def zone(c):
        d = distances(pts, c)
        return d.max(axis=1) - d.min(axis=1)

    best = bnb(pts, zone, 2.0, fit_circle(pts).center_mm, 4.0, maximise=False)
    assert fit.ront_um * 1e-3 <= best + 2e-7
    assert fit.ront_um * 1e-3 == pytest.approx(best, abs=2e-7)


def test_mici_global_reference_circles_agree():
    # the global MICI lies inside the MCCI and outside no point; LSCI in between
    pts = lobed(360, lobes=LOCAL_TRAPS[0][1])
    rc = reference_circles(pts)
    assert rc.mici.radius_mm <= rc.lsci.radius_mm <= rc.mcci.radius_mm
    assert rc.mici.certificate_gap_um < 1e-6 and len(rc.mici.support) >= 2


def test_mici_rejects_start_centre():
    from metro.fit.chebyshev import fit_chebyshev

    with pytest.raises(InputError, match="start_mm"):
        fit_chebyshev(lobed(40), kind="mici", start_mm=[3.0, -4.0])


def sparse_arc(seed):
    # sparse profiles with a 162-166 degree gap and 0.01-0.5 mm of noise: seeds 93 and 96
    # made the local MICI's HiGHS fail (status 15), 199 and 220 "did not converge"
    rng = np.random.default_rng(seed)
    n, gap = int(rng.integers(5, 12)), rng.uniform(162, 166)
    t = np.sort(rng.uniform(0, np.deg2rad(360 - gap), n))
    t[0], t[-1] = 0, np.deg2rad(360 - gap)
    r = 22 + rng.normal(0, rng.choice([0.01, 0.1, 0.5]), n)
    return np.c_[r * np.cos(t), r * np.sin(t)]


def boundary_max(pts, samples=20001):
    """Largest nearest-point distance along the hull's edges (dense sampling, refined)."""
    hull = ConvexHull(pts)
    tree = cKDTree(pts)
    best = 0.0
    for i, j in hull.simplices:
        s = np.linspace(0, 1, samples)[:, None]
        d, _ = tree.query(pts[i] + s * (pts[j] - pts[i]))
        best = max(best, float(d.max()))
    return best


@pytest.mark.parametrize("seed", [93, 96, 199, 220])
def test_mici_undefined_on_open_sparse_arcs(seed):
    pts = sparse_arc(seed)
    _, r_interior = voronoi_mici(pts)
    # the reference: a larger empty circle is centred on the hull's boundary
    assert boundary_max(pts) > r_interior
    with pytest.raises(InputError, match="undefined on an open arc"):
        fit_circle(pts, method="mici")
    rc = reference_circles(pts)
    assert rc.mici is None and "undefined on an open arc" in rc.undefined["mici"]
    assert {"lsci", "mzci", "mcci"} <= set(rc.available())


@pytest.mark.parametrize("name", ["cir2d5", "cir2d28"])
def test_mici_undefined_near_half_circle_nist(name):
    from pathlib import Path

    from metro.io import read_points

    path = Path(__file__).resolve().parents[2] / "data" / "nist-circle2d" / f"{name}.ds"
    pts = read_points(path).points
    assert boundary_max(pts) > voronoi_mici(pts)[1]
    rc = reference_circles(pts)
    assert rc.mici is None and "undefined on an open arc" in rc.undefined["mici"]
    assert {"lsci", "mzci", "mcci"} <= set(rc.available())
