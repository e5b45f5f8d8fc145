"""Price quote for cutting a nesting plan: material, machine time, setup, margin.

Model (all money :class:`decimal.Decimal` in the config's currency, rounded once at the end
to the currency's cents; times in s):

* material: ``S x thickness x density x price_per_kg`` for the full sheet (it is bought
  whole), or the table's ``price_per_sheet`` for that thickness (``pricing="per_sheet"``);
* cutting time: ``cut length / cutting speed`` (speed from the material's table for the
  thickness, linear interpolation between listed thicknesses, noted) + ``pierces x pierce
  time`` + rapid moves: a nearest-neighbour tour over the part centroids starting at the
  sheet's lower-left corner, at the rapid speed (moves between the contours of one part are
  not counted);
* machine cost: machine time x ``rate_per_hour``; setup: ``setup_cost`` per job;
* total = (material + machine + setup) x (1 + margin_percent / 100);
* per-part split of the total by net area and by cut length (largest-remainder rounding, so
  each column sums to the total exactly).

The shop config is TOML (``data/samples/shop-example.toml``, example values).
"""

from __future__ import annotations

import math
import os
import tomllib
from dataclasses import dataclass, field
from decimal import ROUND_HALF_UP, Decimal, InvalidOperation
from typing import Any

import numpy as np

from nesting.errors import InputError
from nesting.utilisation import Utilisation

PRICING = ("auto", "per_kg", "per_sheet")
DEFAULT_CONFIG = "samples/shop-example.toml"


@dataclass(frozen=True, kw_only=True)
class CuttingRow:
    """One row of a cutting table."""

    thickness_mm: float
    speed_mm_min: float
    pierce_s: float
    price_per_sheet: Decimal | None = None


@dataclass(frozen=True, kw_only=True)
class Material:
    """A material with its density, price and cutting table (sorted by thickness)."""

    key: str
    name: str
    density_kg_m3: float
    price_per_kg: Decimal | None
    cutting: tuple[CuttingRow, ...]


@dataclass(frozen=True, kw_only=True)
class ShopConfig:
    """A shop: currency, machine rates, materials."""

    source: str
    currency: str
    rate_per_hour: Decimal
    rapid_speed_mm_min: float
    setup_cost: Decimal
    margin_percent: Decimal
    materials: dict[str, Material] = field(default_factory=dict)
    default_material: str | None = None
    default_thickness_mm: float | None = None
    machine_name: str = ""


#: Largest shop TOML file read, in bytes (a shop file is a few KB).
MAX_TOML_BYTES = 1 * 2**20
#: Amounts (money, margin in %) are at most this and, when not 0, at least MIN_AMOUNT: a
#: value beyond is a typo or a damaged file (and 1e999999 overflows the arithmetic).
MAX_AMOUNT = Decimal("1e12")
MIN_AMOUNT = Decimal("1e-6")
#: Bounds of the positive numbers of a shop file, by the name's unit suffix.
POSITIVE_BOUNDS: dict[str, tuple[float, float]] = {
    "speed_mm_min": (1e-3, 1e8),       # 1 µm/min ... 100 km/min
    "thickness_mm": (1e-3, 1e4),
    "density_kg_m3": (1e-3, 1e6),
}


def _money(src: str, name: str, value: Any) -> Decimal:
    try:
        d = Decimal(str(value))
    except (InvalidOperation, ValueError) as exc:
        raise InputError(f"{src}: {name}: expected a decimal amount, got {value!r}") from exc
    if not d.is_finite() or d < 0 or d > MAX_AMOUNT or 0 < d < MIN_AMOUNT:
        raise InputError(f"{src}: {name}: expected an amount of 0 or {MIN_AMOUNT} to "
                         f"{MAX_AMOUNT:.0E}, got {value!r}")
    return d


def _pos(src: str, name: str, value: Any) -> float:
    lo, hi = next((b for suffix, b in POSITIVE_BOUNDS.items() if name.endswith(suffix)),
                  (0.0, math.inf))
    if isinstance(value, bool) or not isinstance(value, int | float) or not value > 0 \
            or not math.isfinite(min(value, 1e300)):
        raise InputError(f"{src}: {name}: expected a number > 0, got {value!r}")
    if not lo <= value <= hi:
        raise InputError(f"{src}: {name}: expected a number in [{lo:g}, {hi:g}], got {value!r}")
    return float(value)


def _get(src: str, table: dict, key: str, where: str) -> Any:
    if key not in table:
        raise InputError(f"{src}: {where}{key}: missing")
    return table[key]


def load_shop_config(path: str | os.PathLike | None = None) -> ShopConfig:
    """Read a shop config (TOML); None reads the bundled example.

    Raises
    ------
    InputError
        Unreadable TOML or a missing/invalid field (the message names file and field).
    """
    if path is None:
        from metro.resources import data_path

        path = data_path(DEFAULT_CONFIG)
    from metro.io import read_file_bytes

    src = os.fspath(path)
    data = read_file_bytes(src, max_bytes=MAX_TOML_BYTES, error=InputError)
    try:
        raw = tomllib.loads(data.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise InputError(f"{src}: not UTF-8 text (byte {exc.start}); save the shop file as "
                         "UTF-8") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{src}: not valid TOML ({exc})") from exc
    currency = str(_get(src, raw, "currency", ""))
    if len(currency) != 3 or not currency.isalpha() or not currency.isupper():
        raise InputError(f"{src}: currency: expected an ISO 4217 code like EUR, got {currency!r}")
    m = _get(src, raw, "machine", "")
    mats = {}
    for key, t in _get(src, raw, "materials", "").items():
        w = f"materials.{key}."
        rows = []
        for k, r in enumerate(_get(src, t, "cutting", w)):
            rw = f"{w}cutting[{k}]."
            pps = r.get("price_per_sheet")
            rows.append(CuttingRow(
                thickness_mm=_pos(src, rw + "thickness_mm", _get(src, r, "thickness_mm", rw)),
                speed_mm_min=_pos(src, rw + "speed_mm_min", _get(src, r, "speed_mm_min", rw)),
                pierce_s=float(_money(src, rw + "pierce_s", _get(src, r, "pierce_s", rw))),
                price_per_sheet=None if pps is None else _money(src, rw + "price_per_sheet", pps)))
        if not rows:
            raise InputError(f"{src}: {w}cutting: expected at least one row")
        ppk = t.get("price_per_kg")
        mats[key] = Material(
            key=key, name=str(t.get("name", key)),
            density_kg_m3=_pos(src, w + "density_kg_m3", _get(src, t, "density_kg_m3", w)),
            price_per_kg=None if ppk is None else _money(src, w + "price_per_kg", ppk),
            cutting=tuple(sorted(rows, key=lambda r: r.thickness_mm)))
    d = raw.get("defaults", {})
    return ShopConfig(
        source=src, currency=currency,
        rate_per_hour=_money(src, "machine.rate_per_hour",
                             _get(src, m, "rate_per_hour", "machine.")),
        rapid_speed_mm_min=_pos(src, "machine.rapid_speed_mm_min",
                                _get(src, m, "rapid_speed_mm_min", "machine.")),
        setup_cost=_money(src, "machine.setup_cost", m.get("setup_cost", "0")),
        margin_percent=_money(src, "machine.margin_percent", m.get("margin_percent", "0")),
        materials=mats, default_material=d.get("material"),
        default_thickness_mm=d.get("thickness_mm"), machine_name=str(m.get("name", "")))


def cutting_row(material: Material, thickness_mm: float) -> tuple[CuttingRow, str | None]:
    """The table row for ``thickness_mm``: exact, or interpolated linearly (with a note)."""
    rows = material.cutting
    for r in rows:
        if math.isclose(r.thickness_mm, thickness_mm, rel_tol=0, abs_tol=1e-9):
            return r, None
    ts = [r.thickness_mm for r in rows]
    if not ts[0] < thickness_mm < ts[-1]:
        raise InputError(f"--thickness {thickness_mm:g}: outside the cutting table of "
                         f"{material.key} ({', '.join(f'{t:g}' for t in ts)} mm)")
    k = int(np.searchsorted(ts, thickness_mm))
    a, b = rows[k - 1], rows[k]
    f = (thickness_mm - a.thickness_mm) / (b.thickness_mm - a.thickness_mm)
    row = CuttingRow(thickness_mm=thickness_mm,
                     speed_mm_min=a.speed_mm_min + f * (b.speed_mm_min - a.speed_mm_min),
                     pierce_s=a.pierce_s + f * (b.pierce_s - a.pierce_s))
    return row, (f"cutting speed and pierce time interpolated between {a.thickness_mm:g} and "
                 f"{b.thickness_mm:g} mm")


def rapid_tour_mm(points: np.ndarray, start: tuple[float, float]) -> float:
    """Length of the nearest-neighbour tour from ``start`` through all ``points`` (N, 2)."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    if len(pts) == 0:
        return 0.0
    left = np.ones(len(pts), dtype=bool)
    cur = np.asarray(start, dtype=float)
    total = 0.0
    for _ in range(len(pts)):
        d = np.hypot(pts[:, 0] - cur[0], pts[:, 1] - cur[1])
        d[~left] = np.inf
        k = int(np.argmin(d))
        total += float(d[k])
        left[k] = False
        cur = pts[k]
    return total


def _dec(x: float) -> Decimal:
    return Decimal(repr(float(x)))


def _split(total: Decimal, weights: list[float], quantum: Decimal) -> list[Decimal]:
    """Split ``total`` (already rounded to ``quantum``) by weights; largest remainder."""
    wsum = math.fsum(weights)
    if not weights:
        return []
    if wsum <= 0:
        weights, wsum = [1.0] * len(weights), float(len(weights))
    units = int(total / quantum)
    raw = [Decimal(units) * _dec(w) / _dec(wsum) for w in weights]
    base = [int(r) for r in raw]
    rest = units - sum(base)
    order = sorted(range(len(raw)), key=lambda i: raw[i] - base[i], reverse=True)
    for i in order[:rest]:
        base[i] += 1
    return [b * quantum for b in base]


@dataclass(frozen=True, kw_only=True)
class Quote:
    """A priced job (see the module docstring). Money fields rounded to the currency's cents."""

    currency: str
    config: str
    material: str
    thickness_mm: float
    pricing: str
    sheet_mass_kg: float
    material_cost: Decimal
    cutting_speed_mm_min: float
    pierce_time_s: float
    pierce_count: int
    cut_length_mm: float
    rapid_length_mm: float
    cutting_s: float
    pierce_s: float
    rapid_s: float
    rate_per_hour: Decimal
    machine_cost: Decimal
    setup_cost: Decimal
    subtotal: Decimal
    margin_percent: Decimal
    margin: Decimal
    total: Decimal
    parts: tuple[tuple[int, Decimal, Decimal], ...]
    notes: tuple[str, ...] = ()

    @property
    def machine_time_s(self) -> float:
        """Cutting + pierce + rapid time."""
        return self.cutting_s + self.pierce_s + self.rapid_s

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict; money as decimal strings."""
        return {
            "currency": self.currency, "config": self.config, "material": self.material,
            "thickness_mm": self.thickness_mm, "pricing": self.pricing,
            "sheet_mass_kg": self.sheet_mass_kg, "material_cost": str(self.material_cost),
            "cutting_speed_mm_min": self.cutting_speed_mm_min,
            "pierce_time_s": self.pierce_time_s, "pierce_count": self.pierce_count,
            "cut_length_mm": self.cut_length_mm, "rapid_length_mm": self.rapid_length_mm,
            "time": {"cutting_s": self.cutting_s, "pierce_s": self.pierce_s,
                     "rapid_s": self.rapid_s, "total_s": self.machine_time_s},
            "rate_per_hour": str(self.rate_per_hour), "machine_cost": str(self.machine_cost),
            "setup_cost": str(self.setup_cost), "subtotal": str(self.subtotal),
            "margin_percent": str(self.margin_percent), "margin": str(self.margin),
            "total": str(self.total),
            "parts": [{"id": i, "price_by_area": str(a), "price_by_cut_length": str(c)}
                      for i, a, c in self.parts],
            "notes": list(self.notes),
        }


def quote(u: Utilisation, config: ShopConfig, *, material: str | None = None,
          thickness_mm: float | None = None, pricing: str = "auto") -> Quote:
    """Price the plan of ``u`` with ``config``.

    Parameters
    ----------
    u : Utilisation
    config : ShopConfig
    material : str or None
        Key of ``config.materials``; default the config's ``defaults.material``.
    thickness_mm : float or None
        Sheet thickness; default the config's ``defaults.thickness_mm``.
    pricing : {"auto", "per_kg", "per_sheet"}
        ``auto``: the sheet price of the cutting-table row when it has one, else per kg.

    Returns
    -------
    Quote

    Raises
    ------
    InputError
        Unknown material, thickness outside the table, pricing not available.
    """
    if pricing not in PRICING:
        raise InputError(f"pricing: expected one of {', '.join(PRICING)}, got {pricing!r}")
    key = material or config.default_material
    if key is None or key not in config.materials:
        raise InputError(f"--material {key}: expected one of {', '.join(config.materials)} "
                         f"(from {config.source})")
    mat = config.materials[key]
    t = thickness_mm if thickness_mm is not None else config.default_thickness_mm
    if t is None or not t > 0:
        raise InputError(f"--thickness: expected a thickness > 0 mm, got {t!r}")
    row, note = cutting_row(mat, float(t))
    notes = [f"cutting speeds and pierce times from {config.source} (example values unless "
             "replaced by the machine's own table)"]
    if note:
        notes.append(note)
    mass_kg = u.sheet_area_mm2 * 1e-6 * t * 1e-3 * mat.density_kg_m3
    if pricing == "auto":
        pricing = "per_sheet" if row.price_per_sheet is not None else "per_kg"
    if pricing == "per_sheet":
        if row.price_per_sheet is None:
            raise InputError(f"pricing per_sheet: no price_per_sheet for {key} {t:g} mm in "
                             f"{config.source}")
        mat_cost = row.price_per_sheet
    else:
        if mat.price_per_kg is None:
            raise InputError(f"pricing per_kg: no price_per_kg for {key} in {config.source}")
        mat_cost = _dec(mass_kg) * mat.price_per_kg
    cutting_s = u.cut_length_mm / row.speed_mm_min * 60.0
    pierce_s = u.pierce_count * row.pierce_s
    sx, sy = u.plan.sheet.outline.bounds[:2]
    rapid_mm = rapid_tour_mm(np.array([m.centroid_mm for m in u.parts]), (sx, sy))
    rapid_s = rapid_mm / config.rapid_speed_mm_min * 60.0
    machine = _dec((cutting_s + pierce_s + rapid_s) / 3600.0) * config.rate_per_hour
    subtotal = mat_cost + machine + config.setup_cost
    margin = subtotal * config.margin_percent / Decimal(100)
    total = subtotal + margin
    q = Decimal("0.01")

    def r(x: Decimal) -> Decimal:
        return x.quantize(q, rounding=ROUND_HALF_UP)

    total_r = r(total)
    by_area = _split(total_r, [m.net_area_mm2 for m in u.parts], q)
    by_cut = _split(total_r, [m.perimeter_mm for m in u.parts], q)
    return Quote(
        currency=config.currency, config=config.source, material=key, thickness_mm=float(t),
        pricing=pricing, sheet_mass_kg=mass_kg, material_cost=r(mat_cost),
        cutting_speed_mm_min=row.speed_mm_min, pierce_time_s=row.pierce_s,
        pierce_count=u.pierce_count, cut_length_mm=u.cut_length_mm, rapid_length_mm=rapid_mm,
        cutting_s=cutting_s, pierce_s=pierce_s, rapid_s=rapid_s,
        rate_per_hour=config.rate_per_hour, machine_cost=r(machine),
        setup_cost=r(config.setup_cost), subtotal=r(subtotal),
        margin_percent=config.margin_percent, margin=r(margin), total=total_r,
        parts=tuple((m.id, a, c) for m, a, c in zip(u.parts, by_area, by_cut, strict=True)),
        notes=tuple(notes))


def plot_quote(result: Quote, *, ax: Any = None) -> Any:
    """Horizontal bars of the cost items (material, machine, setup, margin).

    Returns
    -------
    matplotlib.axes.Axes
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 3.5))
    items = [("material", result.material_cost), ("machine time", result.machine_cost),
             ("setup", result.setup_cost), ("margin", result.margin)]
    labels = [k for k, _ in items]
    values = [float(v) for _, v in items]
    ax.barh(labels, values, color=["#4c72b0", "#dd8452", "#55a868", "#8172b3"])
    ax.invert_yaxis()
    ax.set_xlabel(f"cost [{result.currency}]")
    ax.set_title(f"total {result.total} {result.currency} ({result.material}, "
                 f"{result.thickness_mm:g} mm)")
    return ax
