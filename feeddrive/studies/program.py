"""Simulate a whole part program on both axes and evaluate it feature by feature.

:func:`simulate_program` runs the batch simulator (:func:`feeddrive.drive.simulate.simulate`) on
the planned reference of a program (:func:`feeddrive.cnc.reference.sample_plan`) for the X and Y
drives, computes the contour error of every sample (:func:`feeddrive.contour.error.contour_error`,
sign ``+`` left of the direction of travel) and returns a :class:`ProgramSimulation`;
:func:`feature_table` reports each cut feature: every arc (radius error, roundness), every
corner between two cutting moves (deviation) and every straight (largest deviation).

Splitting at standstills (``split="auto"``, the default)
--------------------------------------------------------
The simulator steps all its parameter sets at once, so a long program runs much faster
as several pieces side by side. A program is split only at the end of a standstill of at
least ``settle_s`` (dwells at pierces, long stops). Each piece but the first starts
``run_in_s`` (default ``15 / Kv``) of motion before its standstill, at rest on the
reference (as the simulator starts), and the run-in samples are discarded: the start
mismatch decays with ``exp(-Kv t)`` while the axes move, so that they reach the
standstill in the state the whole run would have. With the linear model (``ideal``)
split and whole runs agree to 1e-6 µm; with friction the axes stop somewhere inside the
stiction band, and the runs agree within one BLU (measured 0.2-1.6 µm with the
mazak-stx48 preset, BLU 4 µm). ``split="none"`` runs the program in one piece.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from feeddrive.cnc.arc import Arc
from feeddrive.cnc.path import Line
from feeddrive.cnc.plan import Plan
from feeddrive.cnc.reference import ReferencePath
from feeddrive.errors import InputError

__all__ = ["ProgramSimulation", "feature_table", "simulate_program", "split_points"]

SPLITS = ("auto", "none")
#: channel-periods per simulated chunk (bounded memory: a few signals of 8 MB each)
_CHUNK_VALUES = 1 << 20
_MIN_CHUNK = 1024
#: samples per contour-error evaluation
_CONTOUR_BLOCK = 1 << 18


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class ProgramSimulation:
    """The simulated program.

    Attributes
    ----------
    plan : Plan
    reference : ReferencePath
    x_mm, y_mm : (K,) mm
        Simulated tool position.
    following_error_um : (2, K) µm
        Reference minus position, X and Y.
    current_a : (2, K) A
        Motor currents, X and Y.
    contour_error_um : (K,) µm
        Signed distance to the nearest programmed element (+ left of travel); for the
        samples of the cut (:attr:`cutting`) the nearest cutting element (rapid and
        beam-off moves are not part of the part), for the others any element.
    contour_element : (K,) int
        Index (in ``plan.moves``) of that nearest element.
    kv_per_s : (x, y)
        Loop gains as simulated [1/s].
    ideal : bool
        Linear model (no quantisation, saturation, friction, current limit).
    n_pieces : int
        Pieces the program was simulated in (see the module docstring).
    """

    plan: Plan
    reference: ReferencePath
    x_mm: NDArray[np.float64]
    y_mm: NDArray[np.float64]
    following_error_um: NDArray[np.float64]
    current_a: NDArray[np.float64]
    contour_error_um: NDArray[np.float64]
    contour_element: NDArray[np.int64]
    kv_per_s: tuple[float, float]
    ideal: bool
    n_pieces: int

    @property
    def cutting(self) -> NDArray[np.bool_]:
        """Samples on cutting moves (beam on, feed move, in motion)."""
        r = self.reference
        cut = np.array([pm.move.cutting for pm in self.plan.moves])
        return cut[r.segment] & r.moving

    def summary(self) -> dict[str, Any]:
        """JSON-safe figures: contour error on the cut, following error, currents."""
        cut = self.cutting
        ce = self.contour_error_um[cut] if cut.any() else np.zeros(1)
        return {
            "n_samples": self.reference.n_samples,
            "duration_s": float(self.reference.t_s[-1]),
            "ts_s": self.reference.ts_s,
            "n_pieces": self.n_pieces,
            "ideal": self.ideal,
            "kv_per_s": {"x": self.kv_per_s[0], "y": self.kv_per_s[1]},
            "contour_error_um": {"max_abs": float(np.max(np.abs(ce))),
                                 "max": float(np.max(ce)), "min": float(np.min(ce)),
                                 "rms": float(np.sqrt(np.mean(ce * ce)))},
            "following_error_um": {
                "x_max": float(np.max(np.abs(self.following_error_um[0]))),
                "y_max": float(np.max(np.abs(self.following_error_um[1])))},
            "peak_current_a": {"x": float(np.max(np.abs(self.current_a[0]))),
                               "y": float(np.max(np.abs(self.current_a[1])))},
        }


def split_points(reference: ReferencePath, *, settle_s: float, pieces: int) -> list[int]:
    """Sample indices where the program may be cut into pieces (see the module docstring).

    Parameters
    ----------
    reference : ReferencePath
    settle_s : float
        Standstill needed before a cut [s].
    pieces : int
        Wanted number of pieces (at most; fewer when there are not enough standstills).

    Returns
    -------
    list of int
        Start indices of the pieces, beginning with 0.
    """
    k_n = reference.n_samples
    n_settle = max(1, int(math.ceil(settle_s / reference.ts_s)))
    still = ~reference.moving
    # run length of the standstill ending at each sample
    idx = np.arange(k_n)
    last_move = np.maximum.accumulate(np.where(~still, idx, -1))
    run = idx - last_move
    # a cut at k: samples k - n_settle .. k all still, and motion resumes right after k
    nxt_moving = np.append(reference.moving[1:], False)
    cand = np.flatnonzero((run >= n_settle) & nxt_moving)
    starts = [0]
    target = k_n / max(1, pieces)
    for k in cand:
        if k - starts[-1] >= target and k_n - k >= target / 2:
            starts.append(int(k))
    return starts


def _still_run(reference: ReferencePath) -> NDArray[np.int64]:
    """Number of still samples before each sample (0 where moving)."""
    idx = np.arange(reference.n_samples)
    last_move = np.maximum.accumulate(np.where(reference.moving, idx, -1))
    return idx - last_move


def simulate_program(plan: Plan, reference: ReferencePath, machine: Any, *,
                     kp: float | dict[str, float] | None = None,
                     kd: float | dict[str, float] | None = None,
                     kff: float | dict[str, float] | None = None,
                     ideal: bool = False, split: str = "auto", max_pieces: int = 64,
                     settle_s: float | None = None, run_in_s: float | None = None,
                     substeps: int = 4, progress: bool = False,
                     chunk_samples: int | None = None) -> ProgramSimulation:
    """Simulate the X and Y drives over a planned program.

    Parameters
    ----------
    plan : Plan
        From :func:`feeddrive.cnc.plan.plan_program`.
    reference : ReferencePath
        ``sample_plan(plan, ts_s=machine.cnc.ts_s)``.
    machine : feeddrive.machine.params.Machine
        Axes ``x`` and ``y`` are simulated.
    kp, kd, kff : float or {"x": ..., "y": ...}, optional
        Panel settings replacing the preset's (eq. 3.23).
    ideal : bool
        Linear model (all nonlinearities off).
    split : {"auto", "none"}
        Run long programs in pieces cut at standstills (module docstring).
    max_pieces : int
        Upper bound of pieces with ``split="auto"``.
    settle_s : float, optional
        Standstill needed for a cut [s]; default ``max(0.2, 10 / Kv)``.
    run_in_s : float, optional
        Motion simulated before each piece's standstill and then discarded [s]; default
        ``15 / Kv``.
    substeps : int
        Sub-steps of the analog part per period (friction, current clamp).
    progress : bool
        tqdm progress bar on stderr (on programs longer than one chunk).
    chunk_samples : int, optional
        Periods simulated at a time (every piece side by side); default about 10^6
        channel-periods per chunk. The result does not depend on it (bit for bit).

    Returns
    -------
    ProgramSimulation

    Raises
    ------
    InputError
        Unknown ``split``, a reference not sampled at the machine's period.
    ComputationError
        The simulation diverged (unstable gains).
    """
    from feeddrive.contour.error import contour_error
    from feeddrive.drive.simulate import DriveArrays, drives_from_machine
    from feeddrive.drive.stream import simulate_chunks

    if split not in SPLITS:
        raise InputError(f"split: expected one of {', '.join(SPLITS)}, got {split!r}")
    if chunk_samples is not None and (isinstance(chunk_samples, bool) or
                                      int(chunk_samples) != chunk_samples or chunk_samples < 1):
        raise InputError(f"chunk_samples: expected an integer >= 1, got {chunk_samples!r}")
    ts = machine.cnc.ts_s
    if not math.isclose(reference.ts_s, ts, rel_tol=1e-12):
        raise InputError(f"reference: sampled at {reference.ts_s} s, the machine's CNC "
                         f"period is {ts} s")
    drives = drives_from_machine(machine, axes=("x", "y"), kp=kp, kd=kd, kff=kff,
                                 duty="cutting")
    kv = tuple(float(v) for v in drives.kv_per_s[0])
    if settle_s is None:
        settle_s = max(0.2, 10.0 / max(min(kv), 1e-9))
    r = reference
    k_n = r.n_samples
    starts = split_points(r, settle_s=settle_s, pieces=max_pieces) if split == "auto" \
        else [0]
    ends = starts[1:] + [k_n]
    # each piece but the first starts earlier (run-in), at rest on the reference, so that
    # the state it reaches at its own start is the one the whole run would have
    if run_in_s is None:
        run_in_s = 15.0 / max(min(kv), 1e-9)
    n_run = int(math.ceil(max(run_in_s, 0.0) / ts))
    n_still = _still_run(r)
    firsts = [0] + [max(0, s - int(n_still[s]) - n_run) for s in starts[1:]]
    n_p = len(starts)
    kc = max(e - f for f, e in zip(firsts, ends, strict=True))
    batch = DriveArrays.stack([drives] * n_p) if n_p > 1 else drives
    n_chan = 2 * n_p
    step = int(chunk_samples) if chunk_samples is not None else max(
        _MIN_CHUNK, _CHUNK_VALUES // n_chan)
    pos, fe, cur = np.empty((2, k_n)), np.empty((2, k_n)), np.empty((2, k_n))
    span = np.broadcast_to(np.array([np.ptp(r.x_mm), np.ptp(r.y_mm)]), (n_p, 2))

    def piece_chunks():   # (n_p, 2, chunk) local periods a..b of every piece, padded
        for a in range(0, kc, step):
            b = min(a + step, kc)
            ref, vel = np.empty((n_p, 2, b - a)), np.zeros((n_p, 2, b - a))
            for p, (f, e) in enumerate(zip(firsts, ends, strict=True)):
                m, g = max(0, min(b, e - f) - a), f + a   # after its end: held, at rest
                ref[p, 0], ref[p, 1] = r.x_mm[e - 1], r.y_mm[e - 1]
                ref[p, 0, :m], ref[p, 1, :m] = r.x_mm[g:g + m], r.y_mm[g:g + m]
                vel[p, 0, :m], vel[p, 1, :m] = r.vx_mm_s[g:g + m], r.vy_mm_s[g:g + m]
            yield ref, vel

    bar = None
    if progress and kc > step:
        import sys

        from tqdm import tqdm

        bar = tqdm(total=kc, file=sys.stderr, unit="step", leave=False)
    try:
        a = 0
        for res in simulate_chunks(batch, piece_chunks(), ts_s=ts, span_mm=span, ideal=ideal,
                                   substeps=substeps, periods=kc):
            b = a + res.t_s.size
            for p, (f, st, e) in enumerate(zip(firsts, starts, ends, strict=True)):
                # this piece's kept samples st..e-1 are local st-f..e-f-1
                lo, hi = max(a, st - f), min(b, e - f)
                if hi > lo:
                    g = slice(f + lo, f + hi)
                    pos[:, g] = res.position_mm[p, :, lo - a:hi - a]
                    fe[:, g] = res.following_error_um[p, :, lo - a:hi - a]
                    cur[:, g] = res.current_a[p, :, lo - a:hi - a]
            if bar is not None:
                bar.update(b - a)
            a = b
    finally:
        if bar is not None:
            bar.close()
    segs = [pm.move.segment for pm in plan.moves]
    err_um, element = np.empty(k_n), np.empty(k_n, dtype=np.int64)
    # samples of the cut: distance to the cut only (a rapid move passing near the cut, or
    # ending at a pierce point, is not part of the part); evaluated in blocks of samples
    is_cut = np.array([pm.move.cutting for pm in plan.moves])
    cut_samples = is_cut[r.segment] & r.moving
    cut_idx = np.flatnonzero(is_cut)
    pos_in_cut = np.cumsum(is_cut) - 1
    cut_segs = [segs[i] for i in cut_idx]
    for a in range(0, k_n, _CONTOUR_BLOCK):
        sl = slice(a, min(a + _CONTOUR_BLOCK, k_n))
        pts = pos[:, sl].T
        ce = contour_error(pts, segs, segment=r.segment[sl], window=2)
        err_um[sl], element[sl] = ce.error_um, ce.element
        cs = cut_samples[sl]
        if cs.any():
            ce_cut = contour_error(pts[cs], cut_segs,
                                   segment=pos_in_cut[r.segment[sl][cs]], window=2)
            err_um[sl][cs] = ce_cut.error_um
            element[sl][cs] = cut_idx[ce_cut.element]
    return ProgramSimulation(plan=plan, reference=r, x_mm=pos[0], y_mm=pos[1],
                             following_error_um=fe, current_a=cur,
                             contour_error_um=err_um, contour_element=element,
                             kv_per_s=kv, ideal=ideal,
                             n_pieces=n_p)


# ----------------------------------------------------------------------------- features

def _turn(a: Line | Arc, b: Line | Arc) -> float:
    ta = a.tangent_at(a.length_mm)
    tb = b.tangent_at(0.0)
    cross = float(ta[0] * tb[1] - ta[1] * tb[0])
    dot = float(ta[0] * tb[0] + ta[1] * tb[1])
    return math.atan2(cross, dot)


def feature_table(sim: ProgramSimulation, *, corner_radius_mm: float = 2.0,
                  min_corner_deg: float = 5.0) -> list[dict[str, Any]]:
    """Per-feature deviations of the cut (beam-on feed moves).

    Parameters
    ----------
    sim : ProgramSimulation
    corner_radius_mm : float
        Samples within this distance of a corner's vertex belong to the corner [mm].
    min_corner_deg : float
        Smallest change of direction counted as a corner [deg].

    Returns
    -------
    list of dict
        In program order. Every feature has ``feature`` (``"arc"``, ``"corner"``,
        ``"straight"``), ``index`` (move index), ``line`` (source line) and:

        * arc: ``radius_mm``, ``radius_error_um`` (mean simulated radius about the
          programmed centre minus the programmed radius), ``radius_min_um`` /
          ``radius_max_um`` (extremes of that difference), ``roundness_um`` (their
          peak-to-valley, about the programmed centre), ``full_circle``;
        * corner: ``vertex_mm``, ``turn_deg`` (+ left turn, - right turn),
          ``deviation_um`` (signed contour error of largest magnitude within
          ``corner_radius_mm`` of the vertex, ``left`` convention), ``corner_kind``
          (``"outer"``: a convex corner of the part, ``"inner"``: a concave one,
          ``"lead-in"`` / ``"lead-out"``: where a lead joins the contour, None on an
          open chain; :mod:`feeddrive.contour.loops`), ``material_side`` (``"left"`` /
          ``"right"`` of travel, or None), ``deviation_material_um`` (the deviation in
          the material convention: + away from the material, the part keeps material
          (undercut); - into it (overcut); None when the side is not known),
          ``closing`` (the vertex where a closed contour ends at its own start);
        * straight: ``length_mm``, ``max_deviation_um`` (signed contour error of largest
          magnitude on it), outside the corner zones.

    Notes
    -----
    Radius values use the samples of the arc's own time span; the first and last
    ``corner_radius_mm`` of arc length are left out when the arc joins another cutting
    move at a corner (those samples belong to the corner).
    """
    r = sim.reference
    moves = sim.plan.moves
    ce = sim.contour_error_um
    x, y = sim.x_mm, sim.y_mm
    seg = r.segment
    cutting = sim.cutting
    order = np.argsort(seg, kind="stable")
    bounds = np.searchsorted(seg[order], np.arange(len(moves) + 1))
    out: list[dict[str, Any]] = []

    def samples(i: int) -> NDArray[np.intp]:
        sel = order[bounds[i]:bounds[i + 1]]
        return sel[cutting[sel]]

    from feeddrive.contour.loops import corner_kind, cut_contours, material_sign

    contours = cut_contours([pm.move.segment for pm in moves],
                            [pm.move.cutting for pm in moves])
    # the corner between moves a -> b: its kind and material side from the contour
    where: dict[tuple[int, int], tuple[str | None, str | None]] = {}
    closing: dict[int, int] = {}        # last move of a loop -> its first (a closing vertex)
    for cc in contours:
        side = cc.material_side
        for a, b in zip(cc.moves[:-1], cc.moves[1:], strict=True):
            kind = ("lead-in" if a in cc.lead_in else "lead-out" if b in cc.lead_out
                    else "loop") if cc.closed else None
            where[(a, b)] = (kind, side if kind == "loop" else None)
        if len(cc.loop) > 1:
            closing[cc.loop[-1]] = cc.loop[0]
            where[(cc.loop[-1], cc.loop[0])] = ("loop", side)

    corners_at: dict[int, tuple[int, float]] = {}    # b -> (a, turn [deg])
    for i in range(1, len(moves)):
        a, b = moves[i - 1].move, moves[i].move
        if a.cutting and b.cutting:
            turn = math.degrees(_turn(a.segment, b.segment))
            if abs(turn) >= min_corner_deg:
                corners_at[i] = (i - 1, turn)
    closing_at: dict[int, tuple[int, float]] = {}    # a (last of the loop) -> (b, turn)
    for a, b in closing.items():
        turn = math.degrees(_turn(moves[a].move.segment, moves[b].move.segment))
        if abs(turn) >= min_corner_deg:
            closing_at[a] = (b, turn)
    closing_first = {b for b, _ in closing_at.values()}

    def near(sel, pt):
        return np.hypot(x[sel] - pt[0], y[sel] - pt[1]) <= corner_radius_mm

    def corner(a: int, b: int, turn: float, *, closes: bool) -> dict[str, Any]:
        m = moves[b].move
        vertex = m.segment.start_mm
        sel = np.concatenate([samples(a), samples(b)])
        sel = sel[near(sel, vertex)]
        dev = float(ce[sel][np.argmax(np.abs(ce[sel]))]) if sel.size else math.nan
        kind, side = where.get((a, b), (None, None))
        if kind == "loop":
            kind = corner_kind(math.radians(turn), side)
        sign = material_sign(side)
        return {"feature": "corner", "index": b, "line": m.line, "vertex_mm": list(vertex),
                "turn_deg": turn, "deviation_um": dev, "corner_kind": kind,
                "material_side": side,
                "deviation_material_um": None if sign is None or math.isnan(dev)
                else sign * dev, "closing": closes}

    for i, pm in enumerate(moves):
        m = pm.move
        if i in corners_at:
            out.append(corner(corners_at[i][0], i, corners_at[i][1], closes=False))
        if not m.cutting:
            continue
        sel = samples(i)
        zone = np.zeros(sel.size, dtype=bool)
        if i in corners_at or i in closing_first:
            zone |= near(sel, m.segment.start_mm)
        if i + 1 in corners_at or i in closing_at:
            zone |= near(sel, m.segment.end_mm)
        body = sel[~zone]
        if isinstance(m.segment, Arc):
            c = m.segment.centre_mm
            rr = np.hypot(x[body] - c[0], y[body] - c[1]) - m.segment.radius_mm
            rr_um = rr * 1000.0
            ok = rr_um.size > 0
            out.append({"feature": "arc", "index": i, "line": m.line,
                        "radius_mm": m.segment.radius_mm,
                        "full_circle": m.segment.is_full_circle,
                        "radius_error_um": float(rr_um.mean()) if ok else math.nan,
                        "radius_min_um": float(rr_um.min()) if ok else math.nan,
                        "radius_max_um": float(rr_um.max()) if ok else math.nan,
                        "roundness_um": float(rr_um.max() - rr_um.min()) if ok else math.nan,
                        "n_samples": int(rr_um.size)})
        else:
            dev = float(ce[body][np.argmax(np.abs(ce[body]))]) if body.size else math.nan
            out.append({"feature": "straight", "index": i, "line": m.line,
                        "length_mm": m.segment.length_mm, "max_deviation_um": dev,
                        "n_samples": int(body.size)})
        if i in closing_at:
            out.append(corner(i, closing_at[i][0], closing_at[i][1], closes=True))
    return out
