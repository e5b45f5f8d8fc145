"""metro.compare.compare, metro.io.predicted and metro.report.compare_plots on synthetic
predicted paths.

The predicted paths are built in code: a reference (programmed) path and a "simulated"
contour with known deviations (a 2-lobe ellipse on a circle, a rounded corner). Measured
clouds are sampled from the simulated contour, moved by a known rigid transform and
given noise, so measured and predicted must agree to within what the noise and the
sampling allow.
"""

import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from metro.compare.compare import compare, evaluate_circle, identify_features, parse_feature
from metro.errors import InputError
from metro.io.predicted import COLUMNS, PredictedContour, read_predicted_csv

HEADER = ",".join(COLUMNS)


def _rot(deg):
    t = np.radians(deg)
    return np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])


def _synthetic(ellipse_um=20.0, axis_deg=45.0, radius_error_um=-8.0, rounding_mm=0.3):
    """Segments 0, 1: the L (0,0)->(20,0)->(20,20), 90 degree corner at (20, 0), the tool
    rounding it with an arc of ``rounding_mm``; segment 2: a full circle R 10 about
    (40, 10) (reached by a jump), the tool on an ellipse with a radius error."""
    step = 0.02
    s = np.arange(0, 20, step)
    ref = [np.c_[s, 0 * s], np.c_[20 + 0 * s, s]]
    pos0 = np.c_[s, 0 * s]
    pos1 = np.c_[20 + 0 * s, s]
    # round the corner: replace points within rr of the vertex by the arc tangent to both
    rr = rounding_mm
    c = np.array([20 - rr, rr])
    a = np.linspace(-np.pi / 2, 0, 40)
    arc = c + rr * np.c_[np.cos(a), np.sin(a)]
    pos0 = pos0[pos0[:, 0] <= 20 - rr]
    pos0 = np.r_[pos0, arc[: len(arc) // 2]]
    pos1 = pos1[pos1[:, 1] >= rr]
    pos1 = np.r_[arc[len(arc) // 2:], pos1]
    # equal counts per segment as the CSV has one reference and one position per row
    pos0 = pos0[np.linspace(0, len(pos0) - 1, len(s)).round().astype(int)]
    pos1 = pos1[np.linspace(0, len(pos1) - 1, len(s)).round().astype(int)]
    t = 2 * np.pi * np.arange(3000) / 3000
    ref_c = np.c_[40 + 10 * np.cos(t), 10 + 10 * np.sin(t)]
    rad = 10 + 1e-3 * (radius_error_um + ellipse_um * np.cos(2 * (t - np.radians(axis_deg))))
    pos_c = np.c_[40 + rad * np.cos(t), 10 + rad * np.sin(t)]
    refs = np.r_[ref[0], ref[1], ref_c]
    poss = np.r_[pos0, pos1, pos_c]
    seg = np.r_[np.zeros(len(s)), np.ones(len(s)), np.full(len(t), 2)].astype(int)
    n = len(refs)
    return PredictedContour(t_s=np.arange(n) * 1e-3, x_ref_mm=refs[:, 0], y_ref_mm=refs[:, 1],
                            x_mm=poss[:, 0], y_mm=poss[:, 1], segment=seg,
                            contour_error_um=np.zeros(n))


@pytest.fixture(scope="module")
def pred():
    return _synthetic()


def _with_rapid(pred):
    """The synthetic path with a rapid move (segment 2, 0.5 mm per sample, 15x the cutting
    step) from the end of the L to the circle's start, the circle renumbered 3."""
    a = pred.reference_mm()[pred.segment == 1][-1]
    b = pred.reference_mm()[pred.segment == 2][0]
    n = int(np.ceil(np.linalg.norm(b - a) / 0.5))
    rap = a + np.linspace(0, 1, n + 1)[1:-1, None] * (b - a)
    k = int(np.flatnonzero(pred.segment == 2)[0])
    ref = np.r_[pred.reference_mm()[:k], rap, pred.reference_mm()[k:]]
    pos = np.r_[pred.position_mm()[:k], rap, pred.position_mm()[k:]]
    seg = np.r_[pred.segment[:k], np.full(len(rap), 2), pred.segment[k:] + 1]
    return PredictedContour(t_s=np.arange(len(ref)) * 1e-3, x_ref_mm=ref[:, 0],
                            y_ref_mm=ref[:, 1], x_mm=pos[:, 0], y_mm=pos[:, 1], segment=seg,
                            contour_error_um=np.zeros(len(ref)))


def test_rapid_moves_are_no_features(pred):
    from metro.compare.compare import cut_mask, rapid_segments

    wr = _with_rapid(pred)
    assert rapid_segments(wr) == [2] and rapid_segments(pred) == []
    assert not np.any(cut_mask(wr)[wr.segment == 2])
    feats = identify_features(wr)
    assert [f.kind for f in feats] == ["circle", "corner", "straight", "straight"]
    assert feats[0].segments == (3,)
    # measured points along the rapid's line (not a cut edge) are no match for the
    # alignment: the rapid is no target, so they are far from it and trimmed
    on_rapid = wr.reference_mm()[wr.segment == 2][5:25]
    meas = np.r_[wr.position_mm()[wr.segment != 2][::5], on_rapid]
    cmp = compare(meas, wr)
    assert cmp.alignment.n_used <= len(meas) - len(on_rapid)
    assert np.linalg.norm(cmp.alignment.translation_mm) < 1e-3


# ----------------------------------------------------------------------------- reader

def test_round_trip_through_the_writer(tmp_path, pred):
    from metro.io.predicted import write_predicted_csv

    path = tmp_path / "predicted.csv"
    write_predicted_csv(path, PredictedContour(
        t_s=pred.t_s, x_ref_mm=pred.x_ref_mm, y_ref_mm=pred.y_ref_mm, x_mm=pred.x_mm,
        y_mm=pred.y_mm, segment=pred.segment, contour_error_um=pred.contour_error_um + 0.25,
        cut=pred.segment != 2))
    back = read_predicted_csv(path)
    # the writer prints positions with %.9f mm: equal to 0.5e-9 mm
    np.testing.assert_allclose(back.position_mm(), pred.position_mm(), atol=6e-10)
    np.testing.assert_allclose(back.reference_mm(), pred.reference_mm(), atol=6e-10)
    np.testing.assert_array_equal(back.segment, pred.segment)
    np.testing.assert_allclose(back.contour_error_um, 0.25, atol=1e-6)
    assert back.segments().tolist() == [0, 1, 2] and back.source == str(path)
    assert back.cut.tolist() == (pred.segment != 2).tolist()


@pytest.mark.parametrize("text, message", [
    ("", "line 1: expected the predicted.csv header"),
    ("t,x,y\n0,0,0\n", "line 1: expected the predicted.csv header t,x_ref,y_ref,x,y"),
    (HEADER + "\n0,0,0,0,0,0,0,1\n0,0,0,0,0,0,0\n", "line 3: expected 8 numbers"),
    (HEADER[:-4] + "\n0,0,0,0,0,0,0\n0,0,0,0,0,0,0,1\n", "line 3: expected 7 numbers"),
    (HEADER + "\n0,0,0,0,0,1.5,0,1\n", "line 2: segment must be a non-negative integer"),
    (HEADER + "\n0,0,nan,0,0,0,0,1\n", "line 2: values must be finite"),
    (HEADER + "\n\n", "no samples after the header"),
])
def test_reader_errors_name_the_line(text, message):
    with pytest.raises(InputError, match=message):
        read_predicted_csv(io.StringIO(text))


_finite = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)


@settings(max_examples=30, deadline=None)
@given(rows=st.lists(st.tuples(_finite, _finite, _finite, _finite, _finite,
                               st.integers(0, 10_000), _finite, st.integers(0, 1)),
                     min_size=1, max_size=20),
       spaces=st.booleans())
def test_reader_round_trips_any_numbers(rows, spaces):
    sep = ", " if spaces else ","
    text = HEADER.replace(",", sep) + "\n" + "".join(
        sep.join(repr(float(v)) if i not in (5, 7) else str(v) for i, v in enumerate(r)) + "\n"
        for r in rows)
    p = read_predicted_csv(io.StringIO(text))
    data = np.array(rows, dtype=float)
    np.testing.assert_array_equal(p.t_s, data[:, 0])
    np.testing.assert_array_equal(p.position_mm(), data[:, 3:5])
    np.testing.assert_array_equal(p.segment, data[:, 5].astype(int))
    np.testing.assert_array_equal(p.contour_error_um, data[:, 6])
    np.testing.assert_array_equal(p.cut, data[:, 7] == 1)


def test_reader_missing_file(tmp_path):
    with pytest.raises(InputError, match="cannot read"):
        read_predicted_csv(tmp_path / "nope.csv")


# ----------------------------------------------------------------------------- features

def test_identify_features(pred):
    feats = identify_features(pred)
    kinds = [f.kind for f in feats]
    assert kinds == ["circle", "corner", "straight", "straight"]
    circle, corner = feats[0], feats[1]
    np.testing.assert_allclose(circle.center_mm, [40, 10], atol=1e-9)
    assert circle.radius_mm == pytest.approx(10, abs=1e-9) and circle.segments == (2,)
    # the vertex: intersection of the two fitted reference lines, exact here
    np.testing.assert_allclose(corner.vertex_mm, [20, 0], atol=1e-9)
    assert corner.segments == (0, 1)



def _sampled_program(moves, step_mm=2000 / 60 * 1e-3, rapid_step_mm=0.5):
    """A predicted path sampled like feeddrive's: ``moves`` is a list of (kind, polyline)
    (``"cut"`` or ``"rapid"``), one segment per polyline leg; the reference advances
    ``step_mm`` per sample (2000 mm/min at 1 ms: 33 µm) along the legs, so a programmed
    vertex falls between two samples, 0 to 33 µm from each, as in G64 (no stop)."""
    refs, segs, seg = [], [], 0
    for kind, poly in moves:
        poly = np.asarray(poly, dtype=float)
        h = rapid_step_mm if kind == "rapid" else step_mm
        legs = np.linalg.norm(np.diff(poly, axis=0), axis=1)
        at = np.r_[0, np.cumsum(legs)]
        s = np.arange(0.3 * h, at[-1], h)          # not starting on a vertex
        k = np.minimum(np.searchsorted(at, s, side="right") - 1, len(legs) - 1)
        f = (s - at[k]) / legs[k]
        refs.append(poly[k] + f[:, None] * (poly[k + 1] - poly[k]))
        segs.append(seg + k)
        seg += len(legs)
    ref, sg = np.concatenate(refs), np.concatenate(segs)
    n = len(ref)
    return PredictedContour(t_s=np.arange(n) * 1e-3, x_ref_mm=ref[:, 0], y_ref_mm=ref[:, 1],
                            x_mm=ref[:, 0], y_mm=ref[:, 1], segment=sg,
                            contour_error_um=np.zeros(n))


# testpart1.nc's outer contour (N310-N440): a lead-in from the scrap onto the middle of the
# top edge at (50, 85), the 130 x 85 contour with the 15 x 15 notch cut in G64 (no stop),
# back to (50, 85) and a 45 degree lead-out
OUTER = [("rapid", [(0, 0), (50, 90)]),
         ("cut", [(50, 90), (50, 85), (115, 85), (115, 70), (130, 70), (130, 0), (0, 0),
                  (0, 85), (50, 85), (53, 88)]),
         ("rapid", [(53, 88), (140, 100)])]
OUTER_CORNERS = [(115, 85), (115, 70), (130, 70), (130, 0), (0, 0), (0, 85)]


def test_corners_of_a_continuous_contour_with_lead_in_and_out():
    p = _sampled_program(OUTER)
    corners = [f for f in identify_features(p) if f.kind == "corner"]
    # every programmed vertex of the part, exactly (the fitted reference lines meet there);
    # not the T-junctions at (50, 85), where the top edge runs straight through
    np.testing.assert_allclose([c.vertex_mm for c in corners], OUTER_CORNERS, atol=1e-6)
    assert [c.segments for c in corners] == [(2, 3), (3, 4), (4, 5), (5, 6), (6, 7), (7, 8)]
    for c in corners:
        assert c.leg_length_mm == 10.0
        d = np.linalg.norm(p.reference_mm()[c.rows] - c.vertex_mm, axis=1)
        assert d.max() <= 10.0 and len(c.rows) > 2 * 9.9 / (2000 / 60 * 1e-3)


def test_corners_of_a_hole_with_a_lead_in_and_a_contour_closing_on_a_corner():
    # testpart1's square hole (N190-N290): pierced at the centre, a lead-in onto the top
    # edge's middle; then a square cut from its corner (0, 0), closing on that corner
    hole = [("rapid", [(0, 0), (87.5, 57.5)]),
            ("cut", [(87.5, 57.5), (87.5, 65), (80, 65), (80, 50), (95, 50), (95, 65),
                     (87.5, 65)]),
            ("rapid", [(87.5, 65), (0, -20)]),
            ("cut", [(0, -20), (20, -20), (20, -40), (0, -40), (0, -20)])]
    corners = [f for f in identify_features(_sampled_program(hole)) if f.kind == "corner"]
    np.testing.assert_allclose([c.vertex_mm for c in corners],
                               [(80, 65), (80, 50), (95, 50), (95, 65),
                                (20, -20), (20, -40), (0, -40), (0, -20)], atol=1e-6)
    assert corners[-1].segments == (11, 8)           # the closing corner: last leg, first

def test_parse_feature():
    assert parse_feature("circle:D44") == {"kind": "circle", "diameter_mm": 44.0,
                                           "center_mm": None}
    assert parse_feature("corner:20,0:inner")["corner_kind"] == "inner"
    for bad, msg in (("circle:44x", "circle:D<diameter>"), ("corner:1", "corner:X,Y"),
                     ("hole:D4", "expected circle:")):
        with pytest.raises(InputError, match=msg):
            parse_feature(bad)


def test_evaluate_circle_known_ellipse():
    # closed form: r = R + e + a cos 2(t - phi) -> radius error e, 2-UPR amplitude a at
    # phi, RONt = 2a (LSCI and MZCI coincide for a pure ellipse, 720 even samples)
    t = 2 * np.pi * np.arange(720) / 720
    r = 30 + 1e-3 * (-4 + 7 * np.cos(2 * (t - np.radians(120))))
    e = evaluate_circle(np.c_[1 + r * np.cos(t), 2 + r * np.sin(t)], nominal_radius_mm=30)
    assert e.radius_error_um == pytest.approx(-4, abs=1e-6)
    assert e.ellipse_amplitude_um == pytest.approx(7, abs=1e-6)
    assert e.ellipse_major_axis_deg == pytest.approx(120, abs=1e-6)
    assert e.ront_um == pytest.approx(14, abs=1e-3)
    assert e.ront_mzci_um == pytest.approx(14, abs=1e-3)


# ----------------------------------------------------------------------------- compare

def _measured_from(pred, rot_deg, shift, noise_um, seed=1234, every=7):
    rng = np.random.default_rng(seed)
    pts = pred.position_mm()[::every]
    pts = pts[np.r_[True, np.any(np.diff(pts, axis=0) != 0, axis=1)]]
    return (pts - shift) @ _rot(rot_deg) + rng.normal(0, noise_um * 1e-3, pts.shape)


def test_alignment_recovers_the_transform(pred):
    meas = _measured_from(pred, 2.0, np.array([0.4, -0.3]), noise_um=0.5)
    cmp = compare(meas, pred, align_to="predicted")
    a = cmp.alignment
    # 0.5 µm noise on ~1300 points: standard errors ~0.02 µm and ~1e-4 deg; 10x margin
    assert a.rotation_determined
    assert a.rotation_deg == pytest.approx(2.0, abs=1e-3)
    np.testing.assert_allclose(a.translation_mm, [0.4, -0.3], atol=2e-4)
    assert a.rms_um == pytest.approx(0.5, rel=0.25)


@pytest.mark.parametrize("align_to", ["predicted", "reference"])
def test_measured_sampled_from_predicted_agrees(pred, align_to):
    """Aligned to the simulated contour, or (default) both aligned to the programmed path
    (the simulated contour by its own best fit, as a measured part would be)."""
    meas = _measured_from(pred, 2.0, np.array([0.4, -0.3]), noise_um=0.2)
    cmp = compare(meas, pred, align_to=align_to)
    assert (cmp.predicted_alignment is None) == (align_to == "predicted")
    by_kind = {}
    for fc in cmp.features:
        by_kind.setdefault(fc.feature.kind, fc)
    c = by_kind["circle"]
    # the predicted contour's own numbers are the construction's (exact up to sampling)
    assert c.predicted.radius_error_um == pytest.approx(-8.0, abs=0.01)
    assert c.predicted.ellipse_amplitude_um == pytest.approx(20.0, abs=0.01)
    assert c.predicted.ellipse_major_axis_deg == pytest.approx(45.0, abs=0.01)
    # measured: every 7th point + 0.2 µm noise -> equal within a few noise sigmas
    assert c.measured.radius_error_um == pytest.approx(c.predicted.radius_error_um, abs=0.1)
    assert c.measured.ellipse_amplitude_um == pytest.approx(20.0, abs=0.1)
    assert c.measured.ellipse_major_axis_deg == pytest.approx(45.0, abs=0.3)
    assert c.measured.ront_um == pytest.approx(c.predicted.ront_um, abs=1.5)
    k = by_kind["corner"]
    # the rounding arc crosses the bisector rr (sqrt 2 - 1) = 124.3 µm into the wedge
    assert k.predicted.corner_deviation_um == pytest.approx(300 * (np.sqrt(2) - 1), abs=2.0)
    # measured: every 7th point, ~16 degrees of the 0.3 mm arc between points; the
    # polyline's chord lies up to r (1 - cos 8 deg) = 2.9 µm inside the arc
    assert k.measured.corner_deviation_um == pytest.approx(k.predicted.corner_deviation_um,
                                                           abs=3.0)
    d = c.difference()
    assert abs(d["ellipse_amplitude_um"]) < 0.1
    doc = cmp.to_dict()
    f0 = doc["features"][0]
    assert set(f0["measured"]["ellipse"]) == {"major_axis_deg", "amplitude_um"}
    assert {"rotation_deg", "translation_mm", "rms_um", "method"} <= set(doc["alignment"])
    assert "corner_deviation_um" in doc["features"][1]["measured"]


def test_default_alignment_to_the_reference_keeps_the_ellipse(pred):
    """Circle only: best fit to the reference path holds the rotation, so a measured
    ellipse keeps its direction (a fit to the predicted contour could turn it)."""
    rows = pred.segment == 2
    sub = PredictedContour(t_s=pred.t_s[rows], x_ref_mm=pred.x_ref_mm[rows],
                           y_ref_mm=pred.y_ref_mm[rows], x_mm=pred.x_mm[rows],
                           y_mm=pred.y_mm[rows], segment=pred.segment[rows],
                           contour_error_um=pred.contour_error_um[rows])
    t = 2 * np.pi * np.arange(360) / 360
    r = 10 + 1e-3 * (5 + 3 * np.cos(2 * (t - np.radians(135))))
    meas = np.c_[40.05 + r * np.cos(t), 9.98 + r * np.sin(t)]
    cmp = compare(meas, sub)
    assert not cmp.alignment.rotation_determined and cmp.alignment.rotation_deg == 0
    np.testing.assert_allclose(cmp.alignment.translation_mm, [-0.05, 0.02], atol=1e-6)
    m = cmp.features[0].measured
    assert m.ellipse_major_axis_deg == pytest.approx(135, abs=1e-3)
    assert m.ellipse_amplitude_um == pytest.approx(3, abs=1e-3)
    assert m.radius_error_um == pytest.approx(5, abs=1e-3)


def test_nominal_alignment_and_named_features(pred):
    meas = pred.position_mm()[::5]
    cmp = compare(meas, pred, align="nominal", features=["circle:D20@40,10", "corner:20,0"])
    assert [f.feature.kind for f in cmp.features] == ["circle", "corner"]
    assert cmp.alignment.translation_mm.tolist() == [0.0, 0.0]
    c = cmp.features[0]
    assert c.measured.radius_error_um == pytest.approx(-8.0, abs=0.01)
    cmp2 = compare(meas, pred, align="nominal", features=["circle:D20"])
    np.testing.assert_allclose(cmp2.features[0].feature.center_mm, [40, 10], atol=1e-9)


def test_compare_errors(pred):
    with pytest.raises(InputError, match="no circle of about that diameter"):
        compare(pred.position_mm(), pred, features=["circle:D30"])
    with pytest.raises(InputError, match="does not pass within"):
        compare(pred.position_mm(), pred, features=["corner:5,5"])
    with pytest.raises(InputError, match="reference, predicted"):
        compare(pred.position_mm(), pred, align_to="model")
    far = np.c_[np.linspace(100, 110, 50), np.full(50, 100.0)]
    with pytest.raises(InputError, match="is it the same part"):
        compare(far, pred, align="nominal")


def test_unmeasured_feature_is_reported_not_failed(pred):
    meas = pred.position_mm()[pred.segment == 2][::4]       # only the circle was measured
    cmp = compare(meas, pred, align="nominal")
    notes = {fc.feature.kind: fc for fc in cmp.features}
    assert notes["corner"].measured is None and "not measured" in notes["corner"].note
    assert notes["corner"].predicted is not None and notes["circle"].measured is not None


# ----------------------------------------------------------------------------- plots

def test_plots_carry_the_data(pred):
    from metro.report.compare_plots import (
        plot_compare_feature,
        plot_compare_overlay,
        plot_compare_polar,
    )

    meas = pred.position_mm()[::5]
    cmp = compare(meas, pred, align="nominal")
    ax = plot_compare_overlay(cmp, magnification=10)
    labels = [line.get_label() for line in ax.get_lines()]
    assert labels == ["reference", "predicted", "measured"]
    # magnified: a circle point 8 µm - 20 µm cos... off the reference is drawn 10x as far
    pm = np.c_[ax.get_lines()[1].get_xdata(), ax.get_lines()[1].get_ydata()]
    k = len(pm) - 3000                               # first circle sample (t = 0)
    assert pm[k, 0] - 50 == pytest.approx(10 * 1e-3 * (-8 + 20 * np.cos(np.pi / 2)), abs=1e-6)
    circle = next(fc for fc in cmp.features if fc.feature.kind == "circle")
    pax = plot_compare_polar(circle)
    lines = pax.get_lines()
    assert [ln.get_label().split(":")[0] for ln in lines] == ["predicted", "measured"]
    np.testing.assert_allclose(np.sort(lines[0].get_ydata()[:-1]),
                               np.sort(circle.predicted.deviation_mm * 1e3))
    fax = plot_compare_feature(cmp, 1, magnification=10)
    assert fax.get_xlim()[0] < 20 < fax.get_xlim()[1]
    with pytest.raises(InputError, match="not a circle"):
        plot_compare_polar(cmp.features[1])


def test_overlay_leaves_rapid_moves_out_of_the_magnified_drawing(pred):
    from metro.compare.compare import cut_mask
    from metro.report.compare_plots import plot_compare_feature, plot_compare_overlay

    wr = _with_rapid(pred)
    # the servo lags 0.3 mm off the rapid's line (its rate, 15x the cut's): magnified 10x,
    # the old overlay drew that 3 mm off, a stroke across the plot
    fast = wr.segment == 2
    pos = wr.position_mm().copy()
    pos[fast] += [0.0, 0.3]
    wr = PredictedContour(t_s=wr.t_s, x_ref_mm=wr.x_ref_mm, y_ref_mm=wr.y_ref_mm,
                          x_mm=pos[:, 0], y_mm=pos[:, 1], segment=wr.segment,
                          contour_error_um=wr.contour_error_um)
    cut = cut_mask(wr)
    cmp = compare(wr.position_mm()[cut][::5], wr, align="nominal")
    for ax in (plot_compare_overlay(cmp, magnification=10),
               plot_compare_feature(cmp, 1, magnification=10)):
        lines = ax.get_lines()
        assert [ln.get_label() for ln in lines] == ["reference", "predicted", "measured",
                                                    "rapid moves"]
        xy = [np.c_[ln.get_xdata(), ln.get_ydata()] for ln in lines]
        # the predicted line: the cut samples only, split (a NaN row) where the rapid was
        finite = xy[1][np.all(np.isfinite(xy[1]), axis=1)]
        assert len(finite) == int(np.sum(cut)) and len(xy[1]) == len(finite) + 1
        # no magnified point farther from the cut reference than 10 x the cut's largest
        # deviation (the L's rounding: 0.3 mm (sqrt 2 - 1) = 0.124 mm at the corner)
        ref = wr.reference_mm()[cut]
        d = np.min(np.linalg.norm(finite[::25, None] - ref[None], axis=2), axis=1)
        assert d.max() <= 10 * 0.3 * (np.sqrt(2) - 1) + 0.01
        # the rapid: its reference, unmagnified, thin and dotted
        np.testing.assert_allclose(xy[3], wr.reference_mm()[fast], atol=0)
        assert lines[3].get_linestyle() == ":" and lines[3].get_linewidth() < 0.8
