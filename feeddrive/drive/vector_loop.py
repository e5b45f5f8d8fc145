"""The simulation loop as numpy operations over all channels (the ``"vector"`` engine of
:mod:`feeddrive.drive.simulate`; the only one for ``L > 0``).

One chunk of periods from a :class:`feeddrive.drive.loop_state.LoopState` (updated in
place), the records written into ``rec`` (K, N). The same operations as the other two
engines (:mod:`.scalar_loop`, :mod:`.compiled_loop`), so they agree to rounding (tests).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from feeddrive.drive.loop_state import CHECK_EVERY

__all__ = ["run_vector"]


def run_vector(*, r: np.ndarray, v: np.ndarray, stepper: Any, nl: Any, gains: dict[str, Any],
               delay: int, bound: np.ndarray, state: Any, last: bool,
               rec: dict[str, np.ndarray], imax_lim: np.ndarray,
               on_diverge: str) -> dict[str, np.ndarray]:
    """Run every channel over one chunk; returns the chunk's extremes (as the other
    engines). With ``on_diverge="raise"`` the loop stops at the first check that finds a
    channel diverged (``state.bad_k`` says which; the caller raises)."""
    rec_x, rec_w, rec_i, rec_u, rec_a = rec["x"], rec["w"], rec["i"], rec["u"], rec["a"]
    k_n, n = rec_x.shape
    rbs = (n // r.shape[2], r.shape[2])
    kp, kd_ts, kff = gains["kp"], gains["kd_ts"], gains["kff"]
    blu, kc, umax = gains["blu"], gains["kc"], gains["umax"]
    code_lo, code_hi = -gains["code_max"], gains["code_max"] - 1.0
    use_kd, use_kff = bool(np.any(kd_ts)), bool(np.any(kff))
    x, w, cur, stuck, e_prev = state.x, state.w, state.cur, state.stuck, state.e_prev
    pipe, jp = state.pipe, state.jp
    k_off = state.k_done
    diverged = state.diverged
    peak_i = np.zeros(n)
    i1_max = np.zeros(n)
    limited = np.zeros(n, dtype=bool)
    a_lo = np.full(n, np.inf)
    a_hi = np.full(n, -np.inf)

    def r_at(k: int) -> np.ndarray:
        return np.broadcast_to(r[k], rbs).reshape(n)

    for k in range(k_n):
        # np.rint is what np.round does for decimals = 0, without its wrapper
        xm = blu * np.rint(x / blu) if nl.encoder_quantisation else x
        e = (r[k] - xm.reshape(rbs)).reshape(n)
        u = kp * e
        if use_kd:
            u += kd_ts * (e - e_prev)
        if use_kff:
            u += kff * np.broadcast_to(v[k], rbs).reshape(n)
        e_prev = e
        if nl.dac_quantisation:
            code = np.rint(u / kc)
            if nl.dac_saturation:   # = np.clip(code, -code_max, code_max - 1)
                np.minimum(np.maximum(code, code_lo, out=code), code_hi, out=code)
            u = code * kc
        elif nl.dac_saturation:
            u = np.clip(u, -umax, umax)
        if delay:
            held = pipe[jp].copy()
            pipe[jp] = u
            u = held
            jp = (jp + 1) % delay
        rec_x[k] = x
        rec_w[k] = w
        rec_u[k] = u
        x, w, cur, stuck, i0, a0, i1, a1, extra = stepper.step(x, w, cur, stuck, u)
        rec_i[k] = i0
        rec_a[k] = a0
        abs_i1 = np.abs(i1)
        np.maximum(peak_i, abs_i1, out=peak_i)
        np.maximum(i1_max, abs_i1, out=i1_max)   # any(|i1| >= lim) at the end
        np.minimum(a_lo, a1, out=a_lo)
        np.maximum(a_hi, a1, out=a_hi)
        if extra is not None:
            idx_e, ipk, alo, ahi, cls = extra
            peak_i[idx_e] = np.maximum(peak_i[idx_e], ipk)
            a_lo[idx_e] = np.minimum(a_lo[idx_e], alo)
            a_hi[idx_e] = np.maximum(a_hi[idx_e], ahi)
            limited[idx_e] |= cls
        g = k_off + k
        if g % CHECK_EVERY == CHECK_EVERY - 1 or (last and k == k_n - 1):
            bad = ~(np.abs(r_at(k) - x) <= bound) | ~np.isfinite(w)
            bad &= ~diverged
            if bad.any():
                state.bad_k[bad] = g
                state.diverged_k[bad] = max(0, g - CHECK_EVERY + 1)
                state.alive[bad] = False
                diverged = diverged | bad
                if on_diverge == "raise":
                    k_n = k + 1
                    break
            if diverged.any():
                x = np.where(diverged, r_at(k), x)
                w = np.where(diverged, 0.0, w)
                cur = np.where(diverged, 0.0, cur)
    state.x, state.w, state.cur, state.stuck, state.e_prev = x, w, cur, stuck, e_prev
    state.jp = jp
    # extremes at the starts of the (monotone) periods, reduced once;
    # max |i| as max(max i, -min i): no (K, N) temporary
    abs_i = np.maximum(rec_i[:k_n].max(0), -rec_i[:k_n].min(0))
    peak_i = np.maximum(peak_i, abs_i)
    a_lo = np.minimum(a_lo, rec_a[:k_n].min(0))
    a_hi = np.maximum(a_hi, rec_a[:k_n].max(0))
    if nl.current_limit:
        limited |= (abs_i >= imax_lim) | (i1_max >= imax_lim)
    return {"peak_i": peak_i, "limited": limited, "a_lo": a_lo, "a_hi": a_hi}
