"""Quote: hand-computed totals with Decimal money, config validation, tour and splits."""

from __future__ import annotations

from decimal import Decimal

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import box

from nesting.errors import InputError
from nesting.plan import Part, Plan, Sheet
from nesting.quote import _split, load_shop_config, quote, rapid_tour_mm
from nesting.utilisation import utilisation

CONFIG = """
currency = "EUR"
[defaults]
material = "steel"
thickness_mm = 2.0
[machine]
rate_per_hour = "90.00"
rapid_speed_mm_min = 60000.0
setup_cost = "20.00"
margin_percent = "10"
[materials.steel]
density_kg_m3 = 8000.0
price_per_kg = "1.50"
cutting = [
  { thickness_mm = 2.0, speed_mm_min = 6000.0, pierce_s = 0.5 },
  { thickness_mm = 4.0, speed_mm_min = 3000.0, pierce_s = 1.5, price_per_sheet = "30.00" },
]
"""


@pytest.fixture
def config(tmp_path):
    p = tmp_path / "shop.toml"
    p.write_text(CONFIG)
    return load_shop_config(p)


def simple_plan():
    # sheet 1000 x 500; part A 100 x 100 with a 50 x 50 hole at (0..100, 0..100),
    # part B 200 x 100 at x 300..500
    a = Part(id=1, outer=box(0, 0, 100, 100), holes=(box(25, 25, 75, 75),))
    b = Part(id=2, outer=box(300, 0, 500, 100))
    return Plan(sheet=Sheet.rectangle(1000.0, 500.0), parts=(a, b))


def test_quote_by_hand(config):
    u = utilisation(simple_plan(), remnant=False)
    q = quote(u, config)
    # material: 0.5 m2 x 0.002 m x 8000 kg/m3 = 8 kg x 1.50 = 12.00
    assert q.sheet_mass_kg == pytest.approx(8.0, rel=1e-12)
    assert q.material_cost == Decimal("12.00")
    # cut length 400 + 200 + 600 = 1200 mm at 6000 mm/min = 12 s; 3 pierces x 0.5 s = 1.5 s
    assert q.cutting_s == pytest.approx(12.0, rel=1e-12)
    assert q.pierce_s == pytest.approx(1.5, rel=1e-12)
    # rapid: (0, 0) -> centroid A (50, 50) -> centroid B (400, 50): 70.7107 + 350 mm at 1000 mm/s
    assert q.rapid_length_mm == pytest.approx(50 * 2**0.5 + 350, rel=1e-12)
    t = 12.0 + 1.5 + (50 * 2**0.5 + 350) / 1000.0
    machine = Decimal(repr(t / 3600)) * Decimal("90.00")
    total = (Decimal("12") + machine + Decimal("20")) * Decimal("1.10")
    assert q.total == total.quantize(Decimal("0.01"))
    assert q.machine_cost == machine.quantize(Decimal("0.01"))
    assert q.currency == "EUR" and q.pricing == "per_kg"
    # per-part splits sum to the total exactly
    assert sum(a for _, a, _ in q.parts) == q.total
    assert sum(c for _, _, c in q.parts) == q.total
    # by net area: A 7500, B 20000 mm2; by cut length: A 600, B 600 mm
    assert q.parts[0][1] == pytest.approx(q.total * Decimal(7500) / Decimal(27500),
                                          abs=Decimal("0.01"))
    assert abs(q.parts[0][2] - q.parts[1][2]) <= Decimal("0.01")
    d = q.to_dict()
    assert d["total"] == str(q.total) and d["currency"] == "EUR"


def test_per_sheet_price_and_interpolation(config):
    u = utilisation(simple_plan(), remnant=False)
    q = quote(u, config, thickness_mm=4.0)
    assert q.pricing == "per_sheet" and q.material_cost == Decimal("30.00")
    q3 = quote(u, config, thickness_mm=3.0, pricing="per_kg")
    assert q3.cutting_speed_mm_min == pytest.approx(4500.0, rel=1e-12)
    assert q3.pierce_time_s == pytest.approx(1.0, rel=1e-12)
    assert any("interpolated between 2 and 4 mm" in n for n in q3.notes)
    with pytest.raises(InputError, match="pricing per_sheet: no price_per_sheet for steel 2 mm"):
        quote(u, config, thickness_mm=2.0, pricing="per_sheet")


def test_quote_errors(config):
    u = utilisation(simple_plan(), remnant=False)
    with pytest.raises(InputError, match=r"--material brass: expected one of steel"):
        quote(u, config, material="brass")
    with pytest.raises(InputError, match=r"--thickness 6: outside the cutting table of steel "
                                         r"\(2, 4 mm\)"):
        quote(u, config, thickness_mm=6.0)
    with pytest.raises(InputError, match="pricing: expected one of auto, per_kg, per_sheet"):
        quote(u, config, pricing="cheap")


@pytest.mark.parametrize("edit, message", [
    (lambda s: s.replace('rate_per_hour = "90.00"\n', ""), r"machine.rate_per_hour: missing"),
    (lambda s: s.replace('"1.50"', '"cheap"'),
     r"materials.steel.price_per_kg: expected a decimal amount, got 'cheap'"),
    (lambda s: s.replace("8000.0", "-1.0"),
     r"materials.steel.density_kg_m3: expected a number > 0, got -1.0"),
    (lambda s: s.replace('"EUR"', '"euro"'), "currency: expected an ISO 4217 code"),
    (lambda s: s.replace("speed_mm_min = 6000.0, ", ""),
     r"materials.steel.cutting\[0\].speed_mm_min: missing"),
    (lambda s: s + "\n[[[", "not valid TOML"),
])
def test_config_errors_name_file_and_field(tmp_path, edit, message):
    p = tmp_path / "shop.toml"
    p.write_text(edit(CONFIG))
    with pytest.raises(InputError, match="shop.toml: .*" + message):
        load_shop_config(p)


def test_bundled_example_config_loads():
    cfg = load_shop_config()
    assert cfg.currency == "EUR" and {"steel", "stainless", "aluminium"} <= set(cfg.materials)
    assert cfg.default_material == "steel"


def test_rapid_tour_nearest_neighbour():
    pts = np.array([[10.0, 0.0], [3.0, 0.0], [1.0, 0.0]])
    assert rapid_tour_mm(pts, (0.0, 0.0)) == pytest.approx(10.0, rel=1e-15)
    assert rapid_tour_mm(np.empty((0, 2)), (0.0, 0.0)) == 0.0


@settings(max_examples=50, deadline=None)
@given(st.integers(0, 10**6), st.lists(st.floats(0, 1e6), min_size=1, max_size=30))
def test_split_sums_exactly(cents, weights):
    total = Decimal(cents) / 100
    parts = _split(total, weights, Decimal("0.01"))
    assert sum(parts) == total and all(p >= 0 for p in parts)
