"""The one inertia rule (issue 15 item 2): which inertia the mechanics of a feed axis use.

``"total"`` (:data:`DEFAULT_INERTIA`, every command's and every API function's default): the
axis's total inertia at the motor shaft Jt of eq. 3.35 (rotor, coupling, screw, table mass;
53.09e-4 kg m² on the thesis's X axis, 4.15) is in the mechanics and in the speed loop's
tau_m = R Jt / (R B + Kt Kemf); tau = 6.14 ms there. It is what the load sees.

``"motor"`` (:data:`THESIS_INERTIA`): the rotor's own J only (26e-4 kg m²), the thesis's
model of chapter 3 (J in 3.8-3.10 is "the motor inertia moment"; sec. 4.1 gives the motor's
catalogue tau_m = 0.004 s), so tau = 3.0 ms. It leaves half the axis inertia out of the
mechanics; the toolkit uses it only where it reproduces a number the thesis derived from
that tau, and labels it :data:`THESIS_ASSUMPTION`.

Only :mod:`feeddrive.errors` is imported, so the CLI's option definitions can use it.
"""

from __future__ import annotations

from feeddrive.errors import InputError

__all__ = ["INERTIAS", "DEFAULT_INERTIA", "THESIS_INERTIA", "THESIS_ASSUMPTION",
           "check_inertia"]

#: the valid values, the default first
INERTIAS = ("total", "motor")
#: the default of every command and API function: the physics
DEFAULT_INERTIA = "total"
#: the inertia behind the thesis's tau = 3.0 ms
THESIS_INERTIA = "motor"
#: how a value computed with :data:`THESIS_INERTIA` is labelled in outputs and reports
THESIS_ASSUMPTION = "the thesis's assumption (τ = 3.0 ms, rotor inertia only)"


def check_inertia(inertia: object) -> str:
    """``inertia`` if it is one of :data:`INERTIAS`, else :class:`InputError` listing them.

    >>> check_inertia("total")
    'total'
    """
    if inertia not in INERTIAS:
        raise InputError(f"inertia: expected one of {', '.join(INERTIAS)}, got {inertia!r}")
    return str(inertia)
