"""``nesting shop init FILE`` and the example-prices notice of ``nesting quote`` (#16 item 8)."""

from __future__ import annotations

import json
import tomllib

from click.testing import CliRunner

from metro.resources import data_path
from nesting.cli import cli
from nesting.quote import load_shop_config

PLAN = str(data_path("samples/thesis-like.dxf"))


def run(*args):
    return CliRunner().invoke(cli, [*map(str, args)])


def test_init_writes_a_commented_template_that_loads_back(tmp_path):
    f = tmp_path / "my-shop.toml"
    res = run("shop", "init", f)
    assert res.exit_code == 0, res.stderr
    text = f.read_text(encoding="utf-8")
    config = load_shop_config(f)
    assert config.currency == "EUR" and {"steel", "stainless"} <= set(config.materials)
    assert config.default_material == "steel" and config.default_thickness_mm == 2.0
    # every key the reader knows is in the template, each with a comment
    raw = tomllib.loads(text)
    assert set(raw) == {"currency", "defaults", "machine", "materials"}
    assert set(raw["machine"]) == {"name", "rate_per_hour", "rapid_speed_mm_min", "setup_cost",
                                   "margin_percent"}
    for key in ("rate_per_hour", "rapid_speed_mm_min", "setup_cost", "margin_percent",
                "density_kg_m3", "price_per_kg", "thickness_mm", "speed_mm_min", "pierce_s",
                "price_per_sheet", "currency"):
        assert any(key in line and "#" in line for line in text.splitlines()), key
    assert "EXAMPLE VALUES" in text and "mm/min" in text and "kg/m3" in text


def test_init_refuses_to_overwrite(tmp_path):
    f = tmp_path / "shop.toml"
    f.write_text("mine\n", encoding="utf-8")
    res = run("shop", "init", f)
    assert res.exit_code == 2 and "pass --overwrite" in res.stderr
    assert f.read_text(encoding="utf-8") == "mine\n"
    assert run("shop", "init", f, "--overwrite").exit_code == 0
    load_shop_config(f)


def test_quote_says_when_it_uses_example_prices(tmp_path):
    res = run("quote", PLAN, "--json")
    assert res.exit_code == 0, res.stderr
    assert json.loads(res.stdout)["example_prices"] is True
    assert "EXAMPLE PRICES" in res.stderr
    text = run("quote", PLAN)
    assert text.exit_code == 0 and "EXAMPLE PRICES" in text.stdout
    # the bundled file named explicitly, and the untouched template, are example prices too
    assert json.loads(run("quote", PLAN, "--config", data_path("samples/shop-example.toml"),
                          "--json").stdout)["example_prices"] is True
    own = tmp_path / "own.toml"
    run("shop", "init", own)
    assert json.loads(run("quote", PLAN, "--config", own, "--json").stdout)["example_prices"]
    # a shop's own prices: no notice
    own.write_text(own.read_text(encoding="utf-8").replace('"95.00"', '"120.00"'),
                   encoding="utf-8")
    mine = run("quote", PLAN, "--config", own, "--json")
    assert mine.exit_code == 0, mine.stderr
    assert json.loads(mine.stdout)["example_prices"] is False and "EXAMPLE" not in mine.stderr
    assert "EXAMPLE PRICES" not in run("quote", PLAN, "--config", own).stdout
