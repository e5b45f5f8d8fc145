"""The state a simulation carries from one time chunk to the next (feeddrive.drive.simulate).

A run cut into chunks of any lengths equals the run in one piece bit for bit when each
chunk starts from exactly what the last one left: the analog state (position, speed,
current, whether the shaft is held by stiction), the controller's memory (the last
following error for the derivative term, the delay line of the computation delay and
where it stands), the divergence bookkeeping and the running extremes. The divergence
check runs every ``CHECK_EVERY`` periods of the *whole* run (the global sample index
decides, not the chunk's), and at the very last sample.

:class:`LoopState` holds that state for the N = B x A channels; the engines
(:mod:`.compiled_loop`, :mod:`.scalar_loop`, :mod:`.vector_loop`) read it at the start of a
chunk and leave it updated at the end.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["CHECK_EVERY", "NO_K", "LoopState", "check_blocks"]

#: the divergence check runs after every CHECK_EVERY-th period of the whole run
CHECK_EVERY = 16
#: "no divergence" in :attr:`LoopState.bad_k` / :attr:`LoopState.diverged_k`
NO_K = np.iinfo(np.int64).max


class LoopState:
    """Carried state of N channels between chunks (arrays of shape (N,); mutable).

    Attributes
    ----------
    x, w, cur : position [m], motor speed [rad/s], current [A] (used with L > 0).
    stuck : shaft held by stiction.
    e_prev : last following error [m] (derivative term).
    pipe : (max(delay, 1), N) the computation-delay line; ``jp`` its read/write index.
    k_done : periods simulated so far (the global index of the next chunk's first one).
    alive : channels still simulated (a diverged one stops, with ``on_diverge="mark"``).
    bad_k : sample of the check that found a channel diverged (:data:`NO_K`: none).
    diverged_k : first sample of that check's block (signals are zero from it on).
    peak_i, a_lo, a_hi, limited : peak |current|, acceleration range and whether the
        current clamp acted, over the periods so far.
    """

    def __init__(self, r0_m: NDArray[np.float64], *, blu_m: NDArray[np.float64],
                 encoder: bool, friction: bool, delay: int) -> None:
        n = r0_m.shape[0]
        self.x = np.array(r0_m, dtype=float)
        self.w = np.zeros(n)
        self.cur = np.zeros(n)
        self.stuck = np.full(n, bool(friction))
        # e at k = 0 with x = r: the kd term starts at 0
        self.e_prev = self.x - (blu_m * np.rint(self.x / blu_m) if encoder else self.x)
        self.pipe = np.zeros((max(int(delay), 1), n))
        self.jp = 0
        self.k_done = 0
        self.alive = np.ones(n, dtype=bool)
        self.bad_k = np.full(n, NO_K, dtype=np.int64)
        self.diverged_k = np.full(n, NO_K, dtype=np.int64)
        self.peak_i = np.zeros(n)
        self.a_lo = np.full(n, np.inf)
        self.a_hi = np.full(n, -np.inf)
        self.limited = np.zeros(n, dtype=bool)

    @property
    def diverged(self) -> NDArray[np.bool_]:
        """Channels found diverged so far."""
        return self.bad_k != NO_K

    def merge_extremes(self, peak_i: NDArray, a_lo: NDArray, a_hi: NDArray,
                       limited: NDArray) -> None:
        """Fold one chunk's extremes into the running ones (max and min are exact)."""
        np.maximum(self.peak_i, peak_i, out=self.peak_i)
        np.minimum(self.a_lo, a_lo, out=self.a_lo)
        np.maximum(self.a_hi, a_hi, out=self.a_hi)
        self.limited |= limited


def check_blocks(k_off: int, k_n: int, last: bool,
                 every: int = CHECK_EVERY) -> list[tuple[int, int, bool]]:
    """The chunk's periods ``0 .. k_n - 1`` (global ``k_off + k``) as blocks ``(k0, k1,
    check)``: each block ends at a global check point (every ``every``-th period) or at
    the chunk's end; ``check`` says whether the divergence check runs after it (a check
    point, or the run's last period when ``last``)."""
    out = []
    k0 = 0
    while k0 < k_n:
        k1 = min(k0 + every - (k_off + k0) % every, k_n)
        out.append((k0, k1, (k_off + k1) % every == 0 or (last and k1 == k_n)))
        k0 = k1
    return out
