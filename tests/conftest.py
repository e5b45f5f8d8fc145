"""Test-suite set-up shared by all packages: headless plotting, no stray figures."""

import matplotlib
import pytest

matplotlib.use("Agg")


@pytest.fixture(autouse=True)
def _close_figures():
    """Close every matplotlib figure a test left open."""
    yield
    import matplotlib.pyplot as plt

    plt.close("all")
