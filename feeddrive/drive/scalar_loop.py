"""The simulation loop in plain Python floats for a few channels (see feeddrive.drive.simulate).

For one or two channels numpy's per-call overhead (about a microsecond per operation)
dominates: the loop of :mod:`feeddrive.drive.simulate` costs ~100 operations per period. This
module runs the *same* algorithm (same operations in the same order, see
:class:`feeddrive.drive.stepper.AnalogStepper`) channel by channel with Python floats. Only
for ``L = 0`` (the first-order mechanics); the caller falls back to the vector loop
otherwise. Tests check both paths agree.

Speed. Per period the loop does only what the *dynamics* need; everything that is a
function of the recorded state is reconstructed afterwards with numpy, bit for bit the
same IEEE operations:

- the common period — shaft moving, current inside the clamp at both ends, no event —
  takes a fast path: the exact step with ``Ml = Kf sign(w)`` folded into precomputed
  constants, no function calls (comparisons instead of ``min``/``max``/``sign``);
- a shaft held by stiction for the whole period (``w = 0`` stays) is another fast path
  (the position is held, only its index is remembered);
- any other period (clamp at the start or the end, stiction deciding, a mode change
  needing sub-steps) runs the full step (:func:`full_step`), which records its own
  current, acceleration and extremes;
- only ``x``, ``w`` and ``u`` are recorded per period; the current and acceleration
  at the period starts and the extremes at the period ends of the fast periods are
  computed vectorised from ``w_k``, ``u_k`` and ``w_{k+1}`` after the loop;
- the divergence check runs every ``check_every`` periods as an outer loop (no modulo
  per period); a diverged channel stops there (its signals are zero from the detection
  on and its metrics NaN anyway).
"""

from __future__ import annotations

import math
from collections import deque
from typing import Any

import numpy as np

from feeddrive.drive.loop_state import CHECK_EVERY, check_blocks

__all__ = ["CONSTANTS", "MODES", "channel_constants", "full_step", "run_scalar"]


#: the order of a channel's constants in ``cst`` (see :func:`channel_constants`)
CONSTANTS = ("ci_w", "ci_u", "imax", "kt", "bv", "kg_j", "tf")
#: the order of its propagator rows in ``coef``, each ``p01, p03, p04, p11, p13, p14``
MODES = ("free", "clamp", "sfree", "sclamp")
#: which of a propagator's 12 coefficients (AnalogStepper's ``_COLS``) the full step uses
COEF_COLUMNS = (0, 2, 3, 4, 6, 7)


def channel_constants(p: dict[str, Any], c: int) -> tuple[tuple[float, ...], tuple]:
    """The constants of channel ``c`` of an AnalogStepper's ``p`` as Python floats:
    ``cst`` (:data:`CONSTANTS`) and ``coef`` (:data:`MODES`, six coefficients each)."""
    cst = tuple(float(p[k][c]) for k in CONSTANTS)
    coef = tuple(tuple(float(p[m][j][c]) for j in COEF_COLUMNS) for m in MODES)
    return cst, coef


def full_step(cst, coef, cl, fr_, ns, x, w, stuck, u):  # noqa: ANN001, ANN201, PLR0912, PLR0915
    """One period in full (AnalogStepper.step + _substeps, L = 0) for one channel.

    ``cst``, ``coef``: :func:`channel_constants` (tuples) or the rows of
    :func:`feeddrive.drive.compiled_loop.channel_arrays` (arrays): this one function is the
    scalar engine's full step in Python and, compiled by numba, the compiled engine's
    (so it keeps to what numba compiles: no dicts, no calls to Python functions).

    Returns ``x1, w1, stuck1, i0, a0, i_peak, a_lo, a_hi, clamped``.
    """
    ci_w, ci_u, imax, kt, bv, kg_j, tf = cst[0], cst[1], cst[2], cst[3], cst[4], cst[5], cst[6]
    i_free = ci_w * w + ci_u * u
    clamp0 = cl and abs(i_free) > imax
    if clamp0:
        i0 = math.copysign(imax, i_free)
        u0 = i0
        m = coef[1]
    else:
        i0 = i_free
        u0 = u
        m = coef[0]
    p01, g0, h0, p11, g1, h1 = m[0], m[1], m[2], m[3], m[4], m[5]
    hold = False
    if fr_:
        td = kt * i0 - bv * w
        sign_w = 1.0 if w > 0.0 else (-1.0 if w < 0.0 else 0.0)
        ml = tf * sign_w + min(max(td, -tf), tf) * (1.0 if stuck else 0.0)
        hold = stuck and abs(td) <= tf
        a0 = kg_j * (td - ml)
        x1 = x + p01 * w + g0 * u0 + h0 * ml
        w1 = p11 * w + g1 * u0 + h1 * ml
        if hold:
            x1 = x
            w1 = 0.0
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
    lo = min(a0, a1)
    hi = max(a0, a1)
    if ns > 1 and event:
        sf = coef[2]
        sc = coef[3]
        xs, ws, st = x, w, stuck
        i_u = ci_u * u
        for s in range(ns + 1):
            i_now = ci_w * ws + i_u
            u0 = u
            q = sf
            if cl and abs(i_now) > imax:
                i_now = math.copysign(imax, i_now)
                u0 = i_now
                clamped = True
                q = sc
            mls = 0.0
            hs = False
            if fr_:
                td = kt * i_now - bv * ws
                hs = st and abs(td) <= tf
                if hs:
                    mls = td
                else:
                    ref = td if st else ws
                    mls = tf * (1.0 if ref > 0.0 else (-1.0 if ref < 0.0 else 0.0))
                acc = kg_j * (td - mls)
            else:
                acc = kg_j * (kt * i_now - bv * ws)
            ipk = max(ipk, abs(i_now))
            lo = min(lo, acc)
            hi = max(hi, acc)
            if s == ns:
                break
            xn = xs + q[0] * ws + q[1] * u0
            wn = q[3] * ws + q[4] * u0
            if fr_:
                xn += q[2] * mls
                wn += q[5] * mls
                stop = hs or ws * wn < 0
                if hs:
                    xn = xs
                if stop:
                    wn = 0.0
                st = stop
            xs, ws = xn, wn
        x1, w1, stuck1 = xs, ws, st
    return x1, w1, stuck1, i0, a0, ipk, lo, hi, clamped


def run_scalar(*, r: np.ndarray, v: np.ndarray, stepper: Any, nl: Any, gains: dict[str, Any],
               delay: int, bound: np.ndarray, state: Any, last: bool,
               rec: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Run every channel over one chunk from ``state`` (:class:`.loop_state.LoopState`,
    updated); fill ``rec`` (K, N) arrays in place.

    ``r``, ``v``: reference position [m] and velocity [m/s], (K, B, A) or (K, 1, A) for
    a reference shared by the B sets. Returns the chunk's peak current, clamp flag and
    acceleration range per channel (the divergence is recorded in ``state``).
    """
    k_n, n = rec["x"].shape
    shape = (k_n, n // r.shape[2], r.shape[2])
    r = np.broadcast_to(r, shape).reshape(k_n, n)
    v = np.broadcast_to(v, shape).reshape(k_n, n)
    out = {"peak_i": np.zeros(n), "limited": np.zeros(n, dtype=bool),
           "a_lo": np.full(n, np.inf), "a_hi": np.full(n, -np.inf)}
    blocks = check_blocks(state.k_done, k_n, last)
    for c in range(n):
        if state.alive[c]:
            _run_channel(c, r=r, v=v, stepper=stepper, nl=nl, gains=gains, delay=delay,
                         bound=bound, blocks=blocks, state=state, rec=rec, out=out)
    if delay:
        state.jp = (state.jp + k_n) % delay
    return out


def _run_channel(c: int, *, r: np.ndarray, v: np.ndarray, stepper: Any, nl: Any,
                 gains: dict[str, Any], delay: int, bound: np.ndarray, blocks: list,
                 state: Any, rec: dict[str, np.ndarray], out: dict[str, np.ndarray]) -> None:
    p = stepper.p
    ns = stepper.ns
    cl, fr_ = bool(nl.current_limit), bool(nl.friction)
    enc, dq, ds = bool(nl.encoder_quantisation), bool(nl.dac_quantisation), \
        bool(nl.dac_saturation)
    g = {k: float(a[c]) for k, a in gains.items()}
    kp, kd_ts, kff = g["kp"], g["kd_ts"], g["kff"]
    blu, kc, umax, code_max = g["blu"], g["kc"], g["umax"], g["code_max"]
    code_hi = code_max - 1.0
    use_kd, use_kff = kd_ts != 0.0, kff != 0.0
    cst, coef = channel_constants(p, c)
    ci_w, ci_u, imax, kt, bv, _, tf = cst
    # the fast path needs |i| <= imax at both ends; without the clamp any current is fine
    imax_fast = imax if cl else math.inf
    p01, g0, h0, p11, g1, h1 = coef[0]
    # Ml = tf sign(w) on a moving shaft: h0 * Ml and h1 * Ml for w > 0 and w < 0
    h0p, h1p = h0 * tf, h1 * tf
    h0m, h1m = h0 * -tf, h1 * -tf
    if not fr_:
        h0p = h1p = h0m = h1m = 0.0
    sign_ev = ns > 1 and fr_    # a speed reversal is an event that needs sub-steps
    rc, vc = r[:, c].tolist(), v[:, c].tolist()
    bnd = float(bound[c])
    x, w, stuck = float(state.x[c]), float(state.w[c]), bool(state.stuck[c])
    e_prev = float(state.e_prev[c])
    k_off = state.k_done
    jp = state.jp
    pipe = deque(state.pipe[(jp + i) % delay, c].item() for i in range(delay))
    xs_, ws_, us_ = [], [], []
    rxa, rwa, rua = xs_.append, ws_.append, us_.append
    holds = []
    holda = holds.append
    full_k, full_rec = [], []
    fka, fra = full_k.append, full_rec.append
    k_stop = r.shape[0]
    for k0, k1, check in blocks:
        for k in range(k0, k1):
            # ---- measure, control law, DAC (as in feeddrive.drive.simulate)
            e = rc[k] - (blu * round(x / blu) if enc else x)
            u = kp * e
            if use_kd:
                u = u + kd_ts * (e - e_prev)
                e_prev = e
            if use_kff:
                u = u + kff * vc[k]
            if dq:
                code = round(u / kc)
                if ds:
                    if code < -code_max:
                        code = -code_max
                    elif code > code_hi:
                        code = code_hi
                u = code * kc
            elif ds:
                if u < -umax:
                    u = -umax
                elif u > umax:
                    u = umax
            if delay:
                pipe.append(u)
                u = pipe.popleft()
            rxa(x)
            rwa(w)
            rua(u)
            # ---- one period: fast paths, else the full step
            # (a stuck shaft has w == 0 exactly: stiction and sub-steps set w = 0.0)
            i_free = ci_w * w + ci_u * u
            if -imax_fast <= i_free <= imax_fast:
                if w > 0.0:
                    x1 = x + p01 * w + g0 * u + h0p
                    w1 = p11 * w + g1 * u + h1p
                    i_end = ci_w * w1 + ci_u * u
                    # w > 0: the speed changes sign iff w1 < 0 (w1 >= 0 decides quickly)
                    if -imax_fast <= i_end <= imax_fast and (
                            w1 >= 0.0 or not sign_ev or w * w1 >= 0.0):
                        x, w = x1, w1
                        continue
                elif w < 0.0:
                    x1 = x + p01 * w + g0 * u + h0m
                    w1 = p11 * w + g1 * u + h1m
                    i_end = ci_w * w1 + ci_u * u
                    if -imax_fast <= i_end <= imax_fast and (
                            w1 <= 0.0 or not sign_ev or w * w1 >= 0.0):
                        x, w = x1, w1
                        continue
                elif stuck:
                    if -tf <= kt * i_free - bv * w <= tf:
                        holda(k)        # held by stiction: x, w = 0 and stuck unchanged
                        continue
                else:
                    x1 = x + p01 * w + g0 * u
                    w1 = p11 * w + g1 * u
                    i_end = ci_w * w1 + ci_u * u
                    if -imax_fast <= i_end <= imax_fast:
                        x, w = x1, w1
                        continue
            x, w, stuck, *rest = full_step(cst, coef, cl, fr_, ns, x, w, stuck, u)
            fka(k)
            fra(rest)
        if check and (not (abs(rc[k1 - 1] - x) <= bnd) or not math.isfinite(w)):
            kg = k_off + k1 - 1
            state.bad_k[c] = kg
            state.diverged_k[c] = max(0, kg + 1 - CHECK_EVERY)
            state.alive[c] = False
            k_stop = k1      # signals are zeroed from diverged_k on, metrics are NaN
            break
    state.x[c], state.w[c], state.stuck[c], state.e_prev[c] = x, w, stuck, e_prev
    if delay:   # the delay line as the ring the other engines keep (index jp + k_n)
        jn = (jp + r.shape[0]) % delay
        for i, u_held in enumerate(pipe):
            state.pipe[(jn + i) % delay, c] = u_held
    _finish(c, k_stop, xs_, ws_, us_, w, holds, full_k, full_rec, cst, fr_, cl, rec, out)


def _finish(c: int, k_stop: int, xs_: list, ws_: list, us_: list, w_end: float,
            holds: list, full_k: list, full_rec: list, cst: tuple, fr_: bool, cl: bool,
            rec: dict[str, np.ndarray], out: dict[str, np.ndarray]) -> None:
    """Reconstruct i0, a0 and the extremes of the fast periods; fill the records."""
    x = np.array(xs_)
    w = np.array(ws_)
    u = np.array(us_)
    w1 = np.empty_like(w)
    w1[:-1] = w[1:]
    w1[-1:] = w_end
    ci_w, ci_u, _, kt, bv, kg_j, tf = cst
    # the moving fast path (AnalogStepper.step without clamp and stiction)
    i0 = ci_w * w + ci_u * u
    ml = tf * np.sign(w)
    a0 = kg_j * (kt * i0 - bv * w - ml)
    i_end = ci_w * w1 + ci_u * u
    a1 = kg_j * (kt * i_end - bv * w1 - ml)
    ipk = np.maximum(np.abs(i0), np.abs(i_end))
    lo, hi = np.minimum(a0, a1), np.maximum(a0, a1)
    if holds:   # held by stiction: a = 0 throughout, i constant
        hk = np.asarray(holds)
        a0[hk] = 0.0
        ipk[hk] = np.abs(i0[hk])
        lo[hk] = 0.0
        hi[hk] = 0.0
    limited = False
    if full_k:
        fk = np.asarray(full_k)
        f_i0, f_a0, f_pk, f_lo, f_hi, f_cl = np.array(full_rec, dtype=float).T
        i0[fk], a0[fk], ipk[fk], lo[fk], hi[fk] = f_i0, f_a0, f_pk, f_lo, f_hi
        limited = bool(f_cl.any())
    rec["x"][:k_stop, c] = x
    rec["w"][:k_stop, c] = w
    rec["u"][:k_stop, c] = u
    rec["i"][:k_stop, c] = i0
    rec["a"][:k_stop, c] = a0
    out["peak_i"][c] = max(0.0, float(ipk.max()))
    out["a_lo"][c] = float(lo.min())
    out["a_hi"][c] = float(hi.max())
    out["limited"][c] = limited and cl
