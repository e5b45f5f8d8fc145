"""Two readings of the panel Kd and Kff (issue 15 item 4): the CLI options and the
two-column ``validate thesis``.

Independent references: the x1000 reading's definition, Td = 10 s Kd/Kp (Kd = 10 at
Kp = 20480: 4.8828125 ms); the fraction reading's, Kff of the ideal feed-forward
1/(K1 Kg) V per m/s with the thesis's K1 = 32.923 rad/(V s) (docs/thesis.md, derived
from the text's data to 5 digits) and Kg = 10 mm / 2 pi.
"""

from __future__ import annotations

import json
import math

import pytest
from click.testing import CliRunner

from feeddrive.cli import cli
from feeddrive.commands import _machine_options
from feeddrive.commands.validate import markdown, summary_lines
from feeddrive.machine import units
from feeddrive.machine.params import load_machine
from feeddrive.studies.readings import panel_for_readings
from feeddrive.validate.report import validate_thesis
from metro.clikit import CliState

K1_THESIS = 32.923            # rad/(V s), 5 digits
KG = 0.010 / (2 * math.pi)    # m/rad


@pytest.fixture(scope="module")
def mazak():
    return load_machine("mazak-stx48")


@pytest.fixture(scope="module")
def report(mazak):
    return validate_thesis(mazak, quick=True)


def _run(*args):
    return CliRunner().invoke(cli, list(args), obj=CliState("feeddrive"))


def test_the_cli_lists_the_readings_of_units():
    assert _machine_options.KD_READINGS == units.KD_READINGS
    assert _machine_options.KFF_READINGS == units.KFF_READINGS


def test_readings_give_the_eq_3_23_values(mazak):
    kd, kff = panel_for_readings(mazak, kd=10.0, kff=0.08, kd_reading="x1000",
                                 kff_reading="fraction")
    assert units.kd_to_td_s(kd, kp=20480.0) == pytest.approx(10.0 * 10.0 / 20480.0,
                                                             rel=1e-12)
    g = units.panel_to_gains(kp=20480.0, kd=kd, kff=kff, kc_v_per_bit=10 / 2**15,
                             umax_v=10.0, fmax_mm_min=mazak.cnc.fmax_mm_min)
    assert g.kff_v_per_m_s == pytest.approx(0.08 / (K1_THESIS * KG), rel=2e-5)
    assert panel_for_readings(mazak, kd=10.0, kff=0.08) == (10.0, 0.08)


def test_machine_show_reads_kd_and_kff_as_asked():
    res = _run("machine", "show", "--kp", "20480", "--kd", "10", "--kd-reading", "x1000",
               "--kff", "0.08", "--kff-reading", "fraction", "--json")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["readings"] == {"kd": "x1000", "kff": "fraction"}
    assert doc["derived"]["td_s"] == pytest.approx(4.8828125e-3, rel=1e-12)
    assert doc["gains"]["kff_v_per_m_s"] == pytest.approx(0.08 / (K1_THESIS * KG), rel=2e-5)
    plain = json.loads(_run("machine", "show", "--kp", "20480", "--kd", "10",
                            "--json").stdout)
    assert plain["readings"] == {"kd": "eq-3.23", "kff": "eq-3.23"}
    assert plain["derived"]["td_s"] == pytest.approx(0.01 * 10 / 20480, rel=1e-12)
    # a reading without --kd leaves the preset's Kd (an eq.-3.23 value) as it is
    preset = json.loads(_run("machine", "show", "--kd-reading", "x1000", "--json").stdout)
    assert preset["derived"]["td_s"] == pytest.approx(0.0, abs=0)


def test_analyze_and_the_studies_take_the_readings():
    doc = json.loads(_run("analyze", "--kp", "20480", "--kd", "10", "--kd-reading", "x1000",
                          "--json").stdout)
    assert doc["panel"]["kd"] == pytest.approx(10000.0, rel=1e-9)
    pos = json.loads(_run("study", "positioning", "--kp", "20480", "--kd", "0",
                          "--kd-reading", "x1000", "--step-rad-s", "10", "--json").stdout)
    assert [r["kd"] for r in pos["kd_comparison"]] == [0.0, 10000.0]   # the companion too
    bad = _run("analyze", "--kd-reading", "x10")
    assert bad.exit_code == 2 and "'eq-3.23', 'x1000'" in bad.stderr


def test_validate_judges_every_claim_under_both_readings(report):
    claims = [r for r in report.rows if r.kind == "claim"]
    assert sum(r.second is not None for r in claims) == len(claims) - 1   # exp-circle: none
    by = report.counts_by_reading()
    assert list(by) == ["Kd eq-3.23, Kff eq-3.23", "Kd x1000, Kff fraction"]
    assert all(c["agrees"] + c["differs"] == len(claims) for c in by.values())
    assert by["Kd eq-3.23, Kff eq-3.23"] == report.counts()["claim"]
    doc = report.to_dict()
    lines = summary_lines(doc)
    assert any(line.startswith("  claim, Kd x1000, Kff fraction: ") for line in lines)
    assert "ours (Kd x1000, Kff fraction)" in markdown(doc)


def test_the_x1000_step_still_overshoots_in_the_nonlinear_loop(report):
    # the session-3 warning: under x1000 (Td = 4.9 ms) the nonlinear 1 rad/s step still
    # overshoots ~39 %: the step is below the encoder's velocity resolution; the linear loop
    # and a 10 rad/s step lose the overshoot (< 5 %)
    row = report.row("step-kd10")
    assert row.verdict == "differs" and row.second["verdict"] == "differs"
    assert row.second["ours"] > 30.0
    assert "Td = 10 s Kd/Kp = 4.88 ms" in row.second["reason"]
    lin = report.studies["speed_step_ideal"].speed_metrics[1]["speed_overshoot_percent"]
    assert lin > 5.0          # eq. 3.23: Kd = 10 changes nothing, in the linear loop too
    assert "the linear loop: 1.86 %" in row.second["reason"]


def test_kff_as_a_fraction_makes_0_1_best_not_0_08(report):
    row = report.row("corner-kff")
    assert row.ours == "none (equal within 1 %)"
    assert row.second["ours"] == 0.1 and row.second["verdict"] == "differs"
    assert "Kff = 0.08 is 8 % of the ideal feed-forward" in row.second["reason"]
