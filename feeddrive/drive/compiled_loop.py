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

from feeddrive.drive.loop_state import CHECK_EVERY, check_blocks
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
def _run(r, v, gains, cst, coef, flags, ns, delay, bound, blocks, k_off, check_every,  # noqa
         x, w, stuck, e_prev, alive, pipe, jp0,
         rec_x, rec_w, rec_u, rec_i, rec_a, peak_i, limited, a_lo, a_hi, diverged_k, bad_k):
    """All channels over one chunk (feeddrive.drive.scalar_loop._run_channel, every period
    full), from the carried state ``x, w, stuck, e_prev, alive, pipe`` (updated in place;
    returns the delay line's new index).

    ``r``, ``v`` (K, B or 1, A): reference [m], [m/s]; channel ``c`` is set ``c // A``,
    axis ``c % A`` (a single row is shared by every set). ``gains`` (N, 7): kp, kd_ts,
    kff, blu, kc, umax, code_max; ``flags``: current limit, friction, encoder
    quantisation, DAC quantisation, DAC saturation. ``blocks`` (M, 3): the chunk's
    periods as ``k0, k1, check`` (:func:`feeddrive.drive.loop_state.check_blocks`);
    ``k_off``: the global index of the chunk's first period. ``peak_i``, ``a_lo``,
    ``a_hi``, ``limited``: this chunk's extremes (set here).

    Time is the outer loop and the channels the inner one, so that the records (K, N)
    are written row by row (a channel-outer loop writes them with a stride of N values,
    which costs a cache miss per value in a big batch). Channels are independent: the
    order changes no number.
    """
    nr, na = r.shape[1], r.shape[2]
    n = rec_x.shape[1]
    cl, fr_, enc, dq, ds = flags[0], flags[1], flags[2], flags[3], flags[4]
    row = np.zeros(n, dtype=np.int64)      # the reference row of each channel
    col = np.zeros(n, dtype=np.int64)
    for c in range(n):
        br, ax = divmod(c, na)
        row[c] = 0 if nr == 1 else br
        col[c] = ax
        peak_i[c] = 0.0
        a_lo[c] = np.inf
        a_hi[c] = -np.inf
        limited[c] = False
    jp = jp0
    for b in range(blocks.shape[0]):
        k0, k1, check = blocks[b, 0], blocks[b, 1], blocks[b, 2]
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
        if check:
            kg = k_off + k1 - 1            # the global index of the checked period
            for c in range(n):
                if alive[c] and (not (abs(r[k1 - 1, row[c], col[c]] - x[c]) <= bound[c])
                                 or not math.isfinite(w[c])):
                    alive[c] = False
                    bad_k[c] = kg
                    diverged_k[c] = max(0, kg + 1 - check_every)
                    # its later records are left as they are: zeroed by the caller from
                    # diverged_k on
    return jp


def run_compiled(*, r: np.ndarray, v: np.ndarray, stepper: Any, nl: Any,
                 gains: dict[str, Any], delay: int, bound: np.ndarray, state: Any,
                 last: bool, rec: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Run every channel over one chunk from ``state`` (:class:`.loop_state.LoopState`,
    updated); fill ``rec`` (K, N) arrays in place.

    The signature and the result of :func:`feeddrive.drive.scalar_loop.run_scalar`: ``r``,
    ``v`` are (K, B or 1, A); returns the chunk's peak current, clamp flag and
    acceleration range per channel (the divergence is recorded in ``state``).
    """
    k_n, n = rec["x"].shape
    out = {"peak_i": np.zeros(n), "limited": np.zeros(n, dtype=bool),
           "a_lo": np.full(n, np.inf), "a_hi": np.full(n, -np.inf)}
    cst, coef = channel_arrays(stepper.p)
    g = np.ascontiguousarray(np.stack([np.broadcast_to(np.asarray(gains[k], dtype=float), (n,))
                                       for k in ("kp", "kd_ts", "kff", "blu", "kc", "umax",
                                                 "code_max")], axis=1))
    flags = np.array([nl.current_limit, nl.friction, nl.encoder_quantisation,
                      nl.dac_quantisation, nl.dac_saturation], dtype=np.bool_)
    blocks = np.array(check_blocks(state.k_done, k_n, last), dtype=np.int64).reshape(-1, 3)
    state.jp = int(_run(
        np.ascontiguousarray(r), np.ascontiguousarray(v), g, cst, coef, flags,
        int(stepper.ns), int(delay), np.ascontiguousarray(bound, dtype=float), blocks,
        int(state.k_done), CHECK_EVERY, state.x, state.w, state.stuck, state.e_prev,
        state.alive, state.pipe, int(state.jp), rec["x"], rec["w"], rec["u"], rec["i"],
        rec["a"], out["peak_i"], out["limited"], out["a_lo"], out["a_hi"],
        state.diverged_k, state.bad_k))
    return out
