"""Image scale bounds (issue #18): --px-per-mm 1e-300 is refused, not a ZeroDivisionError."""

import pytest

from metro.resources import data_path
from nesting.errors import InputError
from nesting.read import raster_scale
from nesting.read.raster import read_plan_image


@pytest.mark.parametrize("value", [1e-300, 1e-9, 1e9, float("inf"), float("nan")])
def test_px_per_mm_bounded(value):
    with pytest.raises(InputError, match="px_per_mm: expected a number"):
        read_plan_image(data_path("samples/thesis-plan.png"), px_per_mm=value)


def test_px_per_mm_option_bounded():
    from click.testing import CliRunner

    from nesting.cli import cli as main

    res = CliRunner().invoke(main, ["analyze", str(data_path("samples/thesis-plan.png")),
                                    "--px-per-mm", "1e-300"])
    assert res.exit_code == 2 and f"{raster_scale.MIN_PX_PER_MM:g}" in res.output
