"""The simulation loop compiled with numba: the default engine for ``L = 0``
(feeddrive.drive.simulate).

The same algorithm as :mod:`feeddrive.drive.scalar_loop` (its pure-Python twin and the test
reference), with every period taken in full: measure, control law, DAC, then the analog
part by :func:`feeddrive.drive.scalar_loop.full_step` itself, compiled (one exact step, sub-steps
on a mode change). The IEEE operations are the same and in the same order, so the
engines agree bit for bit (tests); ``np.rint`` is Python's ``round`` (half to even) on
floats.

Compilation. numba compiles :func:`_run` on first use (about 2 s) and caches the machine
code next to this file, or in the user's cache folder when the installed package is not
writable (numba's own fallback); later processes load it in milliseconds. Nothing here
is imported until a simulation runs, so the CLIs start as fast as before.

Why numba: the loop is sequential in time (quantisation and the clamp make every period
depend on the last), so numpy cannot vectorise it over time; in plain Python a period
costs ~2 us per channel, compiled ~40 ns. That is what brings one 6 s run to well over
100x faster than python-control's ``input_output_response`` and a 1000-set batch to a
fraction of a second (``benchmarks/bench_simulate.py``).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numba import njit

from feeddrive.drive.scalar_loop import COEF_COLUMNS, CONSTANTS, MODES, full_step

__all__ = ["run_compiled", "channel_arrays"]


def _jit(**options: Any) -> Any:
    """``numba.njit`` with the on-disk cache, or without it where numba finds no writable
    folder for it (it then raises at decoration): compiled anew in each process."""
    def decorate(fn: Any) -> Any:
        try:
            return njit(cache=True, **options)(fn)
        except RuntimeError:
            return njit(**options)(fn)
    return decorate


def channel_arrays(p: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """An AnalogStepper's ``p`` as the kernel's arrays: constants (N, 7), modes (N, 4, 6);
    row ``c`` holds what :func:`feeddrive.drive.scalar_loop.channel_constants` gives for ``c``."""
    cst = np.ascontiguousarray(np.stack([np.asarray(p[k], dtype=float) for k in CONSTANTS],
                                        axis=1))
    coef = np.stack([np.stack([p[m][j] for j in COEF_COLUMNS], axis=1) for m in MODES],
                    axis=1)
    return cst, np.ascontiguousarray(coef, dtype=float)


#: the scalar engine's full step (one function for both engines), compiled
_full_step = _jit()(full_step)


@_jit()
def _run(r, v, gains, cst, coef, flags, ns, delay, bound, check_every,  # noqa: PLR0912
         rec_x, rec_w, rec_u, rec_i, rec_a, peak_i, limited, a_lo, a_hi, diverged_k, bad_k):
    """All channels over all periods (feeddrive.drive.scalar_loop._run_channel, every period full).

    ``r``, ``v`` (K, B or 1, A): reference [m], [m/s]; channel ``c`` is set ``c // A``,
    axis ``c % A`` (a single row is shared by every set). ``gains`` (N, 7): kp, kd_ts,
    kff, blu, kc, umax, code_max; ``flags``: current limit, friction, encoder
    quantisation, DAC quantisation, DAC saturation.

    Time is the outer loop and the channels the inner one, so that the records (K, N)
    are written row by row (a channel-outer loop writes them with a stride of N values,
    which costs a cache miss per value in a big batch). Channels are independent: the
    order changes no number.
    """
    k_n, nr, na = r.shape
    n = rec_x.shape[1]
    cl, fr_, enc, dq, ds = flags[0], flags[1], flags[2], flags[3], flags[4]
    row = np.zeros(n, dtype=np.int64)      # the reference row of each channel
    col = np.zeros(n, dtype=np.int64)
    x = np.empty(n)
    w = np.zeros(n)
    stuck = np.full(n, fr_)
    e_prev = np.empty(n)
    alive = np.ones(n, dtype=np.bool_)
    pipe = np.zeros((max(delay, 1), n))
    for c in range(n):
        br, ax = divmod(c, na)
        row[c] = 0 if nr == 1 else br
        col[c] = ax
        blu = gains[c, 3]
        x[c] = r[0, row[c], ax]
        e_prev[c] = x[c] - (blu * np.rint(x[c] / blu) if enc else x[c])
        peak_i[c] = 0.0
        a_lo[c] = np.inf
        a_hi[c] = -np.inf
        limited[c] = False
    jp = 0
    for k0 in range(0, k_n, check_every):
        k1 = min(k0 + check_every, k_n)
        for k in range(k0, k1):
            for c in range(n):
                if not alive[c]:
                    continue
                g = gains[c]
                kp, kd_ts, kff, blu, kc, umax, code_max = g[0], g[1], g[2], g[3], g[4], \
                    g[5], g[6]
                xc, wc = x[c], w[c]
                e = r[k, row[c], col[c]] - (blu * np.rint(xc / blu) if enc else xc)
                u = kp * e
                if kd_ts != 0.0:
                    u = u + kd_ts * (e - e_prev[c])
                    e_prev[c] = e
                if kff != 0.0:
                    u = u + kff * v[k, row[c], col[c]]
                if dq:
                    code = np.rint(u / kc)
                    if ds:
                        if code < -code_max:
                            code = -code_max
                        elif code > code_max - 1.0:
                            code = code_max - 1.0
                    u = code * kc
                elif ds:
                    if u < -umax:
                        u = -umax
                    elif u > umax:
                        u = umax
                if delay > 0:
                    held = pipe[jp, c]
                    pipe[jp, c] = u
                    u = held
                rec_x[k, c] = xc
                rec_w[k, c] = wc
                rec_u[k, c] = u
                x1, w1, s1, i0, a0, ipk, lo, hi, clamped = _full_step(
                    cst[c], coef[c], cl, fr_, ns, xc, wc, stuck[c], u)
                x[c], w[c], stuck[c] = x1, w1, s1
                rec_i[k, c] = i0
                rec_a[k, c] = a0
                if ipk > peak_i[c]:
                    peak_i[c] = ipk
                if lo < a_lo[c]:
                    a_lo[c] = lo
                if hi > a_hi[c]:
                    a_hi[c] = hi
                if clamped and cl:
                    limited[c] = True
            if delay > 0:
                jp = (jp + 1) % delay
        for c in range(n):
            if alive[c] and (not (abs(r[k1 - 1, row[c], col[c]] - x[c]) <= bound[c])
                             or not math.isfinite(w[c])):
                alive[c] = False
                bad_k[c] = k1 - 1
                diverged_k[c] = max(0, k1 - check_every)
                # its later records are left as they are: zeroed by the caller from
                # diverged_k on


def run_compiled(*, r: np.ndarray, v: np.ndarray, stepper: Any, nl: Any,
                 gains: dict[str, Any], ts_s: float, delay: int, bound: np.ndarray,
                 check_every: int, rec: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Run every channel over all periods; fill ``rec`` (K, N) arrays in place.

    The signature and the result of :func:`feeddrive.drive.scalar_loop.run_scalar`: ``r``,
    ``v`` are (K, B or 1, A); returns peak current, clamp flag, acceleration range, the
    divergence step per channel (K where none) and the step a divergence was detected.
    """
    k_n, n = rec["x"].shape
    out = {"peak_i": np.zeros(n), "limited": np.zeros(n, dtype=bool),
           "a_lo": np.full(n, np.inf), "a_hi": np.full(n, -np.inf),
           "diverged_k": np.full(n, k_n, dtype=np.int64), "bad_k": np.full(n, k_n, np.int64)}
    cst, coef = channel_arrays(stepper.p)
    g = np.ascontiguousarray(np.stack([np.broadcast_to(np.asarray(gains[k], dtype=float), (n,))
                                       for k in ("kp", "kd_ts", "kff", "blu", "kc", "umax",
                                                 "code_max")], axis=1))
    flags = np.array([nl.current_limit, nl.friction, nl.encoder_quantisation,
                      nl.dac_quantisation, nl.dac_saturation], dtype=np.bool_)
    _run(np.ascontiguousarray(r), np.ascontiguousarray(v), g, cst, coef, flags,
         int(stepper.ns), int(delay), np.ascontiguousarray(bound, dtype=float),
         int(check_every), rec["x"], rec["w"], rec["u"], rec["i"], rec["a"], out["peak_i"],
         out["limited"], out["a_lo"], out["a_hi"], out["diverged_k"], out["bad_k"])
    return out
