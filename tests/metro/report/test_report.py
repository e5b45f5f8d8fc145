"""evaluate_circle end to end on synthetic holes with known answers; Markdown, JSON
contract keys, plots (artist data, Agg)."""

import json

import numpy as np
import pytest

from metro.errors import InputError
from metro.evaluate.roundness import parse_nominal
from metro.output import json_document
from metro.report.document import markdown_report, report_document
from metro.report.plots import (
    auto_magnification,
    plot_harmonics,
    plot_polar_deviation,
    plot_quadrant,
    reference_circle_deviation_mm,
)
from metro.report.report import evaluate_circle


def hole(n=720, *, radius=22.004, center=(10.0, 5.0), a2=0.003, noise=0.0, seed=1234):
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = radius + a2 * np.cos(2 * (t - np.pi / 4)) + noise * rng.standard_normal(n)
    return np.c_[center[0] + r * np.cos(t), center[1] + r * np.sin(t)]


def test_known_hole_end_to_end():
    ev = evaluate_circle(hole(), nominal=parse_nominal("D44@10.001,5"), tolerance_um=20,
                         direction="ccw", feed_mm_min=2000)
    # exact model: LSCI radius 22.004 (the 2-lobe averages out), D error 8 µm, offset 1 µm
    assert ev.comparison.diameter_error_um == pytest.approx(8.0, abs=1e-6)
    assert ev.comparison.center_offset_um == pytest.approx(1.0, abs=1e-6)
    # a pure 2-lobe of amplitude 3 µm: RONt 6 µm about LSCI, MZCI and MCCI (symmetric)
    for m in ("lsci", "mzci", "mcci"):
        assert getattr(ev.circles, m).ront_um == pytest.approx(6.0, abs=1e-6)
    # the MICI touches the two minor vertices, where the profile is flatter than the
    # circle: between samples 0.5 degrees apart its centre can slide along the major axis
    # for a radius gain of 1e-10 mm; radius R - a exact, RONt within 0.1 µm of 6
    assert ev.circles.mici.radius_mm == pytest.approx(22.001, abs=1e-9)
    assert ev.circles.mici.ront_um == pytest.approx(6.0, abs=0.1)
    assert ev.harmonics.amplitude(2) == pytest.approx(3.0, abs=1e-9)
    kinds = [d.kind for d in ev.diagnosis]
    assert kinds == ["servo_mismatch_or_squareness", "centre_offset"]
    servo = ev.diagnosis[0]
    # major axis at 45 degrees, CCW: X lags; dt = 2 a / v = 2 * 3e-3 mm / (2000/60 mm/s)
    assert servo.details["lagging_axis"] == "X"
    assert servo.size == pytest.approx(2 * 3e-3 / (2000 / 60) * 1e3, rel=1e-9)
    assert ev.ok and [c.name for c in ev.checks] == ["roundness", "profile"]
    # profile about the nominal centre, to first order in the 1 µm offset (-x):
    # 4 µm radial + 3 µm lobe - 1 µm cos(angle); second-order terms are 1e-8 µm
    th = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    expected = np.max(4 + 3 * np.cos(2 * (th - np.pi / 4)) - np.cos(th))
    assert ev.checks[1].value_um == pytest.approx(expected, abs=1e-3)


def test_tolerance_exceeded():
    ev = evaluate_circle(hole(), nominal=parse_nominal("D44"), tolerance_um=5)
    assert not ev.ok
    assert [c.ok for c in ev.checks] == [False, False]


def test_filter_removes_high_harmonics():
    t = np.linspace(0, 2 * np.pi, 1024, endpoint=False)
    r = 22 + 0.002 * np.cos(3 * t) + 0.002 * np.cos(200 * t)
    pts = np.c_[r * np.cos(t), r * np.sin(t)]
    raw = evaluate_circle(pts)
    filt = evaluate_circle(pts, filter_upr=50)
    assert raw.circles.mzci.ront_um > 7.5  # both components, close to 2 x 4 µm
    # 50 UPR: 3 UPR keeps 2^-(3/50)^2 = 99.75 %, 200 UPR keeps 2^-16: RONt ~ 4 µm
    expected = 2 * 2.0 * 2.0 ** -((3 / 50) ** 2)
    assert filt.circles.mzci.ront_um == pytest.approx(expected, abs=0.01)
    assert "Gaussian filter 50 UPR" in filt.evaluation_text
    assert filt.to_dict()["evaluation"]["filter_upr"] == 50


def test_spline_points_given():
    pts = hole(200)
    ev = evaluate_circle(pts, on="spline", spline_points=hole(2000))
    assert ev.evaluated_on == "spline" and ev.n_points == 2000 and ev.n_points_measured == 200
    assert "smoothing spline" in ev.evaluation_text


def test_json_contract_keys():
    ev = evaluate_circle(hole(noise=2e-4), nominal=parse_nominal("D44"))
    doc = json.loads(json_document(report_document([ev], input_block={"n_points": 720,
                                                                     "format": "csv",
                                                                     "skipped": []}),
                                   schema="metro.report/1", units={}))
    assert doc["input"] == {"n_points": 720, "format": "csv", "skipped": []}
    f = doc["features"][0]
    assert f["kind"] == "circle"
    for m in ("lsci", "mzci", "mici", "mcci"):
        assert len(f[m]["center_mm"]) == 2
        assert isinstance(f[m]["radius_mm"], float) and isinstance(f[m]["ront_um"], float)
    assert {"ronp_um", "ronv_um", "ronq_um"} <= set(f["lsci"])
    assert isinstance(f["diameter_error_um"], float) and f["center_offset_um"] == 0.0
    assert len(f["quadrants"]) == 4 and {"max_um", "min_um"} <= set(f["quadrants"][0])
    assert set(f["harmonics"][0]) == {"upr", "amplitude_um", "phase_deg"}
    assert [h["upr"] for h in f["harmonics"]] == list(range(1, 51))
    assert all({"kind", "size", "unit", "evidence"} <= set(d) for d in f["diagnosis"])
    # the radial deviation profile over the angle, about the reference the quadrants use
    prof = f["profile"]
    assert len(prof["angle_deg"]) == len(prof["deviation_um"]) == 720
    assert prof["angle_deg"] == sorted(prof["angle_deg"])
    assert max(prof["deviation_um"]) == pytest.approx(f["quadrants"][0]["max_um"], abs=1.0)


def test_markdown_mentions_everything():
    ev = evaluate_circle(hole(noise=2e-4), nominal=parse_nominal("D44"), tolerance_um=20)
    md = markdown_report([ev], input_block={"source": "h.csv", "format": "csv",
                                            "n_points": 720, "units": "mm", "skipped": []},
                         plots={"circle 1": {"polar": "circle1-polar.png"}})
    for text in ("MZCI (minimum zone)", "RONq", "Diameter error +8.0", "| IV (270-360°)",
                 "servo_mismatch_or_squareness", "Verdict: **pass**", "(circle1-polar.png)",
                 "evaluated on the measured points (720 points), no filter"):
        assert text in md


def test_filter_refuses_partial_arc():
    t = np.linspace(0, 1.5 * np.pi, 300)
    with pytest.raises(InputError, match="needs a closed profile, but the points cover only 270"):
        evaluate_circle(np.c_[22 * np.cos(t), 22 * np.sin(t)], filter_upr=50)


def test_options_rejected():
    with pytest.raises(InputError, match="points, spline"):
        evaluate_circle(hole(), on="mesh")
    with pytest.raises(InputError, match="ccw, cw"):
        evaluate_circle(hole(), direction="up")
    with pytest.raises(InputError, match="positive number of µm"):
        evaluate_circle(hole(), tolerance_um=-3)
    with pytest.raises(InputError, match="reverse points need the direction"):
        evaluate_circle(hole(), reverse_points=hole())


def test_reference_circle_deviation_exact():
    # a circle of radius 22 centred (0.01, 0) seen from the origin: at 0 degrees 22.01,
    # at 180 degrees 21.99, at 90 degrees sqrt(22^2 - 0.01^2)
    dev = reference_circle_deviation_mm([0.01, 0], 22.0, np.radians([0, 90, 180]),
                                        origin_mm=[0, 0], base_radius_mm=22.0)
    np.testing.assert_allclose(dev, [0.01, np.sqrt(22**2 - 1e-4) - 22, -0.01], atol=1e-12)


def test_plots_artist_data():
    ev = evaluate_circle(hole(), nominal=parse_nominal("D44@10,5"), tolerance_um=20)
    ax = plot_polar_deviation(ev, magnification=500)
    assert "magnified ×500" in ax.get_title()
    measured = next(line for line in ax.get_lines() if line.get_label() == "measured")
    x, y = measured.get_data()
    # plotted radius = 22 + 500 * deviation from the nominal circle (about the nominal centre)
    dev = ev.profile.deviation_mm
    np.testing.assert_allclose(np.hypot(x, y)[:-1], 22 + 500 * dev, atol=1e-9)
    labels = {line.get_label() for line in ax.get_lines()}
    assert {"LSCI", "MZCI", "MICI", "MCCI", "measured"} <= labels
    assert ax.get_aspect() == 1.0
    q = plot_quadrant(ev, 2)
    xq, yq = q.get_lines()[0].get_data()
    assert xq.min() >= 90 and xq.max() < 180 and q.get_ylabel() == "deviation [µm]"
    h = plot_harmonics(ev)
    heights = [p.get_height() for p in h.patches]
    assert heights[1] == pytest.approx(3.0, abs=1e-9)
    assert auto_magnification(0.01, 22) == 200.0
    with pytest.raises(InputError, match="1, 2, 3, 4"):
        plot_quadrant(ev, 5)


def test_corner_feature_and_plot():
    from metro.report.report import measure_corners

    s = np.arange(0.0, 8.0, 0.05)
    leg1 = np.c_[30 + s[::-1], np.full(s.size, 20.0)]
    leg2 = np.c_[np.full(s.size - 1, 30.0), 20 + s[1:]]
    pts = np.vstack([leg1, leg2])
    (feat,) = measure_corners(pts, ["30,20:inner"])
    d = feat.to_dict()
    assert d["kind"] == "corner" and d["label"] == "corner 1"
    assert d["bisector_deviation_um"] == pytest.approx(0.0, abs=1e-6)  # a sharp corner
    ax = feat.plot()
    assert ax.get_aspect() == 1.0 and "angle 90.00°" in ax.get_title()
    circle = next(line for line in ax.get_lines() if line.get_label().startswith("D4 circle"))
    x, y = circle.get_data()
    # D4 circle tangent to both legs of the sharp corner: centre (32, 22), radius 2
    np.testing.assert_allclose(np.hypot(x - 32, y - 22), 2.0, atol=1e-6)
    md = markdown_report([feat])
    assert "| rounding radius [mm] | 0.0000 |" in md
