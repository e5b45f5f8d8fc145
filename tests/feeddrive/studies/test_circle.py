"""Tests of the circle study (feeddrive.studies.circle) and ``feeddrive study circle``.

References: the ideal (linear) sampled-data loop's gain at the circle frequency computed
independently with python-control (zero-order-hold discretisation, unity feedback);
the continuous loop with a Ts/2 dead time; the first-order ellipse formula
(v/2)|1/Kvx - 1/Kvy| on the 45/135 degree diagonals.
"""

from __future__ import annotations

import io
import json
import math

import control as ct
import numpy as np
import pytest
from click.testing import CliRunner

from feeddrive.cli import cli
from feeddrive.drive.simulate import drives_from_machine
from feeddrive.errors import InputError
from feeddrive.machine.params import load_machine
from feeddrive.studies.circle import CircleSettings, circle_study, ellipse_fit
from metro.io.predicted import read_predicted_csv as read_predicted

KP = 2730.7
R, F = 30.0, 2000.0


@pytest.fixture(scope="module")
def machine():
    return load_machine("mazak-stx48")


@pytest.fixture(scope="module")
def equal():
    # equal axes: under the total inertia (the default) Y's heavier table (600 kg, an
    # ASSUMPTION of the preset) gives it a larger Jt and tau (6.71 ms vs 6.13 ms); with X's
    # mass the two axes are the same loop, the closed forms of one axis below apply to both
    return load_machine("mazak-stx48", overrides=("y.load.mass_kg=400",))


@pytest.fixture(scope="module")
def ideal_equal(equal):
    return circle_study(equal, CircleSettings(kp=KP, ideal=True))


def control_gain(machine, kp, inertia="total"):
    """|T(e^{jwTs})| of the P loop with a ZOH plant Kg K1 / (s (1 + tau s)) (python-control)."""
    d = drives_from_machine(machine, axes=("x",), kp=kp, inertia=inertia, duty="cutting")
    ts = machine.cnc.ts_s
    plant = ct.tf([float(d.kg_m_per_rad[0, 0] * d.k1_rad_per_v_s[0, 0])],
                  [float(d.tau_s[0, 0]), 1.0, 0.0])
    loop = ct.feedback(float(d.kp_v_per_m[0, 0]) * ct.sample_system(plant, ts, method="zoh"))
    w = F / 60 / R
    return abs(complex(loop(np.exp(1j * w * ts)))), d


def test_ideal_radius_loss_matches_sampled_data_closed_form(equal, ideal_equal):
    machine = equal
    gain, d = control_gain(machine, KP)
    expected_um = -R * (1 - gain) * 1000
    doc = ideal_equal.to_dict()
    # issue 4: within 0.1 % (the ideal simulation is the same linear loop: ~1e-6 here)
    assert doc["radial_error_um"]["mean"] == pytest.approx(expected_um, rel=1e-3)
    assert doc["radial_error_um"]["max"] - doc["radial_error_um"]["min"] < 0.01  # a circle
    # the digital loop acts as the continuous one with a dead time of Ts/2
    kv, tau, ts = float(d.kv_per_s[0, 0]), float(d.tau_s[0, 0]), machine.cnc.ts_s
    s = 1j * F / 60 / R
    lp = kv * np.exp(-s * ts / 2) / (s * (1 + tau * s))
    assert doc["radial_error_um"]["mean"] == pytest.approx(-R * (1 - abs(lp / (1 + lp))) * 1e3,
                                                           rel=1e-3)
    assert doc["kv_per_s"]["x"] == pytest.approx(43.67, abs=0.01)  # docs/thesis.md: Kv = 43.67 1/s
    # the default is the total inertia: the thesis's tau 3.0009 ms (docs/thesis.md) x Jt / J
    assert doc["tau_s"]["x"] == pytest.approx(3.0009e-3 * 53.0884e-4 / 26e-4, rel=1e-4)
    # contour error of a ccw circle: + left = + for a radius loss
    assert doc["contour_error_um"]["max_abs"] == pytest.approx(-doc["radial_error_um"]["min"],
                                                               rel=1e-9)
    # following error: the lag v/Kv of a P loop
    assert doc["following_error_um"]["x_max"] == pytest.approx(F / 60 / kv * 1e3, rel=0.01)
    assert doc["ellipse"]["amplitude_um"] < 1e-3  # equal axes: no 2-lobe term


def test_thesis_radius_loss_under_its_assumption(machine):
    # the thesis's assumption (tau = 3.0 ms, rotor inertia only), explicitly: the independent
    # review's 6.74058 µm (issue 15) and python-control's ZOH loop of the same tau
    gain, d = control_gain(machine, KP, inertia="motor")
    assert float(d.tau_s[0, 0]) == pytest.approx(3.0009e-3, rel=1e-4)  # docs/thesis.md
    doc = circle_study(machine, CircleSettings(kp=KP, ideal=True, inertia="motor")).to_dict()
    assert doc["radial_error_um"]["mean"] == pytest.approx(-R * (1 - gain) * 1000, rel=1e-3)
    assert doc["radial_error_um"]["mean"] == pytest.approx(-6.74058, abs=5e-3)
    assert doc["tau_s"]["x"] == pytest.approx(3.0009e-3, rel=1e-4)


@pytest.mark.parametrize("direction, axis_deg", [("ccw", 45.0), ("cw", 135.0)])
def test_unequal_gains_give_ellipse_on_diagonal(machine, direction, axis_deg):
    study = circle_study(machine, CircleSettings(kp=KP, kpy=1.5 * KP, ideal=True,
                                                 direction=direction))
    doc = study.to_dict()
    kvx, kvy = doc["kv_per_s"]["x"], doc["kv_per_s"]["y"]
    assert kvy == pytest.approx(1.5 * kvx, rel=1e-12)
    assert doc["ellipse"]["major_axis_deg"] == pytest.approx(axis_deg, abs=1.0)  # issue: +-1 deg
    first_order_um = F / 60 / 2 * abs(1 / kvx - 1 / kvy) * 1e3
    assert doc["ellipse"]["amplitude_um"] == pytest.approx(first_order_um, rel=0.02)  # issue: 2 %


@pytest.mark.parametrize("kind", ["exponential", "linear"])
def test_accdec_filter_adds_its_gain(equal, kind):
    from feeddrive.cnc.acceldec import radius_reduction_exact_mm

    machine = equal
    t1 = 0.032
    plain, _ = control_gain(machine, KP)
    w = F / 60 / R
    if kind == "exponential":  # discrete first-order lag, pole exp(-Ts/T1), by hand
        p = math.exp(-machine.cnc.ts_s / t1)
        h = abs((1 - p) / (1 - p * np.exp(-1j * w * machine.cnc.ts_s)))
    else:  # moving average of m = 32 samples, by hand
        m = 32
        h = abs(np.sin(m * w * machine.cnc.ts_s / 2) / (m * np.sin(w * machine.cnc.ts_s / 2)))
    doc = circle_study(machine, CircleSettings(kp=KP, ideal=True, accdec=kind,
                                               t1_s=t1)).to_dict()
    # the filter's gain times the loop's: within 0.1 % of the steady radius loss
    assert doc["radial_error_um"]["mean"] == pytest.approx(-R * (1 - h * plain) * 1e3, rel=1e-3)
    # the filter part alone is the continuous filter's (acceldec closed form) to ~Ts^2/T1^2
    filt_um = R * (1 - h) * 1e3
    assert filt_um == pytest.approx(
        radius_reduction_exact_mm(kind=kind, feed_mm_min=F, radius_mm=R, t1_s=t1) * 1e3,
        rel=2e-3)


def test_ellipse_fit_known_answer():
    th = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    dr = -3.0 + 0.5 * np.cos(th) + 2.0 * np.cos(2 * (th - np.radians(30.0)))
    fit = ellipse_fit(th, dr)
    assert fit["amplitude_um"] == pytest.approx(2.0, rel=1e-12)
    assert fit["major_axis_deg"] == pytest.approx(30.0, abs=1e-9)
    assert fit["mean_um"] == pytest.approx(-3.0, rel=1e-12)


def test_predicted_path_consistent(ideal_equal):
    p = ideal_equal.predicted()
    buf = io.StringIO()
    from metro.io.predicted import write_predicted_csv

    write_predicted_csv(buf, p)
    back = read_predicted(io.StringIO(buf.getvalue()))
    assert len(back) == ideal_equal.t_s.size
    rho = np.hypot(back.x_mm, back.y_mm)
    # ccw circle: contour error (+ left, towards the centre) = R - r; written to 1e-6 um
    np.testing.assert_allclose(back.contour_error_um, (R - rho) * 1e3, atol=2e-3)
    np.testing.assert_allclose(np.hypot(back.x_ref_mm, back.y_ref_mm), R, atol=1e-8)


def test_settings_rejections(machine):
    with pytest.raises(InputError, match="direction: expected one of ccw, cw"):
        CircleSettings(direction="left")
    with pytest.raises(InputError, match="inertia: expected one of total, motor"):
        CircleSettings(inertia="rotor")
    with pytest.raises(InputError, match="radius_mm: must be a finite number > 0"):
        CircleSettings(radius_mm=-1.0)
    with pytest.raises(InputError, match="accdec: expected one of none, exponential, linear"):
        CircleSettings(accdec="bell")
    with pytest.raises(InputError, match="t1_s: must be a finite number > 0 with the linear"):
        CircleSettings(accdec="linear")
    with pytest.raises(InputError, match="12 samples after the start transient, fewer than 16"):
        circle_study(machine, CircleSettings(revolutions=0.002, ideal=True))


def test_cli_json_contract_and_report(tmp_path):
    out = tmp_path / "circle"
    result = CliRunner().invoke(cli, ["study", "circle", "--preset", "mazak-stx48", "--radius",
                                      "30", "--feed", "2000", "--kp", "2730.7", "--json",
                                      "--out", str(out)])
    assert result.exit_code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["schema"] == "feeddrive.study.circle/1"
    for key, sub in {"radial_error_um": ("max", "min", "mean"), "contour_error_um": ("max_abs",),
                     "following_error_um": ("x_max", "y_max"), "peak_current_a": ("x", "y"),
                     "ellipse": ("major_axis_deg", "amplitude_um"), "kv_per_s": ("x", "y"),
                     "tau_s": ("x", "y")}.items():
        assert all(isinstance(doc[key][s], float) for s in sub), key
    assert doc["ts_s"] == 0.001
    assert doc["radial_error_um"]["mean"] < 0  # a radius loss is negative
    assert doc["peak_current_a"]["x"] < doc["imax_a"]
    assert {e["quantity"] for e in doc["thesis"]} >= {"path deviation max [µm]"}
    names = sorted(p.name for p in out.iterdir())
    assert names == ["current.png", "following_error.png", "path.png", "polar.png",
                     "predicted.csv", "quadrants.png", "report.json", "report.md"]
    assert json.loads((out / "report.json").read_text())["ellipse"] == doc["ellipse"]
    csv = read_predicted(out / "predicted.csv")
    assert len(csv) == doc["n_samples"]
    assert "Thesis figures" in (out / "report.md").read_text()


def test_cli_errors():
    result = CliRunner().invoke(cli, ["study", "circle", "--direction", "up"])
    assert result.exit_code == 2 and "'up' is not one of" in result.stderr
    result = CliRunner().invoke(cli, ["study", "circle", "--revolutions", "0.002", "--ideal"])
    assert result.exit_code == 3
    assert "feeddrive: error: revolutions: 0.002 gives" in result.stderr
    result = CliRunner().invoke(cli, ["study", "circle", "--kp", "-5"])
    assert result.exit_code == 3 and "kp: must be a finite number > 0" in result.stderr


def test_text_output_lists_thesis_comparison():
    result = CliRunner().invoke(cli, ["study", "circle", "--kp", str(KP), "--ideal",
                                      "--revolutions", "1"])
    assert result.exit_code == 0, result.stderr
    assert "thesis (sec. 4.6.4)" in result.output and "closed form" in result.output
    assert math.isfinite(float(result.output.split("mean ")[1].split()[0]))


def test_plots_carry_the_data(ideal_equal):
    from feeddrive.plot import path as plot_path

    ax = plot_path.plot_circle_paths(ideal_equal)
    np.testing.assert_array_equal(ax.lines[0].get_xydata(), ideal_equal.reference_mm)
    assert ax.get_xlabel() == "x [mm]"
    axes = plot_path.plot_circle_quadrants(ideal_equal, magnification=100)
    assert len(axes) == 4 and "x100" in axes[0].figure._suptitle.get_text()
    # quadrant I holds the actual points drawn at R + 100 (r - R)
    xy = axes[1].lines[2].get_xydata()
    assert np.all(xy >= -1e-9)
    r = np.hypot(*xy.T)
    np.testing.assert_allclose(r, R + 100 * ideal_equal.to_dict()["radial_error_um"]["mean"]
                               / 1000, atol=1e-3)
    ax = plot_path.plot_circle_polar(ideal_equal)
    assert ax.name == "polar"
    ax = plot_path.plot_circle_following_error(ideal_equal)
    np.testing.assert_array_equal(ax.lines[1].get_ydata(), ideal_equal.following_error_um[:, 1])
    ax = plot_path.plot_circle_currents(ideal_equal)
    assert sorted(line.get_ydata()[0] for line in ax.lines[2:]) == [-132.0, 132.0]
    assert ax.get_ylabel() == "current [A]"


@pytest.mark.parametrize("kp, kd, kff, k1, tau, kg, ts, w", [
    (819.2, 0.5, 0.1, 50.0, 0.02, 0.0016, 0.001, 2.0),
    (100.0, 0.0, 0.0, 30.0, 0.005, 0.001, 0.002, 30.0),
    (5000.0, 2.0, 0.3, 80.0, 0.05, 0.002, 0.0005, 300.0)])
def test_axis_gain_zoh_closed_form_matches_cont2discrete(kp, kd, kff, k1, tau, kg, ts, w):
    from scipy.signal import cont2discrete

    from feeddrive.studies.circle import axis_gain

    num, den, _ = cont2discrete(([kg * k1], [tau, 1.0, 0.0]), ts, method="zoh")
    z = np.exp(1j * w * ts)
    p = np.polyval(np.ravel(num), z) / np.polyval(np.ravel(den), z)
    c = kp + kd * (1.0 - 1.0 / z) / ts
    want = (c + kff * 1j * w) * p / (1.0 + c * p)
    got = axis_gain(kp_v_per_m=kp, kd_v_s_per_m=kd, kff_v_s_per_m=kff, k1_rad_per_v_s=k1,
                    tau_s=tau, kg_m_per_rad=kg, ts_s=ts, omega_rad_s=w)
    # cont2discrete goes through a matrix exponential (its error: up to ~2e-10 here)
    assert abs(got - want) <= 1e-9 * abs(want)
