"""Colour screenshots of CAM nesting software as a filled plan: part colours, sheet colour.

A screenshot shows the sheet in one colour, the parts filled in one or more others, and part
labels, grid lines and the program's window around it all on top. Reading it by its darkest
channel (:func:`nesting.read.imageio.to_grey`) would take the labels for holes and the grid
lines for outlines. Here each pixel is classified by colour instead and the result is a grey
filled plan for :func:`nesting.read.raster.plan_from_grey` (parts ink, sheet paper, the
window around the sheet ink, i.e. a frame):

1. **Colours.** ``sheet_colour`` and ``part_colours`` when given (``--sheet-colour``,
   ``--part-colour``); otherwise by clustering: the colours (16 levels per channel) that
   cover at least 0.5 % of the image; the window is the colour of most of the image border;
   the sheet is the commonest remaining one; the parts are the others with solid areas
   (at least 30 % of their pixels survive a 5 x 5 erosion -- text and grid lines do not).
   When one part colour covers more of the image than the sheet, give ``--sheet-colour``.
2. **Coverage.** A pixel within ``COLOUR_TOLERANCE`` of the sheet or a part colour is that
   colour; one on the line between the sheet colour and a part colour (within
   ``MIX_TOLERANCE``) with pure pixels of both beside it (an edge) is that mix: its part
   coverage is its position on the line, so an anti-aliased edge counts by its share, as in
   a grey filled plan. The window mixes with the sheet like a part colour, so the sheet's
   edge counts by its share too.
3. **Labels and grid lines.** Any other pixel (text, grid, markers) takes the mean coverage
   of the nearest classified pixels: its 4 neighbours (across a 1 px grid line), else its 8
   (grown three times, for text strokes), else a 9 x 9 px window. A label or a grid line on
   a part is part, on the sheet it is sheet, across an edge it shares as its neighbours do.
   Pixels with no classified pixel that near (a large label box) take the mean coverage
   around their connected region.

All colours are (R, G, B) 0-255. The choice is recorded in the plan's info (``colours``).
"""

from __future__ import annotations

import re
from typing import Any

import numpy as np
from numpy.typing import NDArray

from nesting.errors import InputError

COLOUR_TOLERANCE = 24.0  # RGB distance of a pixel of a colour from that colour
MIX_TOLERANCE = 20.0  # RGB distance of an edge pixel from the line between two colours
MAX_SCREENSHOT_PIXELS = 40_000_000  # about 50 bytes of working memory per pixel (8K: 33 Mpx)
_MIN_CLUSTER = 0.005
_WINDOW = 9


def parse_colour(text: Any) -> tuple[int, int, int]:
    """``"#ff8000"``, ``"ff8000"`` or ``"255,128,0"`` (or a 3-tuple) as (R, G, B)."""
    if isinstance(text, tuple | list) and len(text) == 3:
        values = [float(v) for v in text]
    else:
        s = str(text).strip()
        m = re.fullmatch(r"#?([0-9a-fA-F]{6})", s)
        if m:
            h = m.group(1)
            values = [int(h[k:k + 2], 16) for k in (0, 2, 4)]
        else:
            parts = [p.strip() for p in s.split(",")]
            try:
                values = [float(p) for p in parts] if len(parts) == 3 else []
            except ValueError:
                values = []
    if len(values) != 3 or not all(0 <= v <= 255 for v in values):
        raise InputError(f"colour: expected #RRGGBB or R,G,B with values 0-255, got {text!r}")
    return tuple(int(round(v)) for v in values)  # type: ignore[return-value]


def _clusters(rgb: NDArray[np.uint8]) -> tuple[list[NDArray[np.float64]], NDArray[np.int64]]:
    """Mean colours of the 16-level bins covering >= 0.5 % of a sample, commonest first."""
    sample = rgb[::3, ::3].reshape(-1, 3).astype(np.int64)
    code = (sample[:, 0] >> 4) * 256 + (sample[:, 1] >> 4) * 16 + (sample[:, 2] >> 4)
    counts = np.bincount(code, minlength=4096)
    big = np.flatnonzero(counts >= _MIN_CLUSTER * len(code))
    big = big[np.argsort(-counts[big])]
    means = [sample[code == b].mean(axis=0) for b in big]
    return means, counts[big]


def _solid(rgb: NDArray[np.uint8], colour: NDArray[np.float64]) -> float:
    import cv2

    near = (np.linalg.norm(rgb.astype(np.float32) - colour.astype(np.float32), axis=2)
            <= COLOUR_TOLERANCE).astype(np.uint8)
    n = cv2.countNonZero(near)
    return cv2.countNonZero(cv2.erode(near, np.ones((5, 5), np.uint8))) / n if n else 0.0


def choose_colours(rgb: NDArray[np.uint8], *, sheet_colour: Any = None,
                   part_colours: Any = None, name: str = "<image>") -> dict[str, Any]:
    """The window, sheet and part colours of a screenshot (see the module docstring)."""
    means, _ = _clusters(rgb)
    border = np.concatenate([rgb[0], rgb[-1], rgb[:, 0], rgb[:, -1]]).astype(np.float64)
    window = None
    for m in means:
        if (np.linalg.norm(border - m, axis=1) <= COLOUR_TOLERANCE).mean() >= 0.5:
            window = m
            break
    sheet = None if sheet_colour is None else np.array(parse_colour(sheet_colour), float)
    rest = [m for m in means if window is None or np.linalg.norm(m - window) > COLOUR_TOLERANCE]
    if sheet is None:
        if not rest:
            shown = "" if window is None else (f" apart from the window colour "
                                               f"{tuple(int(round(v)) for v in window)}")
            raise InputError(f"{name}: no sheet colour found{shown}; give --sheet-colour")
        sheet = rest[0]
    if part_colours is not None:
        parts = [np.array(parse_colour(c), float) for c in part_colours]
    else:
        parts = [m for m in rest if np.linalg.norm(m - sheet) > 1.5 * COLOUR_TOLERANCE
                 and _solid(rgb, m) >= 0.3]
    if not parts:
        raise InputError(f"{name}: no part colour found apart from the sheet colour "
                         f"{tuple(int(round(v)) for v in sheet)}; give --part-colour")
    for p in parts:
        if np.linalg.norm(p - sheet) <= COLOUR_TOLERANCE:
            raise InputError(f"{name}: part colour {tuple(int(round(v)) for v in p)} is within "
                             f"{COLOUR_TOLERANCE:g} of the sheet colour "
                             f"{tuple(int(round(v)) for v in sheet)}; they cannot be told apart")
    return {"window": None if window is None else window, "sheet": sheet, "parts": parts}


def screenshot_grey(bgr: NDArray[np.uint8], *, sheet_colour: Any = None,
                    part_colours: Any = None, name: str = "<image>"
                    ) -> tuple[NDArray[np.uint8], dict[str, Any]]:
    """A grey filled plan (parts 0, sheet 255, window 0) from a BGR screenshot, and the
    colours used (JSON-safe: ``window``, ``sheet``, ``parts`` as [R, G, B] lists)."""
    import cv2

    if bgr.ndim != 3 or bgr.shape[2] < 3 or bgr.dtype != np.uint8:
        raise InputError(f"{name}: a colour screenshot must be an 8-bit colour image, got "
                         f"{bgr.dtype} {bgr.shape}")
    rows, cols_px = bgr.shape[:2]
    if rows * cols_px > MAX_SCREENSHOT_PIXELS:
        raise InputError(f"{name}: a colour screenshot of {cols_px}x{rows} = {rows * cols_px} "
                         f"pixels, more than the limit of {MAX_SCREENSHOT_PIXELS} "
                         "(nesting.read.raster_colour.MAX_SCREENSHOT_PIXELS, about 50 bytes of "
                         "working memory each); downscale it")
    rgb = np.ascontiguousarray(bgr[:, :, 2::-1])
    cols = choose_colours(rgb, sheet_colour=sheet_colour, part_colours=part_colours, name=name)
    s = cols["sheet"].astype(np.float32)
    px = rgb.astype(np.float32) - s
    cover = np.zeros(rgb.shape[:2], np.float32)
    best = np.full(rgb.shape[:2], np.inf, np.float32)
    # the window around the sheet mixes with it like a part colour: a dark frame
    inks = cols["parts"] + ([] if cols["window"] is None else [cols["window"]])
    which = np.full(rgb.shape[:2], -1, np.int32)  # the ink whose line is nearest
    for n_ink, p in enumerate(inks):
        d = p.astype(np.float32) - s
        t = (px @ d) / float(d @ d)
        resid = np.linalg.norm(px - t[..., None] * d, axis=2)
        ok = (resid < best) & (t > -0.25) & (t < 1.25)
        cover = np.where(ok, np.clip(t, 0.0, 1.0), cover)
        best = np.where(ok, resid, best)
        which[ok] = n_ink
    known = best <= MIX_TOLERANCE
    # pure sheet or ink: close to that colour itself (a light label blend near the sheet is not)
    to_sheet = np.linalg.norm(px, axis=2)
    known &= (cover > 0.15) | (to_sheet <= COLOUR_TOLERANCE)
    near_ink = np.full(known.shape, np.inf, np.float32)
    for p in inks:
        near_ink = np.minimum(near_ink, np.linalg.norm(
            rgb.astype(np.float32) - p.astype(np.float32), axis=2))
    known &= (cover < 0.85) | (near_ink <= COLOUR_TOLERANCE)
    # a mix is an edge: pure sheet and pure pixels of that same ink beside it (a grey grid
    # line lies on the sheet-window line, but has no window beside it on the sheet)
    k3 = np.ones((3, 3), np.uint8)
    pure_sheet = cv2.dilate((known & (cover <= 0.15)).astype(np.uint8), k3).astype(bool)
    edge = np.zeros(known.shape, bool)
    for n_ink in range(len(inks)):
        pure = (known & (cover >= 0.85) & (which == n_ink)).astype(np.uint8)
        edge |= (which == n_ink) & cv2.dilate(pure, k3).astype(bool)
    known &= (cover >= 0.85) | (cover <= 0.15) | (edge & pure_sheet)
    other = ~known
    k = known.astype(np.float32)
    # from the nearest classified pixels: the 4 beside it (across a 1 px grid line), then
    # the 8 around it, growing a few times (text strokes), then a 9 x 9 window
    cross = np.array([[0, 1, 0], [1, 0, 1], [0, 1, 0]], np.float32)
    for kernel in [cross] + [np.ones((3, 3), np.float32)] * 3 + [
            np.ones((_WINDOW, _WINDOW), np.float32)]:
        if not other.any():
            break
        num = cv2.filter2D(cover * k, -1, kernel, borderType=cv2.BORDER_CONSTANT)
        den = cv2.filter2D(k, -1, kernel, borderType=cv2.BORDER_CONSTANT)
        got = other & (den > 0.5)
        cover[got] = num[got] / den[got]
        k[got] = 1.0
        other &= ~got
    rest = other
    if rest.any():  # large label boxes: by their region's surroundings
        n, lab = cv2.connectedComponents(rest.astype(np.uint8), connectivity=8)
        ring = cv2.dilate(lab.astype(np.float32), np.ones((3, 3), np.uint8)).astype(np.int32)
        around = (ring > 0) & ~rest
        share = np.bincount(ring[around], weights=cover[around], minlength=n)
        total = np.bincount(ring[around], minlength=n)
        part_region = np.zeros(n, bool)
        part_region[1:] = share[1:] >= 0.5 * np.maximum(total[1:], 1)
        cover[rest] = part_region[lab[rest]].astype(np.float32)
    grey = np.round(255.0 * (1.0 - cover)).astype(np.uint8)
    info = {k2: (None if v is None else
                 [int(round(c)) for c in v] if k2 != "parts" else
                 [[int(round(c)) for c in q] for q in v]) for k2, v in cols.items()}
    return grey, info
