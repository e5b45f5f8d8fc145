"""The one inertia rule in the thesis report (issue 15 item 2; feeddrive.machine.inertia_rule).

Every simulation runs with the total inertia Jt (eq. 3.35); the constants that reproduce the
thesis's own tau = 3.0 ms (the rotor's J in tau_m, 3.10) are computed under its assumption
and say so. References: docs/thesis.md (tau = 3.0009 ms, zeta 0.50 at Kp = 20480) and the
closed forms tau = alpha R J / (R B + Kt Kemf), zeta = 1 / (2 sqrt(Kv tau)) with the text's
data (J = 26e-4, Jt = 53.0884e-4 kg m2, 4.15; alpha = 0.76954; Kv = 327.49 1/s).
"""

import math

import pytest

from feeddrive.commands.validate import summary_lines
from feeddrive.machine.inertia_rule import (
    DEFAULT_INERTIA,
    THESIS_ASSUMPTION,
    check_inertia,
)
from feeddrive.machine.params import load_machine
from feeddrive.validate.report import INERTIA_RULE, constant_rows

ALPHA, R, B, KT, KE, KV = 0.7695376237, 0.18, 0.75e-4, 0.6, 0.2, 327.4930927


def _tau(j):
    return ALPHA * R * j / (R * B + KT * KE)


@pytest.fixture(scope="module")
def rows():
    return {r.id: r for r in constant_rows(load_machine("mazak-stx48"))}


def test_thesis_constants_are_its_assumption_and_say_so(rows):
    tau, zeta = rows["tau"], rows["zeta_15000"]
    assert tau.ours == pytest.approx(_tau(26e-4), rel=1e-8) and tau.verdict == "agrees"
    assert zeta.ours == pytest.approx(1 / (2 * math.sqrt(KV * _tau(26e-4))), rel=1e-8)
    for r in (tau, zeta):
        assert THESIS_ASSUMPTION in r.reason
    # beside it, the physics: tau 6.127 ms and zeta 0.353 with Jt
    assert f"τ = {_tau(53.088431e-4) * 1e3:.4g} ms" in tau.reason
    assert f"ζ = {1 / (2 * math.sqrt(KV * _tau(53.088431e-4))):.3f}" in zeta.reason
    assert "ζ = 0.353" in zeta.reason
    assert all(THESIS_ASSUMPTION not in r.reason for k, r in rows.items()
               if k not in INERTIA_RULE["thesis_assumption_rows"])


def test_the_report_states_the_rule():
    assert INERTIA_RULE["simulations"] == DEFAULT_INERTIA == "total"
    doc = {"machine": "m", "quick": True, "counts": {}, "notes": [], "rows": [],
           "inertia": INERTIA_RULE}
    assert ("  inertia: total (Jt) in every simulation; tau, zeta_15000: "
            f"{THESIS_ASSUMPTION}") in summary_lines(doc)


def test_one_message_for_a_bad_inertia():
    from feeddrive.errors import InputError

    with pytest.raises(InputError, match=r"^inertia: expected one of total, motor, got 'rotor'$"):
        check_inertia("rotor")
