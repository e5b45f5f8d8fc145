"""The simulation loop in plain Python floats for a few channels (see feeddrive.simulate).

For one or two channels numpy's per-call overhead (about a microsecond per operation)
dominates: the loop of :mod:`feeddrive.simulate` costs ~100 operations per period. This
module runs the *same* algorithm (same operations in the same order, see
:class:`feeddrive.stepper.AnalogStepper`) channel by channel with Python floats, which is
several times faster for N <= 4. Only for ``L = 0`` (the first-order mechanics); the
caller falls back to the vector loop otherwise. Tests check both paths agree.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["run_scalar"]


def _sign(x: float) -> float:
    return (x > 0.0) - (x < 0.0)


def run_scalar(*, r: np.ndarray, v: np.ndarray, stepper: Any, nl: Any, gains: dict[str, Any],
               ts_s: float, delay: int, bound: np.ndarray, check_every: int,
               rec: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Run every channel over all periods; fill ``rec`` (K, N) arrays in place.

    Returns peak current, clamp flag, acceleration range, the divergence step per
    channel (K where none) and the first step a divergence was detected.
    """
    k_n, n = r.shape
    p = stepper.p
    ns = stepper.ns
    cl, fr_ = nl.current_limit, nl.friction
    out = {"peak_i": np.zeros(n), "limited": np.zeros(n, dtype=bool),
           "a_lo": np.full(n, np.inf), "a_hi": np.full(n, -np.inf),
           "diverged_k": np.full(n, k_n, dtype=np.int64), "bad_k": np.full(n, k_n, np.int64)}
    for c in range(n):
        g = {k: float(a[c]) for k, a in gains.items()}
        kp, kd_ts, kff = g["kp"], g["kd_ts"], g["kff"]
        blu, kc, umax, code_max = g["blu"], g["kc"], g["umax"], g["code_max"]
        use_kd, use_kff = kd_ts != 0.0, kff != 0.0
        ci_w, ci_u = float(p["ci_w"][c]), float(p["ci_u"][c])
        imax, kt, bv, kg_j, tf = (float(p[k][c]) for k in ("imax", "kt", "bv", "kg_j", "tf"))
        f01, _, f0, fh0, f11, _, f1, fh1 = (float(a[c]) for a in p["free"][:8])
        c01, _, c0, ch0, c11, _, c1, ch1 = (float(a[c]) for a in p["clamp"][:8])
        s01, _, s0, sh0, s11, _, s1, sh1 = (float(a[c]) for a in p["sfree"][:8])
        z01, _, z0, zh0, z11, _, z1, zh1 = (float(a[c]) for a in p["sclamp"][:8])
        rc, vc = r[:, c].tolist(), v[:, c].tolist()
        bnd = float(bound[c])
        x, w, stuck = rc[0], 0.0, bool(fr_)
        e_prev = None
        pipe = [0.0] * delay
        peak, lim, alo, ahi = 0.0, False, math.inf, -math.inf
        rx, rw, ri, ru, ra = (rec[k] for k in ("x", "w", "i", "u", "a"))
        dead = False
        for k in range(k_n):
            xm = blu * round(x / blu) if nl.encoder_quantisation else x
            e = rc[k] - xm
            if e_prev is None:
                e_prev = e
            u = kp * e
            if use_kd:
                u = u + kd_ts * (e - e_prev)
            if use_kff:
                u = u + kff * vc[k]
            e_prev = e
            if nl.dac_quantisation:
                code = float(round(u / kc))
                if nl.dac_saturation:
                    code = min(max(code, -code_max), code_max - 1.0)
                u = code * kc
            elif nl.dac_saturation:
                u = min(max(u, -umax), umax)
            if delay:
                pipe.append(u)
                u = pipe.pop(0)
            rx[k, c] = x
            rw[k, c] = w
            ru[k, c] = u
            # ---- one period (AnalogStepper.step, L = 0)
            i_free = ci_w * w + ci_u * u
            i0 = u0 = None
            clamp0 = cl and abs(i_free) > imax
            if clamp0:
                i0 = u0 = math.copysign(imax, i_free)
                p01, g0, h0, p11, g1, h1 = c01, c0, ch0, c11, c1, ch1
            else:
                i0, u0 = i_free, u
                p01, g0, h0, p11, g1, h1 = f01, f0, fh0, f11, f1, fh1
            hold = False
            if fr_:
                td = kt * i0 - bv * w
                ml = tf * _sign(w) + min(max(td, -tf), tf) * stuck
                hold = stuck and abs(td) <= tf
                a0 = kg_j * (td - ml)
                x1 = x + p01 * w + g0 * u0 + h0 * ml
                w1 = p11 * w + g1 * u0 + h1 * ml
                if hold:
                    x1, w1 = x, 0.0
                event = (not hold) and w * w1 < 0
            else:
                ml = 0.0
                a0 = kg_j * (kt * i0 - bv * w)
                x1 = x + p01 * w + g0 * u0
                w1 = p11 * w + g1 * u0
                event = False
            stuck1 = hold if fr_ else stuck
            i_end = ci_w * w1 + ci_u * u
            clamped = False
            if cl:
                clamp1 = abs(i_end) > imax
                event = event or (clamp1 != clamp0)
                clamped = clamp0 or clamp1
                if clamp1:
                    i_end = math.copysign(imax, i_end)
            a1 = 0.0 if hold else kg_j * (kt * i_end - bv * w1 - ml)
            ipk = max(abs(i0), abs(i_end))
            lo, hi = min(a0, a1), max(a0, a1)
            if ns > 1 and event:
                # ---- sub-steps (AnalogStepper._substeps, L = 0)
                xs, ws, st = x, w, stuck
                i_u = ci_u * u
                for s in range(ns + 1):
                    i_now = ci_w * ws + i_u
                    u0 = u
                    q01, q0, qh0, q11, q1, qh1 = s01, s0, sh0, s11, s1, sh1
                    if cl and abs(i_now) > imax:
                        i_now = u0 = math.copysign(imax, i_now)
                        clamped = True
                        q01, q0, qh0, q11, q1, qh1 = z01, z0, zh0, z11, z1, zh1
                    if fr_:
                        td = kt * i_now - bv * ws
                        hs = st and abs(td) <= tf
                        mls = td if hs else tf * _sign(td if st else ws)
                        acc = kg_j * (td - mls)
                    else:
                        acc = kg_j * (kt * i_now - bv * ws)
                    ipk = max(ipk, abs(i_now))
                    lo, hi = min(lo, acc), max(hi, acc)
                    if s == ns:
                        break
                    xn = xs + q01 * ws + q0 * u0
                    wn = q11 * ws + q1 * u0
                    if fr_:
                        xn += qh0 * mls
                        wn += qh1 * mls
                        stop = hs or ws * wn < 0
                        if hs:
                            xn = xs
                        if stop:
                            wn = 0.0
                        st = stop
                    xs, ws = xn, wn
                x1, w1, stuck1 = xs, ws, st
            ri[k, c] = i0
            ra[k, c] = a0
            peak = max(peak, ipk)
            alo, ahi = min(alo, lo), max(ahi, hi)
            lim = lim or clamped
            x, w, stuck = x1, w1, stuck1
            if k % check_every == check_every - 1 or k == k_n - 1:
                bad = not (abs(rc[k] - x) <= bnd) or not math.isfinite(w)
                if bad and not dead:
                    dead = True
                    out["bad_k"][c] = k
                    out["diverged_k"][c] = max(0, k - check_every + 1)
                if dead:
                    x, w = rc[k], 0.0
        out["peak_i"][c], out["limited"][c] = peak, lim
        out["a_lo"][c], out["a_hi"][c] = alo, ahi
    return out
