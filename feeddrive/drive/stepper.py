"""Advance the analog part of N channels by one CNC period (used by
:mod:`feeddrive.drive.simulate`).

Scheme. Within one period the DAC voltage ``U`` is constant. With ``L = 0`` the
mechanics are first order in ``w`` in either mode (free, or current clamped), so over
a period without a mode change ``w(t)``, the current ``i(t)`` (affine in ``w``) and the
acceleration are *monotone*. Hence a mode change inside the period shows at its ends:

- the clamp engages or releases  <=>  the clamp state at the end differs from the start;
- a moving shaft stops            <=>  ``w`` changes sign;
- a shaft held by stiction stays held for the whole period (``w = 0`` keeps ``i`` constant),
  and a shaft that breaks away moves monotonically in the direction of the net torque.

So each period is first taken in one exact step (matrix exponential, closed form for
``L = 0``); only the channels whose ends show a mode change are redone with ``substeps``
exact sub-steps, the mode chosen at the start of each. Peak current and acceleration
range are exact (endpoints of monotone pieces). With ``L > 0`` the current is a state and
``i(t)``, ``w(t)`` need not be monotone: every period uses the sub-steps.

When only a few channels (up to 24) need sub-steps in a period — the usual case in a big
batch — they are sub-stepped one by one with :func:`feeddrive.drive.scalar_loop.full_step`
(the same operations on Python floats, bit for bit) instead of numpy calls on tiny arrays.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from feeddrive.drive.plant import DriveArrays, propagators
from feeddrive.drive.scalar_loop import channel_constants, full_step

__all__ = ["AnalogStepper"]

#: up to this many channels needing sub-steps in one period go through the scalar step
_SCALAR_EVENTS = 24

_COLS = ((0, 1), (0, 2), (0, 3), (0, 4), (1, 1), (1, 2), (1, 3), (1, 4),
         (2, 1), (2, 2), (2, 3), (2, 4))


def _coefs(mats: np.ndarray) -> list[np.ndarray]:
    return [np.ascontiguousarray(mats[:, a, b]) for a, b in _COLS]


class AnalogStepper:
    """Exact one-period propagation of the analog part, with event sub-steps.

    Parameters
    ----------
    drives : DriveArrays
    ts_s : float
        CNC period.
    substeps : int
        Sub-steps for periods with a mode change (or every period when ``L > 0``).
    current_limit, friction : bool
        Which analog nonlinearities are on.
    """

    def __init__(self, drives: DriveArrays, ts_s: float, *, substeps: int, current_limit: bool,
                 friction: bool) -> None:
        def flat(name: str) -> np.ndarray:
            return np.ascontiguousarray(getattr(drives, name).ravel())

        self.current_limit = current_limit
        self.friction = friction
        self.ns = int(substeps) if (current_limit or friction) else 1
        full = propagators(drives, ts_s)
        sub = propagators(drives, ts_s / self.ns) if self.ns > 1 else full
        self.any_l = bool(full.has_l.any())
        self._channels: dict[int, tuple] = {}   # per-channel floats (few events)
        n = full.has_l.size
        self.p = {
            "free": _coefs(full.free), "clamp": _coefs(full.clamped),
            "sfree": _coefs(sub.free), "sclamp": _coefs(sub.clamped),
            "ci_w": full.current[:, 1].copy(), "ci_u": full.current[:, 3].copy(),
            "di_w": full.didt[:, 1].copy(), "di_i": full.didt[:, 2].copy(),
            "di_u": full.didt[:, 3].copy(), "has_l": full.has_l,
            "imax": flat("imax_a"), "kt": flat("kt_nm_per_a"), "bv": flat("b_nm_s_per_rad"),
            "kg_j": flat("kg_m_per_rad") / flat("j_kgm2"),
            "tf": flat("friction_nm") if friction else np.zeros(n),
        }

    # ------------------------------------------------------------------ one period
    def step(self, x: np.ndarray, w: np.ndarray, cur: np.ndarray, stuck: np.ndarray,
             u: np.ndarray) -> tuple[np.ndarray, ...]:
        """Advance every channel by one period under the held voltage ``u``.

        Returns
        -------
        x, w, cur, stuck : the new state.
        i0, a0 : current and acceleration just after the period starts.
        i1, a1 : the same just before it ends (extremes of the monotone pieces).
        extra : None, or ``(idx, i_peak, a_lo, a_hi, clamped)`` for the channels ``idx``
            that were sub-stepped (their extremes inside the period).
        """
        if self.any_l:
            x1, w1, c1, s1, i0, a0, ipk, alo, ahi, cls = self._substeps(
                self.p, x, w, cur, stuck, u, self.ns)
            return x1, w1, c1, s1, i0, a0, i0, a0, (slice(None), ipk, alo, ahi, cls)
        p = self.p
        imax, kt, bv, kg_j, tf = p["imax"], p["kt"], p["bv"], p["kg_j"], p["tf"]
        i_free = p["ci_w"] * w + p["ci_u"] * u
        i0, u0 = i_free, u
        idx_c = None
        if self.current_limit:
            clamp0 = np.abs(i_free) > imax
            if clamp0.any():  # few channels: their clamped-mode step on a subset
                idx_c = np.flatnonzero(clamp0)
                ilim = np.copysign(imax[idx_c], i_free[idx_c])
                i0, u0 = i_free.copy(), u.copy()
                i0[idx_c] = ilim
                u0[idx_c] = ilim
        p01, _, g0, h0, p11, _, g1, h1 = p["free"][:8]
        hold = None
        if self.friction:
            td = kt * i0 - bv * w
            if stuck.any():
                # moving: tf sign(w); stuck (w = 0): the torque that holds it, at most tf
                ml = tf * np.sign(w) + np.clip(td, -tf, tf) * stuck
                hold = stuck & (np.abs(td) <= tf)
                if not hold.any():
                    hold = None
            else:
                ml = tf * np.sign(w)
            a0 = kg_j * (td - ml)
            x1 = x + p01 * w + g0 * u0 + h0 * ml
            w1 = p11 * w + g1 * u0 + h1 * ml
        else:
            ml = np.zeros(1)
            a0 = kg_j * (kt * i0 - bv * w)
            x1 = x + p01 * w + g0 * u0
            w1 = p11 * w + g1 * u0
        if idx_c is not None:
            c01, _, c0, ch0, c11, _, c1, ch1 = (c[idx_c] for c in p["clamp"][:8])
            mlc = ml[idx_c] if self.friction else 0.0
            x1[idx_c] = x[idx_c] + c01 * w[idx_c] + c0 * u0[idx_c] + ch0 * mlc
            w1[idx_c] = c11 * w[idx_c] + c1 * u0[idx_c] + ch1 * mlc
        if hold is not None:
            x1 = np.where(hold, x, x1)
            w1 = w1 * ~hold
            stuck1 = hold
        else:
            stuck1 = np.zeros(w.shape, dtype=bool) if self.friction else stuck
        event = (w * w1 < 0) if self.friction else None
        if hold is not None:
            event &= ~hold
        i_end = p["ci_w"] * w1 + p["ci_u"] * u
        if self.current_limit:
            clamp1 = np.abs(i_end) > imax
            if idx_c is None:
                if clamp1.any():
                    event = clamp1 if event is None else event | clamp1
            else:
                flip = clamp1 != clamp0
                event = flip if event is None else event | flip
            if clamp1.any():
                i_end = np.where(clamp1, np.copysign(imax, i_end), i_end)
        a1 = kg_j * (kt * i_end - bv * w1 - ml)
        if hold is not None:
            a1 = a1 * ~hold
        extra = None
        if self.ns > 1 and event is not None and event.any():
            idx = np.flatnonzero(event)
            if idx.size <= _SCALAR_EVENTS:
                return self._few_events(idx, x, w, stuck, u, x1, w1, cur, stuck1, i0, a0,
                                        i_end, a1)
            sub = {k: (v[idx] if isinstance(v, np.ndarray) else [c[idx] for c in v])
                   for k, v in p.items() if k not in ("free", "clamp")}
            xs, ws, _, ss, _, _, ips, alos, ahis, cls = self._substeps(
                sub, x[idx], w[idx], cur[idx], stuck[idx], u[idx], self.ns)
            x1[idx], w1[idx] = xs, ws
            if self.friction:
                stuck1 = stuck1.copy()
                stuck1[idx] = ss
            extra = (idx, ips, alos, ahis, cls)
        return x1, w1, cur, stuck1, i0, a0, i_end, a1, extra

    def _few_events(self, idx: np.ndarray, x: np.ndarray, w: np.ndarray, stuck: np.ndarray,
                    u: np.ndarray, x1: np.ndarray, w1: np.ndarray, cur: np.ndarray,
                    stuck1: np.ndarray, i0: np.ndarray, a0: np.ndarray, i_end: np.ndarray,
                    a1: np.ndarray) -> tuple:
        """Sub-step a few channels (``L = 0``) with the scalar full step.

        A handful of channels per period is the common case of a big batch; numpy's
        per-call overhead makes :meth:`_substeps` on them cost ~0.5 ms whatever their
        number, the Python-float version (same operations, bit for bit) ~15 us each.
        Its extremes include the trial step's, which the caller merges anyway.
        """
        cl, fr = self.current_limit, self.friction
        m = idx.size
        ips, alos, ahis = np.empty(m), np.empty(m), np.empty(m)
        cls = np.zeros(m, dtype=bool)
        xs, ws, ss = np.empty(m), np.empty(m), np.zeros(m, dtype=bool)
        cache = self._channels
        for j, (c, xj, wj, sj, uj) in enumerate(zip(idx.tolist(), x[idx].tolist(),
                                                    w[idx].tolist(), stuck[idx].tolist(),
                                                    u[idx].tolist(), strict=True)):
            consts = cache.get(c)
            if consts is None:
                consts = cache[c] = channel_constants(self.p, c)
            xs[j], ws[j], ss[j], _, _, ips[j], alos[j], ahis[j], cls[j] = full_step(
                *consts, cl, fr, self.ns, xj, wj, sj, uj)
        x1[idx], w1[idx] = xs, ws
        if fr:
            stuck1 = stuck1.copy()
            stuck1[idx] = ss
        return x1, w1, cur, stuck1, i0, a0, i_end, a1, (idx, ips, alos, ahis, cls)

    # ------------------------------------------------------------------ sub-steps
    def _substeps(self, p: dict[str, Any], x: np.ndarray, w: np.ndarray, cur: np.ndarray,
                  stuck: np.ndarray, u: np.ndarray, ns: int) -> tuple[np.ndarray, ...]:
        """``ns`` exact sub-steps, the mode (clamp, stiction) chosen at each start."""
        imax, kt, bv, kg_j, tf = p["imax"], p["kt"], p["bv"], p["kg_j"], p["tf"]
        any_l = self.any_l
        has_l = p["has_l"]
        i_peak = np.zeros(w.shape)
        a_lo = np.full(w.shape, np.inf)
        a_hi = np.full(w.shape, -np.inf)
        clamped = np.zeros(w.shape, dtype=bool)
        i_u = p["ci_u"] * u
        i_first = a_first = None
        ml = 0.0
        hold = None
        for s in range(ns + 1):
            i_now = np.where(has_l, cur, p["ci_w"] * w + i_u) if any_l else p["ci_w"] * w + i_u
            u0 = u
            coef = p["sfree"]
            if self.current_limit:
                clamp = np.abs(i_now) > imax
                if any_l:
                    didt = p["di_w"] * w + p["di_i"] * cur + p["di_u"] * u
                    at_lim = (np.abs(cur) >= imax * (1.0 - 1e-12)) & (didt * cur > 0)
                    clamp = np.where(has_l, at_lim, clamp)
                if clamp.any():
                    ilim = np.copysign(imax, i_now)
                    i_now = np.where(clamp, ilim, i_now)
                    u0 = np.where(clamp, ilim, u)
                    clamped |= clamp
                    coef = [np.where(clamp, c, f) for c, f in zip(p["sclamp"], p["sfree"],
                                                                strict=True)]
            if self.friction:
                td = kt * i_now - bv * w
                hold = stuck & (np.abs(td) <= tf)
                ml = np.where(hold, td, tf * np.sign(np.where(stuck, td, w)))
                acc = kg_j * (td - ml)
            else:
                acc = kg_j * (kt * i_now - bv * w)
            np.maximum(i_peak, np.abs(i_now), out=i_peak)
            np.minimum(a_lo, acc, out=a_lo)
            np.maximum(a_hi, acc, out=a_hi)
            if s == 0:
                i_first, a_first = i_now, acc
            if s == ns:  # the end point only contributes to peak and range
                break
            p01, p02, g0, h0, p11, p12, g1, h1, p21, p22, g2, h2 = coef
            x_new = x + p01 * w + g0 * u0
            w_new = p11 * w + g1 * u0
            if any_l:
                x_new += p02 * cur
                w_new += p12 * cur
                cur = p21 * w + p22 * cur + g2 * u0
            if self.friction:
                x_new += h0 * ml
                w_new += h1 * ml
                if any_l:
                    cur = cur + h2 * ml
                stop = hold | (w * w_new < 0)
                x_new = np.where(hold, x, x_new)
                w_new = np.where(stop, 0.0, w_new)
                stuck = stop
            if self.current_limit and any_l:
                cur = np.clip(cur, -imax, imax)
            x, w = x_new, w_new
        return x, w, cur, stuck, i_first, a_first, i_peak, a_lo, a_hi, clamped
