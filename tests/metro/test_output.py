"""``metro.output.fmt_number``: what the text outputs print for a number (#16 item 7)."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from metro.output import fmt_number


@pytest.mark.parametrize(("value", "resolution", "text"), [
    (4.89e-16, 1e-4, "0"),          # round-off of an exact zero (metro compare printed it)
    (-4.89e-16, 1e-4, "0"),         # no "-0"
    (-5.505e-05, 1e-4, "-0.0001"),  # above half the resolution: one step of it
    (0.1652, 1e-4, "0.1652"),
    (-245.04, 1e-4, "-245"),        # 4 significant digits, trailing zeros dropped
    (258.2, 1e-4, "258.2"),
    (12345.6, 1e-4, "12346"),       # fixed point, no 1.235e+04
    (-3.277e-05, 1e-6, "-0.000033"),
    (None, 1e-4, "-"), (math.nan, 1e-4, "-"), (math.inf, 1e-4, "-"),
])
def test_known_values(value, resolution, text):
    assert fmt_number(value, resolution=resolution) == text


@given(st.floats(min_value=-1e6, max_value=1e6, allow_nan=False))
def test_never_an_exponent_and_within_half_a_step(value):
    text = fmt_number(value, resolution=1e-4)
    assert "e" not in text and text != "-0"
    # the printed value is the number to 4 significant digits or to 1e-4, whichever is
    # coarser (half a unit of the last digit kept)
    digits_step = 10.0 ** (math.floor(math.log10(abs(value))) - 3) if value else 0.0
    assert abs(float(text) - value) <= max(1e-4, digits_step) / 2 * (1 + 1e-9) + 1e-12
