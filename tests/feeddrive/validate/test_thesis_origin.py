"""Which thesis values the text prints and which are derived here (issue 15, item 5).

Reference: docs/thesis.md, "Numbers the text gives": alpha, tau and K1 are "Derived (not
printed in the text, computed from its data)", and Kv and the damping ratio come from the
project's reading of the units; every other constant of the table is printed.
"""

import pytest

from feeddrive.commands.validate import markdown, summary_lines
from feeddrive.errors import InputError
from feeddrive.machine.params import load_machine
from feeddrive.validate.report import Row, constant_rows, input_rows

DERIVED = {"alpha", "tau", "K1", "Kv_2000", "Kv_15000", "zeta_15000"}


@pytest.fixture(scope="module")
def rows():
    m = load_machine("mazak-stx48")
    return input_rows(m) + constant_rows(m)


def test_derived_constants_are_marked_and_printed_ones_are_not(rows):
    origin = {r.id: r.thesis_origin for r in rows if r.kind == "constant"}
    assert {k for k, v in origin.items() if v == "derived"} == DERIVED
    assert origin["Ub"] == origin["Ka"] == origin["Kp_15000"] == "printed"
    assert all(r.thesis_origin == "printed" for r in rows if r.kind == "input")
    for r in rows:
        d = r.to_dict()
        assert d["thesis_origin"] == r.thesis_origin
        if r.id in DERIVED:
            assert r.verdict == "agrees"  # the counts stay those of the README
            assert r.reason.startswith("not printed in the text: derived here")


def test_text_and_markdown_say_derived(rows):
    doc = {"machine": "m", "quick": True, "counts": {}, "notes": [],
           "rows": [r.to_dict() for r in rows]}
    text = "\n".join(summary_lines(doc))
    assert "alpha                  derived 0.7695 1; ours" in text
    assert "Ub                     thesis 85.57 V; ours" in text
    md = markdown(doc)
    assert "| 0.7695 *(derived)* |" in md and "| 85.57 |" in md


def test_row_rejects_an_unknown_origin():
    with pytest.raises(InputError, match="thesis_origin: expected one of printed, derived"):
        Row(id="a", kind="constant", quantity="q", source="s", thesis=1.0, ours=1.0, unit="",
            verdict="agrees", thesis_origin="guessed")
