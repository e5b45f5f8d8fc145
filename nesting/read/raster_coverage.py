"""Areas of image regions from grey-level coverage, independent of the line width (in pixels).

Step 4 of the method of :mod:`nesting.read.raster_segment`:

4. **Areas** (independent of the line width). Z is a region's filled pixel set (region and
   everything it encloses), Ze its boundary pixels, R the pixels just outside.

   * Filled plan, dark region: ``|Z| - sum_Ze (1 - c) + sum_R c``; light region: the same
     with c and 1 - c swapped. With exact (box-filter) anti-aliasing this is the exact area
     up to grey-level quantisation.
   * Line drawing: the boundary is the stroke's centreline, so the area is the light inside
     plus half of the stroke's ink, less the Steiner term pi (w/2)^2 by which the inner
     offset curve plus half the stroke exceeds the centreline's area (w: the mean stroke
     width, total ink / centreline length): ``|Z| - sum_Ze c + W_in + (sum_Ze c + sum_core c
     + sum_F c) / 2 - pi w^2 / 4`` where *core* are the dark stroke pixels reached from Z
     through dark pixels within the stroke width, F the light pixels on the far side of the
     stroke, and W_in the light part of the core pixels that lies on the inner side (by adjacency; a
     pixel touching both sides is split by the ink of its 4-neighbours on either side).

Large crops are processed tile by tile along the contour's band.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from nesting.read.raster_mask import Tree

_K3 = np.ones((3, 3), np.uint8)


def _crop(contour: NDArray[np.int32], pad: int, shape: tuple[int, int]
          ) -> tuple[int, int, int, int]:
    x, y, w, h = (int(v) for v in __import__("cv2").boundingRect(contour))
    return (max(y - pad, 0), min(y + h + pad, shape[0]), max(x - pad, 0),
            min(x + w + pad, shape[1]))


def _masks(contour: NDArray[np.int32], box: tuple[int, int, int, int], hole: bool
           ) -> NDArray[np.uint8]:
    """Filled pixel set Z of a contour inside ``box`` (hole contours minus their trace)."""
    import cv2

    r0, r1, c0, c1 = box
    z = np.zeros((r1 - r0, c1 - c0), np.uint8)
    shifted = contour - np.array([[[c0, r0]]], dtype=np.int32)
    cv2.drawContours(z, [shifted], 0, 1, -1)
    if hole:
        cv2.drawContours(z, [shifted], 0, 0, 1)
    return z


_TILE = 128
_TILED_ABOVE = 250_000  # crops larger than this (px) are processed tile by tile


def _tiles(contour: NDArray[np.int32], box: tuple[int, int, int, int], pad: int):
    """Windows (tile, extended tile) of a crop that meet the contour's band of width pad."""
    import cv2

    r0, r1, c0, c1 = box
    rows, cols = r1 - r0, c1 - c0
    if rows * cols <= _TILED_ABOVE:
        yield (0, rows, 0, cols), (0, rows, 0, cols)
        return
    band = np.zeros((rows, cols), np.uint8)
    shifted = contour - np.array([[[c0, r0]]], dtype=np.int32)
    cv2.drawContours(band, [shifted], 0, 1, 2 * pad + 3)
    for tr in range(0, rows, _TILE):
        for tc in range(0, cols, _TILE):
            t = (tr, min(tr + _TILE, rows), tc, min(tc + _TILE, cols))
            if not band[t[0]:t[1], t[2]:t[3]].any():
                continue
            e = (max(t[0] - pad, 0), min(t[1] + pad, rows), max(t[2] - pad, 0),
                 min(t[3] + pad, cols))
            yield t, e


def _area_filled(grey: NDArray, lut: NDArray[np.float64], contour: NDArray[np.int32],
                 hole: bool, light: bool) -> float:
    import cv2

    box = _crop(contour, 2, grey.shape)
    z_all = _masks(contour, box, hole)
    g_all = grey[box[0]:box[1], box[2]:box[3]]
    total = float(cv2.countNonZero(z_all))
    for t, e in _tiles(contour, box, 2):
        z = z_all[e[0]:e[1], e[2]:e[3]]
        g = g_all[e[0]:e[1], e[2]:e[3]]
        w = (slice(t[0] - e[0], t[1] - e[0]), slice(t[2] - e[2], t[3] - e[2]))
        ze = (z & ~cv2.erode(z, _K3, borderValue=0) & 1)[w].view(bool)
        ring = (cv2.dilate(z, _K3) & ~z & 1)[w].view(bool)
        cz, cr = lut[g[w][ze]], lut[g[w][ring]]
        if light:  # coverage of light = 1 - c
            total += float(-cz.sum() + (1.0 - cr).sum())
        else:
            total += float(-(1.0 - cz).sum() + cr.sum())
    return total


def _line_terms(g: NDArray, lut: NDArray[np.float64], dark: NDArray[np.uint8],
                z: NDArray[np.uint8], reach: int, w: tuple[slice, slice]) -> float:
    """Window ``w``'s share of ``- sum_Ze c + W_in + total_ink / 2`` (see the module doc)."""
    import cv2

    cur = z.copy()
    zd = dark | z
    for _ in range(reach):
        cur = cv2.dilate(cur, _K3) & zd
    core = cur & ~z & 1
    far = cv2.dilate(core, _K3) & ~dark & ~z & 1
    ze = z & ~cv2.erode(z, _K3, borderValue=0) & 1
    adj_z = cv2.dilate(z, _K3)[w] & core[w]
    adj_f = cv2.dilate(far, _K3)[w] & core[w]
    gw = g[w]
    cb, fb, zb = core[w].view(bool), far[w].view(bool), ze[w].view(bool)
    c_core = lut[gw[cb]]
    c_ze = lut[gw[zb]].sum()
    total_ink = c_ze + c_core.sum() + lut[gw[fb]].sum()
    # whiteness of core pixels on the inner side
    az, af = adj_z[cb].astype(bool), adj_f[cb].astype(bool)
    frac = np.where(az & ~af, 1.0, np.where(af & ~az, 0.0, 0.5))
    both = az & af
    if both.any():
        rr, cc = np.nonzero(cb)
        rr, cc = rr[both] + w[0].start, cc[both] + w[1].start
        s_in = np.zeros(rr.size)
        s_out = np.zeros(rr.size)
        rows, cols = z.shape
        for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
            r2 = np.minimum(np.maximum(rr + dr, 0), rows - 1)  # np.clip, without its overhead
            c2 = np.minimum(np.maximum(cc + dc, 0), cols - 1)
            cv = lut[g[r2, c2]]
            s_in += np.where(z[r2, c2] == 1, cv, 0.0)
            s_out += np.where(far[r2, c2] == 1, cv, 0.0)
        tot = s_in + s_out
        frac[both] = np.where(tot > 0, s_out / np.where(tot > 0, tot, 1.0), 0.5)
    w_in = float(((1.0 - c_core) * frac).sum())
    return float(-c_ze + w_in + 0.5 * total_ink)


def _area_line(grey: NDArray, lut: NDArray[np.float64], dark_full: NDArray[np.uint8],
               contour: NDArray[np.int32], reach: int, stroke: float) -> float:
    import cv2

    pad = reach + 2
    box = _crop(contour, pad, grey.shape)
    z_all = _masks(contour, box, True)
    r0, r1, c0, c1 = box
    g_all = grey[r0:r1, c0:c1]
    dark_all = dark_full[r0:r1, c0:c1]
    total = float(cv2.countNonZero(z_all))
    for t, e in _tiles(contour, box, pad):
        sl = (slice(e[0], e[1]), slice(e[2], e[3]))
        w = (slice(t[0] - e[0], t[1] - e[0]), slice(t[2] - e[2], t[3] - e[2]))
        total += _line_terms(g_all[sl], lut, dark_all[sl], z_all[sl], reach, w)
    # inside + half the stroke exceeds the centreline's area by pi r^2 (Steiner, r = w / 2)
    return total - np.pi * (0.5 * stroke) ** 2


def stroke_width(hist: NDArray[np.float64], lut: NDArray[np.float64], tree: Tree) -> float:
    """Mean stroke width of a line drawing in px: total ink / centreline length.

    Each stroke is traced twice by the dark mask's contours (once on either side), so the
    centreline length is half the total contour length.
    """
    import cv2

    length = sum(cv2.arcLength(c, True) for c in tree.contours)
    if length <= 0:
        return 1.0
    ink = float(hist @ lut)
    return float(np.clip(ink / (0.5 * length), 0.5, 50.0))


