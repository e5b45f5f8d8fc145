"""``feeddrive study circle`` through click's CliRunner: the thesis comparison's verdicts."""

import json

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli

THESIS_RADIUS_UM = -7.2  # docs/thesis.md: the continuous P loop's closed form, no acc/dec


def run(*args):
    res = CliRunner().invoke(cli, ["study", "circle", *args, "--json"])
    assert res.exit_code == 0, res.output
    return json.loads(res.stdout)


def _radius_entry(doc):
    [entry] = [e for e in doc["thesis"] if e["quantity"] == "steady radius change [µm]"]
    return entry


def test_accdec_radius_change_is_not_judged_against_the_no_filter_figure():
    # bug (#16 item 4): with an exponential acc/dec filter (T1 = 32 ms) ours is -27.4 µm and
    # the figure beside it -7.2 µm, yet the verdict said "agree": it compared ours with our own
    # sampled-loop closed form (-25.7 µm), not with the figure it names. The -7.2 µm is for the
    # loop without a filter; with a filter there is nothing in the text to compare with.
    doc = run("--kp", "2730.7", "--accdec", "exponential", "--t1", "0.032")
    e = _radius_entry(doc)
    assert e["ours"] == pytest.approx(-24.5, abs=0.5)  # total inertia (the default)
    assert e["agree"] is None
    motor = _radius_entry(run("--kp", "2730.7", "--accdec", "exponential", "--t1", "0.032",
                              "--inertia", "motor"))
    assert motor["ours"] == pytest.approx(-27.4, abs=0.5) and motor["agree"] is None
    assert "acc/dec" in e["note"] and "not compared" in e["note"]
    # no entry of sec. 4.6.4 gets a verdict: the text's circle runs without a filter
    assert all(x["agree"] is None for x in doc["thesis"])


def test_radius_change_is_judged_against_the_figure_it_names():
    # without a filter: ours (nonlinear loop, friction) against the stated -7.2 µm, 20 %
    doc = run("--kp", "2730.7")
    e = _radius_entry(doc)
    assert "-7.2" in e["thesis"] and "the thesis's assumption (τ = 3.0 ms" in e["thesis"]
    assert e["agree"] is (abs(e["ours"] - THESIS_RADIUS_UM) <= 0.2 * abs(THESIS_RADIUS_UM))
    # the -7.2 µm is a closed form with the rotor's inertia only: the ideal (linear,
    # sampled) loop with it loses 6.7 µm, within 20 %; with the total inertia (the default,
    # tau = 6.13 ms) it loses 3.84 µm: it differs
    ideal = _radius_entry(run("--kp", "2730.7", "--ideal", "--inertia", "motor"))
    assert ideal["ours"] == pytest.approx(-6.74, abs=0.05) and ideal["agree"] is True
    ideal = _radius_entry(run("--kp", "2730.7", "--ideal"))
    assert ideal["ours"] == pytest.approx(-3.84, abs=0.05) and ideal["agree"] is False


def test_text_output_says_not_compared():
    res = CliRunner().invoke(cli, ["study", "circle", "--kp", "2730.7", "--accdec",
                                   "exponential", "--t1", "0.032"])
    assert res.exit_code == 0, res.output
    line = [x for x in res.output.splitlines() if "steady radius change" in x][0]
    assert "-> -" in line and "agree" not in line.split("->")[1].split("(")[0]
    # the thesis lines in µm, as the rest of the output (#16 item 7)
    assert "steady radius change [µm]" in line and " um" not in res.output
