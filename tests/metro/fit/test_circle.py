"""Reference circles (LSCI, MZCI, MICI, MCCI) against independent references.

References used: closed forms on exact synthetic circles and symmetric lobing;
scipy.optimize.least_squares (an independent geometric LSQ solver); brute force over
all 2+2 point configurations (MZCI), all empty circumcircles (MICI) and all
pair/triple enclosing circles (MCCI) on small sets; scipy.optimize.linprog on the
linearised programme over ALL points at the returned centre (optimality check
independent of the working-set logic).
"""

from itertools import combinations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import least_squares, linprog

from metro.errors import InputError
from metro.fit.circle import METHODS, fit_circle, reference_circles


def lobed(n, *, radius=22.0, center=(3.0, -4.0), lobes=((2, 3e-3, 0.4),), noise=0.0,
          arc_deg=360.0, seed=1234, shuffle=True):
    rng = np.random.default_rng(seed)
    t = np.deg2rad(arc_deg) * np.arange(n) / (n if arc_deg == 360 else n - 1)
    r = radius + sum(a * np.cos(k * t - ph) for k, a, ph in lobes)
    r = r + noise * rng.standard_normal(n)
    pts = np.c_[center[0] + r * np.cos(t), center[1] + r * np.sin(t)]
    if shuffle:
        pts = pts[rng.permutation(n)]
    return pts


def radial(pts, c):
    return np.hypot(pts[:, 0] - c[0], pts[:, 1] - c[1])


# ------------------------------------------------------------------ exact circles

@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("arc_deg", [360.0, 270.0])
def test_exact_circle_every_method(method, arc_deg):
    pts = lobed(60, lobes=(), arc_deg=arc_deg)
    fit = fit_circle(pts, method=method)
    # exact points: only rounding error (1e-9 mm is ~1e5 ulp at 22 mm)
    np.testing.assert_allclose(fit.center_mm, [3.0, -4.0], atol=1e-9)
    assert abs(fit.radius_mm - 22.0) < 1e-9
    assert fit.ront_um < 1e-6


def test_quarter_arc():
    # a 90 degree arc: LSCI and MZCI are the circle itself; the smallest enclosing circle
    # is the one on the chord as diameter (two support points); MICI is undefined
    pts = lobed(60, lobes=(), arc_deg=90.0)
    for m in ("lsci", "mzci"):
        fit = fit_circle(pts, method=m)
        np.testing.assert_allclose(fit.center_mm, [3.0, -4.0], atol=1e-9)
    mcci = fit_circle(pts, method="mcci")
    ends = np.array([[3 + 22, -4], [3, -4 + 22]])
    np.testing.assert_allclose(mcci.center_mm, ends.mean(axis=0), atol=1e-9)
    assert abs(mcci.radius_mm - 11 * np.sqrt(2)) < 1e-9
    assert len(mcci.support) == 2
    with pytest.raises(InputError, match="less than 180 degrees"):
        fit_circle(pts, method="mici")
    rc = reference_circles(pts)
    assert rc.mici is None and "less than 180 degrees" in rc.undefined["mici"]
    assert rc.to_dict()["mici"] is None and set(rc.available()) == {"lsci", "mzci", "mcci"}


def test_three_lobe_closed_form():
    # r = R + A cos 3t sampled every degree: by 3-fold symmetry all four centres are the
    # true centre; MZCI RONt = 2A, MCCI radius R + A, MICI radius R - A (exact).
    a = 2.5e-3
    pts = lobed(360, lobes=((3, a, 0.0),))
    rc = reference_circles(pts)
    for m in METHODS:
        np.testing.assert_allclose(getattr(rc, m).center_mm, [3.0, -4.0], atol=1e-9)
    assert abs(rc.mzci.ront_um - 2 * a * 1e3) < 1e-6
    assert abs(rc.mcci.radius_mm - (22 + a)) < 1e-9
    assert abs(rc.mici.radius_mm - (22 - a)) < 1e-9
    assert abs(rc.lsci.radius_mm - 22) < 1e-9
    # RONq of a pure cosine is A / sqrt(2); RONp = RONv = A
    assert abs(rc.lsci.ronq_um - a * 1e3 / np.sqrt(2)) < 1e-6
    assert abs(rc.lsci.ronp_um - a * 1e3) < 1e-6
    assert abs(rc.lsci.ronv_um - a * 1e3) < 1e-6


# ------------------------------------------------------------------ LSCI

@pytest.mark.parametrize("arc_deg", [360.0, 270.0])
def test_lsci_matches_scipy_least_squares(arc_deg):
    pts = lobed(300, noise=2e-3, lobes=((2, 4e-3, 0.7), (5, 1e-3, 0.1)), arc_deg=arc_deg)
    fit = fit_circle(pts, method="lsci")

    def res(p):
        return radial(pts, p[:2]) - p[2]

    ref = least_squares(res, [0.0, 0.0, 10.0], xtol=1e-15, ftol=1e-15, gtol=1e-15)
    # two independent solvers of the same smooth problem: agree to 1e-9 mm
    np.testing.assert_allclose(fit.center_mm, ref.x[:2], atol=1e-9)
    assert abs(fit.radius_mm - ref.x[2]) < 1e-9
    e = res(ref.x) * 1e3
    # RONt moves by up to 2x the centre difference (1e-9 mm = 1e-6 µm): 1e-5 µm
    assert abs(fit.ronq_um - np.sqrt(np.mean(e**2))) < 1e-5
    assert abs(fit.ront_um - (e.max() - e.min())) < 1e-5


def test_lsci_is_geometric_not_algebraic():
    # on a noisy short arc the algebraic (Kasa) fit is biased; the geometric one is not
    from metro.fit.lsq import algebraic_circle

    pts = lobed(200, lobes=(), noise=0.02, arc_deg=90.0, seed=7)
    geo = fit_circle(pts, method="lsci")
    alg = algebraic_circle(pts)
    g = radial(pts, geo.center_mm) - geo.radius_mm
    a = radial(pts, alg.center_mm) - alg.radius_mm
    assert np.sum(g**2) < np.sum(a**2)


# ------------------------------------------------------------------ MZCI

def _bisector_centres(pts):
    """Centres equidistant from pair (i, j) and pair (k, l), all disjoint pair pairs."""
    pairs = np.array(list(combinations(range(len(pts)), 2)))
    mid = 0.5 * (pts[pairs[:, 0]] + pts[pairs[:, 1]])
    dirn = pts[pairs[:, 1]] - pts[pairs[:, 0]]  # normal of the bisector line
    rhs = np.sum(dirn * mid, axis=1)
    i, j = np.triu_indices(len(pairs), 1)
    a11, a12, a21, a22 = dirn[i, 0], dirn[i, 1], dirn[j, 0], dirn[j, 1]
    det = a11 * a22 - a12 * a21
    ok = np.abs(det) > 1e-12
    cx = (rhs[i] * a22 - a12 * rhs[j])[ok] / det[ok]
    cy = (a11 * rhs[j] - a21 * rhs[i])[ok] / det[ok]
    return np.c_[cx, cy]


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_mzci_brute_force_small_sets(seed):
    pts = lobed(16, noise=3e-3, lobes=((2, 2e-3, 0.3), (3, 2e-3, 1.0)), seed=seed)
    fit = fit_circle(pts, method="mzci")
    centres = _bisector_centres(pts)
    d = np.hypot(pts[None, :, 0] - centres[:, None, 0], pts[None, :, 1] - centres[:, None, 1])
    width = d.max(axis=1) - d.min(axis=1)
    best = float(width.min()) * 1e3
    # issue requirement: within 0.05 µm of the exact value; achieved to ~1e-9 µm
    assert abs(fit.ront_um - best) < 0.05
    assert abs(fit.ront_um - best) < 1e-6
    assert len(fit.support) >= 4


def test_mzci_linprog_on_all_points_at_solution():
    pts = lobed(2000, noise=1e-3, lobes=((2, 3e-3, 0.3), (7, 1e-3, 0.0)), arc_deg=270.0)
    fit = fit_circle(pts, method="mzci")
    p = pts - fit.center_mm
    d = np.hypot(p[:, 0], p[:, 1])
    u = p / d[:, None]
    n = len(d)
    a_ub = np.vstack([np.c_[-u, -np.ones(n), np.zeros(n)], np.c_[u, np.zeros(n), np.ones(n)]])
    b_ub = np.r_[-d, d]
    res = linprog([0, 0, 1, -1], A_ub=a_ub, b_ub=b_ub,
                  bounds=[(-1, 1), (-1, 1), (None, None), (None, None)], method="highs")
    assert res.status == 0
    # no improving step exists for the full linearised programme: first-order optimal
    assert abs(res.fun * 1e3 - fit.ront_um) < 1e-6
    assert np.max(np.abs(res.x[:2])) < 1e-7


# ------------------------------------------------------------------ MCCI / MICI

def _circumcircles(pts):
    tri = np.array(list(combinations(range(len(pts)), 3)))
    a, b, c = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
    d = 2 * (a[:, 0] * (b[:, 1] - c[:, 1]) + b[:, 0] * (c[:, 1] - a[:, 1])
             + c[:, 0] * (a[:, 1] - b[:, 1]))
    ok = np.abs(d) > 1e-12
    a, b, c, d = a[ok], b[ok], c[ok], d[ok]
    sa, sb, sc = (np.sum(v * v, axis=1) for v in (a, b, c))
    ux = (sa * (b[:, 1] - c[:, 1]) + sb * (c[:, 1] - a[:, 1]) + sc * (a[:, 1] - b[:, 1])) / d
    uy = (sa * (c[:, 0] - b[:, 0]) + sb * (a[:, 0] - c[:, 0]) + sc * (b[:, 0] - a[:, 0])) / d
    return np.c_[ux, uy]


@pytest.mark.parametrize("arc_deg", [360.0, 270.0])
def test_mcci_brute_force(arc_deg):
    pts = lobed(18, noise=4e-3, lobes=((2, 3e-3, 0.5),), arc_deg=arc_deg, seed=5)
    fit = fit_circle(pts, method="mcci")
    pairs = np.array(list(combinations(range(len(pts)), 2)))
    centres = np.vstack([0.5 * (pts[pairs[:, 0]] + pts[pairs[:, 1]]), _circumcircles(pts)])
    rmax = np.hypot(pts[None, :, 0] - centres[:, None, 0],
                    pts[None, :, 1] - centres[:, None, 1]).max(axis=1)
    k = int(np.argmin(rmax))
    # the smallest enclosing circle is one of these; exact to rounding
    assert abs(fit.radius_mm - rmax[k]) < 1e-9
    np.testing.assert_allclose(fit.center_mm, centres[k], atol=1e-6)


@pytest.mark.parametrize("arc_deg", [360.0, 270.0])
def test_mici_brute_force(arc_deg):
    from matplotlib.path import Path as MplPath
    from scipy.spatial import ConvexHull

    pts = lobed(18, noise=4e-3, lobes=((2, 3e-3, 0.5),), arc_deg=arc_deg, seed=6)
    fit = fit_circle(pts, method="mici")
    centres = _circumcircles(pts)
    d = np.hypot(pts[None, :, 0] - centres[:, None, 0], pts[None, :, 1] - centres[:, None, 1])
    rmin = d.min(axis=1)
    hull = MplPath(pts[ConvexHull(pts).vertices])
    inside = hull.contains_points(centres)
    # largest empty circle with its centre inside the hull: a circumcircle of 3 points
    best = float(rmin[inside].max())
    assert abs(fit.radius_mm - best) < 1e-9


# ------------------------------------------------------------------ invariants

@settings(max_examples=25, deadline=None)
@given(dx=st.floats(-500, 500), dy=st.floats(-500, 500), angle=st.floats(0, 2 * np.pi),
       method=st.sampled_from(METHODS))
def test_fit_invariant_under_rigid_motion(dx, dy, angle, method):
    pts = lobed(80, noise=2e-3, lobes=((2, 3e-3, 0.2), (4, 1e-3, 1.0)), seed=11)
    base = fit_circle(pts, method=method)
    rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    moved = fit_circle(pts @ rot.T + [dx, dy], method=method)
    # rounding at coordinates up to ~500 mm: 1e-9 mm on the radius, 1e-6 µm on RONt
    assert abs(moved.radius_mm - base.radius_mm) < 1e-9
    assert abs(moved.ront_um - base.ront_um) < 1e-5
    np.testing.assert_allclose(moved.center_mm, rot @ base.center_mm + [dx, dy], atol=1e-8)


def test_order_does_not_matter():
    pts = lobed(100, noise=2e-3, shuffle=False)
    rng = np.random.default_rng(3)
    for m in METHODS:
        a = fit_circle(pts, method=m)
        b = fit_circle(pts[rng.permutation(len(pts))], method=m)
        assert abs(a.ront_um - b.ront_um) < 1e-9


# ------------------------------------------------------------------ results and errors

def test_to_dict_keys():
    rc = reference_circles(lobed(50, noise=1e-3))
    d = rc.to_dict()
    assert set(d) == set(METHODS)
    for m in METHODS:
        assert {"center_mm", "radius_mm", "ront_um"} <= set(d[m])
        assert len(d[m]["center_mm"]) == 2
    assert {"ronp_um", "ronv_um", "ronq_um"} <= set(d["lsci"])
    assert "ronp_um" not in d["mzci"]


def test_errors():
    with pytest.raises(InputError, match="collinear"):
        fit_circle(np.c_[np.arange(10.0), 2 * np.arange(10.0)])
    with pytest.raises(InputError, match="fewer than 3 points"):
        fit_circle([[0, 0], [1, 1]])
    with pytest.raises(InputError, match=r"expected an \(N, 2\) array"):
        fit_circle(np.zeros((5, 3)))
    with pytest.raises(InputError, match="row 1 is not finite"):
        fit_circle([[0, 0], [np.nan, 1], [1, 0], [0, 1]])
    with pytest.raises(InputError, match="lsci, mzci, mici, mcci"):
        fit_circle(lobed(10), method="gauss")
    with pytest.raises(InputError, match="identical"):
        fit_circle(np.ones((5, 2)))


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(12, 200),
       arc=st.sampled_from([360.0, 300.0, 270.0, 200.0]),
       a2=st.floats(0, 5e-3), a3=st.floats(0, 5e-3), noise=st.floats(0, 3e-3))
def test_reference_circle_inequalities(seed, n, arc, a2, a3, noise):
    # definitions, independent of the solver: the MZCI zone is no wider than the zone
    # about any other centre; MCCI/MICI contain/exclude every point; MICI <= MCCI radius
    pts = lobed(n, lobes=((2, a2, 0.3), (3, a3, 1.1)), noise=noise, arc_deg=arc, seed=seed)
    rc = reference_circles(pts)
    for m in ("lsci", "mici", "mcci"):
        d = radial(pts, getattr(rc, m).center_mm)
        assert rc.mzci.ront_um <= (d.max() - d.min()) * 1e3 + 1e-6
        assert getattr(rc, m).ront_um == pytest.approx((d.max() - d.min()) * 1e3, abs=1e-6)
    assert radial(pts, rc.mcci.center_mm).max() <= rc.mcci.radius_mm + 1e-12
    assert radial(pts, rc.mici.center_mm).min() >= rc.mici.radius_mm - 1e-12
    if arc == 360.0:  # a closed profile: the inscribed circle lies inside the enclosing one
        assert rc.mici.radius_mm - 1e-9 <= rc.lsci.radius_mm <= rc.mcci.radius_mm + 1e-9
    # the MCCI is the smallest enclosing circle: no other centre gives a smaller one
    for m in ("lsci", "mzci", "mici"):
        assert radial(pts, getattr(rc, m).center_mm).max() >= rc.mcci.radius_mm - 1e-12
