"""Test-suite set-up shared by all packages: headless plotting, no stray figures.

BLAS threads are limited to one: the suite's linear algebra is small, and on a loaded 2-core
machine OpenBLAS's thread start-up made such calls 20-30x slower.
"""

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import matplotlib  # noqa: E402
import pytest  # noqa: E402
from hypothesis import HealthCheck, settings  # noqa: E402

matplotlib.use("Agg")

# Data generation speed says nothing about the code under test; on a loaded machine it
# tripped the "too slow" health check. Every other health check stays on.
# CI (CI=true) runs the examples of a fixed seed so that a landing does not hinge on luck;
# local runs keep exploring new examples.
settings.register_profile("laserkit", suppress_health_check=[HealthCheck.too_slow],
                          derandomize=bool(os.environ.get("CI")))
settings.load_profile("laserkit")


@pytest.fixture(autouse=True)
def _close_figures():
    """Close every matplotlib figure a test left open."""
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


def _pdf_text(path):
    """The text of a PDF written by matplotlib with the core fonts (metro.report.pdf): every
    string shown by Tj in the (zlib-compressed) content streams, one string a line, page by
    page. No PDF library needed; a test-only reader of what the toolkit writes."""
    import re
    import zlib

    data = path.read_bytes()
    pages = []
    for stream in re.findall(rb"stream\r?\n(.*?)\r?\nendstream", data, re.S):
        try:
            content = zlib.decompress(stream)
        except zlib.error:
            continue
        strings = re.findall(rb"\(((?:\\.|[^\\)])*)\)\s*Tj", content)
        if strings:
            text = [re.sub(rb"\\(.)", rb"\1", s).decode("latin-1") for s in strings]
            pages.append("\n".join(text))
    return pages


@pytest.fixture
def pdf_text():
    """``pdf_text(path)``: the pages' text of a PDF report, one shown string a line."""
    return _pdf_text
