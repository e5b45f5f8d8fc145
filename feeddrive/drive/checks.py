"""Is each channel's linear sampled-data loop stable? Checked before a simulation runs.

With DAC saturation and the current clamp on, an unstable position loop does not
diverge: it settles into a limit cycle of millimetres at full voltage, and a run would
return that as if it were a result (Kp = 1e9 gave ``diverged = False`` and a 3.6 mm
"following error"). So :func:`feeddrive.drive.simulate.simulate` checks the gains first,
on the loop the simulator runs with every nonlinearity off: the analog part's exact
one-period propagator (:func:`feeddrive.drive.plant.propagators`, free mode), the control
law of eq. 3.23 on the sampled error, ``delay`` periods of computation delay. With r = 0
its state ``z = (x, w, i, x_{k-1}, u_{k-d} .. u_{k-1})`` advances as ``z' = M z``; the loop
is stable when every eigenvalue of ``M`` lies inside the unit circle. The feed-forward
acts on the reference only and cannot change it.

(The commands check the same with a step probe on the simulator,
:func:`feeddrive.drive.stability.check_loop_stable`; both agree with the ZOH closed form.)
"""

from __future__ import annotations

import logging
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.drive.plant import DriveArrays, propagators
from feeddrive.errors import ComputationError

__all__ = ["loop_spectral_radius", "check_gains"]

log = logging.getLogger(__name__)

#: a pole with |z| above 1 + this is unstable (|z| = 1: kp = 0, the open integrator)
_MARGIN = 1e-9


def loop_spectral_radius(drives: DriveArrays, *, ts_s: float,
                         delay: int = 0) -> NDArray[np.float64]:
    """Largest |pole| of each channel's linear sampled-data loop, shape (B, A).

    Example
    -------
    >>> import math
    >>> d = DriveArrays.from_constants(ka=8.557, kth_v_s_per_rad=0.007, r_ohm=0.18,
    ...     kt_nm_per_a=0.6, ke_v_s_per_rad=0.2, j_kgm2=0.26e-2, kg_m_per_rad=0.01/2/math.pi,
    ...     imax_a=132, blu_m=4e-6, dac_bits=16, umax_v=10, kp_v_per_m=[[833.3], [1e9]])
    >>> [bool(r < 1) for r in loop_spectral_radius(d, ts_s=1e-3)[:, 0]]
    [True, False]
    """
    nb, na = drives.ka.shape
    f = propagators(drives, float(ts_s)).free          # (N, 3, 5): x, w, i <- x, w, i, u, Ml
    n = f.shape[0]
    kp = drives.kp_v_per_m.ravel()
    kd_ts = drives.kd_v_s_per_m.ravel() / float(ts_s)
    d = int(delay)
    m = 4 + d
    u_row = np.zeros((n, m))          # u_k = kp e_k + kd_ts (e_k - e_{k-1}), e = -x
    u_row[:, 0] = -(kp + kd_ts)
    u_row[:, 3] = kd_ts
    applied = u_row
    if d:
        applied = np.zeros((n, m))
        applied[:, 4] = 1.0            # the oldest value of the delay line
    mat = np.zeros((n, m, m))
    mat[:, :3, :3] = f[:, :, :3]
    mat[:, :3, :] += f[:, :, 3, None] * applied[:, None, :]
    mat[:, 3, 0] = 1.0                 # x_{k-1}' = x_k
    for j in range(d - 1):
        mat[:, 4 + j, 5 + j] = 1.0     # the delay line moves on
    if d:
        mat[:, 3 + d, :] = u_row       # and takes the new command
    with np.errstate(all="ignore"):
        finite = np.isfinite(mat).all(axis=(1, 2))
        rho = np.full(n, np.inf)
        if finite.any():
            rho[finite] = np.abs(np.linalg.eigvals(mat[finite])).max(axis=-1)
    return rho.reshape(nb, na)


def check_gains(drives: DriveArrays, *, ts_s: float, nonlinear: Any, delay: int,
                on_diverge: str) -> NDArray[np.bool_]:
    """Raise (``on_diverge="raise"``) or return the channels (N,) whose linear loop is
    unstable (``"mark"``: the caller marks them diverged from t = 0; logged at INFO).

    Raises
    ------
    ComputationError
        ``simulation diverged: parameter set b, axis a: its linear sampled-data loop is
        unstable ...``.
    """
    rho = loop_spectral_radius(drives, ts_s=ts_s, delay=delay).ravel()
    bad = ~(rho <= 1.0 + _MARGIN)
    if not bad.any():
        return bad
    nb, na = drives.ka.shape
    c = int(np.flatnonzero(bad)[0])
    bset, bax = divmod(c, na)
    kv = float(drives.kv_per_s.ravel()[c])
    limit = " (with DAC saturation and the current clamp it would only show a limit " \
        "cycle, not a result)" if (nonlinear.dac_saturation or nonlinear.current_limit) \
        else ""
    message = (f"simulation diverged: parameter set {bset}, axis {drives.axes[bax]}: its "
               f"linear sampled-data loop is unstable (largest closed-loop pole |z| = "
               f"{rho[c]:.4g} > 1 at Ts = {ts_s:g} s, Kv = {kv:.4g} 1/s){limit}; lower kp "
               "or kd")
    if on_diverge == "raise":
        raise ComputationError(message)
    log.info("%s%s", message, f" ({int(bad.sum())} of {bad.size} channels)"
                if bad.sum() > 1 else "")
    return bad
