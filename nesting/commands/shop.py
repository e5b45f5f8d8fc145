"""``nesting shop init FILE``: write a commented template of the shop file (``nesting quote
--config FILE``), to be filled in once with the shop's own machine and prices."""

from __future__ import annotations

from pathlib import Path

import click

from metro.clikit import EXIT_CODES_HELP

#: The template ``nesting shop init`` writes. Every key the reader
#: (:func:`nesting.quote.load_shop_config`) knows, with its unit and meaning; the values are
#: the bundled example's (they load as they are, but they are not your prices).
TEMPLATE = '''\
# Shop file for `nesting quote PLAN --config THIS_FILE`, written by `nesting shop init`.
#
# Fill in YOUR machine, rates, prices and cutting table once, then quote your own plans:
#     nesting quote plan.dxf --config THIS_FILE --material steel --thickness 2
# The values below are EXAMPLE VALUES (a ~3 kW fibre laser, illustrative prices); a quote
# made with them is not a price. Units are in the key names (mm, mm/min, s, kg/m3).
#
# Money values are strings in quotes ("95.00"), read as exact decimals in `currency`;
# the total is rounded once, at the end, to the currency's cents:
#     material = full sheet area x thickness x density_kg_m3 x price_per_kg
#                (or the cutting row's price_per_sheet, `--pricing per_sheet`)
#     machine  = (cut length / speed_mm_min + pierces x pierce_s + rapids) x rate_per_hour
#     total    = (material + machine + setup_cost) x (1 + margin_percent / 100)

# ISO 4217 currency code of every money value (EUR, USD, GBP, CHF, ...). Required.
currency = "EUR"

# What `nesting quote` uses when --material / --thickness are not given. Optional.
[defaults]
material = "steel"             # a key of [materials.*] below
thickness_mm = 2.0             # sheet thickness, mm (a row of that material's cutting table,
                               # or between two rows: speed and pierce time interpolated)

[machine]
name = "example 3 kW fibre laser"  # printed in the report (optional)
rate_per_hour = "95.00"        # money per hour of machine time (machine + operator). Required.
rapid_speed_mm_min = 60000.0   # rapid traverse between parts, mm/min. Required.
setup_cost = "25.00"           # money per job: programming, loading the sheet (default "0")
margin_percent = "15"          # %, added on material + machine + setup (default "0")

# One table per material; the key (here `steel`) is what --material takes.
[materials.steel]
name = "S235 mild steel"       # printed in the report (default: the key)
density_kg_m3 = 7850.0         # kg/m3, for the sheet's mass. Required.
price_per_kg = "1.10"          # money per kg of the FULL sheet (it is bought whole); optional
                               # when every row used has a price_per_sheet
# The cutting table (from your machine maker's table), at least one row, any order:
#   thickness_mm     sheet thickness, mm
#   speed_mm_min     cutting speed at that thickness, mm/min
#   pierce_s         time of one pierce, s
#   price_per_sheet  (optional) money per sheet of that thickness, used instead of
#                    price_per_kg (`--pricing auto` takes it when given)
cutting = [
    { thickness_mm = 1.0, speed_mm_min = 9000.0, pierce_s = 0.2 },
    { thickness_mm = 2.0, speed_mm_min = 5500.0, pierce_s = 0.3 },
    { thickness_mm = 3.0, speed_mm_min = 4000.0, pierce_s = 0.5, price_per_sheet = "28.00" },
    { thickness_mm = 5.0, speed_mm_min = 2800.0, pierce_s = 1.0 },
]

[materials.stainless]
name = "1.4301 stainless steel"
density_kg_m3 = 7900.0
price_per_kg = "3.80"
cutting = [
    { thickness_mm = 1.0, speed_mm_min = 12000.0, pierce_s = 0.2 },
    { thickness_mm = 2.0, speed_mm_min = 6000.0, pierce_s = 0.3 },
    { thickness_mm = 3.0, speed_mm_min = 3500.0, pierce_s = 0.6 },
]
'''


@click.group(name="shop", help="The shop file of `nesting quote` (machine, rates, materials).")
def command() -> None:
    """The ``shop`` group."""


@command.command(name="init", epilog=EXIT_CODES_HELP, help=(
    "Write a commented template of the shop file to FILE: every key with its unit and "
    "meaning, example values to replace with your own. Then: nesting quote PLAN --config "
    "FILE.\n\nExample: nesting shop init my-shop.toml"))
@click.argument("file", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--overwrite", is_flag=True, help="Replace an existing FILE.")
def init_cmd(file: Path, overwrite: bool) -> None:
    from metro.atomic import atomic_write
    from metro.cliparams import check_output_target

    check_output_target(file, overwrite, option="FILE")
    atomic_write(file, TEMPLATE, exclusive=not overwrite)
    click.echo(f"shop file template written to {file}: replace the example values with your "
               f"own, then run nesting quote PLAN --config {file}")
