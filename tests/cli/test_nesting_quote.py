"""``nesting quote`` through click's CliRunner."""

import json
from decimal import Decimal

import pytest
from click.testing import CliRunner

from nesting.cli import cli
from nesting.samples import thesis_like_plan, write_dxf


def run(args):
    return CliRunner().invoke(cli, [str(a) for a in args])


@pytest.fixture(scope="module")
def plan(tmp_path_factory):
    path = tmp_path_factory.mktemp("q") / "thesis-like.dxf"
    write_dxf(thesis_like_plan(), path)
    return path


def test_quote_json(plan):
    res = run(["quote", plan, "--material", "steel", "--thickness", "2", "--json"])
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["schema"] == "nesting.quote/1" and doc["units"]["money"] == "EUR"
    q = doc["quote"]
    assert q["material"] == "steel" and q["thickness_mm"] == 2.0 and q["currency"] == "EUR"
    # material by mass: 0.24 m2 x 2 mm x 7850 kg/m3 x 1.10 EUR/kg (bundled example config)
    assert Decimal(q["material_cost"]) == (Decimal("0.24") * Decimal("0.002") * 7850
                                           * Decimal("1.10")).quantize(Decimal("0.01"))
    assert sum(Decimal(p["price_by_area"]) for p in q["parts"]) == Decimal(q["total"])
    assert q["cut_length_mm"] == pytest.approx(doc["cut_length_mm"], rel=1e-15)
    assert doc["utilisation_percent"] == pytest.approx(60.24, abs=0.005)


def test_quote_text_and_report(plan, tmp_path):
    res = run(["quote", plan, "--thickness", "3", "--out", tmp_path / "r"])
    assert res.exit_code == 0, res.stderr
    assert "total" in res.stdout and "EUR" in res.stdout
    names = sorted(p.name for p in (tmp_path / "r").iterdir())
    assert names == ["plan.png", "quote.png", "report.json", "report.md"]
    assert "## Quote" in (tmp_path / "r" / "report.md").read_text()


def test_quote_errors(plan, tmp_path):
    bad = tmp_path / "shop.toml"
    bad.write_text('currency = "EUR"\n')
    cases = [
        (["quote", plan, "--material", "wood"], "--material wood: expected one of steel"),
        (["quote", plan, "--thickness", "20"], "--thickness 20: outside the cutting table"),
        (["quote", plan, "--config", bad], "shop.toml: machine: missing"),
        (["quote", plan, "--config", tmp_path / "none.toml"], "none.toml: no such file"),
    ]
    for args, message in cases:
        res = run(args)
        assert res.exit_code == 3, (args, res.stderr)
        assert message in res.stderr and res.stderr.startswith("nesting: error: ")
