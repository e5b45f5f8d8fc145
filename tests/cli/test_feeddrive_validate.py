"""``feeddrive validate thesis`` through click's CliRunner."""

import json
import re

from click.testing import CliRunner

from feeddrive.cli import cli
from feeddrive.validate.report import ROW_KEYS, read_thesis_csv
from metro.clikit import CliState


def run(*args):
    return CliRunner().invoke(cli, ["validate", "thesis", *args], obj=CliState("feeddrive"))


def test_json_and_report_folder(tmp_path):
    out = tmp_path / "rep"
    res = run("--quick", "--json", "--out", str(out))
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["schema"] == "feeddrive.validate.thesis/1"
    assert doc["constants_agree"] is True
    rows = {r["id"]: r for r in doc["rows"]}
    for r in doc["rows"]:
        assert set(ROW_KEYS) <= set(r)
        assert r["verdict"] in ("agrees", "differs")
    for t in read_thesis_csv("chapter4-numbers.csv"):
        assert rows[t["symbol"]]["verdict"] == "agrees", rows[t["symbol"]]
        assert rows[t["symbol"]]["source"] == t["source"]
    for c in read_thesis_csv("simulation-claims.csv"):
        assert rows[c["id"]]["source"] == c["source"]
    names = {p.name for p in out.iterdir()}
    assert {"report.md", "report.json", "verdicts.png", "constants.png", "table_5_5.png",
            "circle_polar.png", "circle_kpy15_polar.png", "corner_sets.png",
            "corner_sets_ideal.png"} <= names
    assert json.loads((out / "report.json").read_text())["rows"] == doc["rows"]
    md = (out / "report.md").read_text()
    assert "| Ub |" in md and "## Claims" in md
    assert "| µm |" in md and "| um |" not in md  # the unit column as printed (#16 item 7)
    # the same folder again without --overwrite: refused before anything runs
    again = run("--quick", "--out", str(out))
    assert again.exit_code == 2
    assert "exists; pass --overwrite to replace it" in again.stderr


def test_a_differing_constant_exits_1_and_the_text_says_so(monkeypatch):
    # the exit status depends on the inputs and constants only: skip the studies (the
    # claims that need them are then left out with a note)
    import feeddrive.validate.claims as vc

    monkeypatch.setattr(vc, "run_studies", lambda machine, **kw: ({}, ["studies skipped"]))
    res = run("--quick", "--set", "axes.x.motor.r_ohm=0.2")
    assert res.exit_code == 1, res.output
    assert re.search(r"constant: \d+ agree, [1-9]\d* differ", res.stdout)
    assert "differs  Ub" in res.stdout
    assert "note: claim circle-deviation left out: study circle was not run" in res.stdout
    # units as printed (#16 item 7): the data files' "um" is shown as µm
    assert "differs  interp-eq-4-58" in res.stdout and "ours 33.33333333 µm" in res.stdout
    assert not re.search(r"\d um\b", res.stdout)


def test_bad_preset_is_an_input_error():
    res = run("--preset", "no-such-machine")
    assert res.exit_code == 3
    assert res.stderr.startswith("feeddrive: error: ")
    assert "no-such-machine" in res.stderr
