"""Segmentation of a plan image in pixels: levels, style, contour hierarchy, coverage areas.

Everything here works in image pixels (row, col); :mod:`nesting.read.raster` converts to mm.

Method
------
1. **Levels.** Otsu's threshold on the grey histogram splits paper from ink; the paper
   level is the median of the light class; the ink level is the median of the dark class
   (filled plans) or its 2nd percentile (line drawings, whose thin anti-aliased strokes
   rarely reach full ink). The ink coverage of a pixel of grey value v is
   ``c = clip((paper - v) / (paper - ink), 0, 1)``; a pixel is *dark* when c >= 0.5
   (filled plans) or c >= 0.3 (line drawings: a 1 px anti-aliased diagonal stroke has no
   pixel at 50 % in places, and a gap would join the regions on its two sides).
2. **Style.** Line drawings have only thin ink (1-3 px strokes); filled plans have solid
   dark parts. When more than 30 % of the dark pixels survive an erosion by 7 x 7 px, the
   plan is filled.
3. **Hierarchy.** ``cv2.findContours(dark, RETR_TREE)``: outer contours are dark components
   (8-connected), hole contours are light regions (4-connected) -- so a 1 px aliased diagonal
   stroke still separates the regions on its two sides. In a **line drawing** the regions
   are the light ones: the sheet is the largest light region enclosed by ink (not the page
   around it), its light children are parts, theirs holes, then parts in holes. In a
   **filled** plan the sheet is the largest light region enclosed by a dark frame (or the
   whole page when there is none), its dark children are parts, their light children holes.
   Regions smaller than the blob limit, and dark components that enclose no region, are
   left out and counted (text, labels, arrows, specks). A light speck inside a part of a
   filled plan is not a hole, but its area is taken off the part's outer area, so that the
   net area stays the dark material's.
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
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from nesting.errors import InputError

STYLES = ("auto", "line", "filled")
_FILLED_FRACTION = 0.30
_SHEET_MIN_FRACTION = 0.20
_LINE_INK_QUANTILE = 0.02
_LINE_DARK_COVERAGE = 0.3
_K3 = np.ones((3, 3), np.uint8)


@dataclass(frozen=True, kw_only=True)
class Levels:
    """Grey levels: paper (light), ink (dark), and the threshold between them."""

    paper: float
    ink: float
    maxval: int
    dark_coverage: float = 0.5

    @property
    def threshold(self) -> float:
        """Grey value at which a pixel counts as dark (coverage ``dark_coverage``)."""
        return self.paper - self.dark_coverage * (self.paper - self.ink)

    def lut(self) -> NDArray[np.float64]:
        """Coverage c for every grey value 0..maxval."""
        v = np.arange(self.maxval + 1, dtype=float)
        return np.clip((self.paper - v) / (self.paper - self.ink), 0.0, 1.0)


@dataclass(kw_only=True, eq=False)
class Region:
    """A region in pixels: one contour of the hierarchy and its measured area."""

    index: int  # contour index
    kind: str  # "sheet", "part", "hole"
    contour: NDArray[np.int32]  # (N, 1, 2) x=col, y=row
    area_px: float = 0.0
    offset_px: float = 0.0  # buffer to apply to the contour polygon (pixel-centre trace)
    depth: int = 1  # parts: 1, 3, ...; holes: 2, 4, ...
    holes: list[Region] = field(default_factory=list)


@dataclass(frozen=True, kw_only=True)
class Blob:
    """A left-out blob: centroid (col, row) in continuous pixel coordinates, area in px."""

    x_px: float
    y_px: float
    area_px: float
    where: str  # "sheet", "part", "hole", "outside"
    light: bool = False


@dataclass(kw_only=True, eq=False)
class Segmentation:
    """Result of :func:`segment` in pixels."""

    style: str
    levels: Levels
    shape: tuple[int, int]
    sheet: Region | None
    parts: list[Region]
    blobs: list[Blob]
    stroke_px: float
    frame: bool
    sheet_is_page: bool
    touching_regions: int = 0  # line drawings: regions whose outlines share strokes


def _otsu(hist: NDArray[np.float64]) -> int:
    p = hist / hist.sum()
    omega = np.cumsum(p)
    mu = np.cumsum(p * np.arange(p.size))
    mu_t = mu[-1]
    with np.errstate(divide="ignore", invalid="ignore"):
        sigma_b = (mu_t * omega - mu) ** 2 / (omega * (1.0 - omega))
    sigma_b[~np.isfinite(sigma_b)] = -1.0
    return int(np.argmax(sigma_b))


def _quantile(hist: NDArray[np.float64], lo: int, hi: int, q: float) -> float:
    h = hist[lo:hi]
    cum = np.cumsum(h)
    return float(lo + np.searchsorted(cum, q * cum[-1]))


_SUBSAMPLE_ABOVE = 4_000_000  # px: histogram and style from every other row/column above


def histogram(grey: NDArray) -> NDArray[np.float64]:
    """Grey-level histogram (256 or 65536 bins), scaled to the full image.

    Images above 4 Mpx are sampled on every other row and column (the levels and the total
    ink it serves are statistics, not areas).
    """
    import cv2

    step = 2 if grey.size > _SUBSAMPLE_ABOVE else 1
    sample = np.ascontiguousarray(grey[::step, ::step]) if step > 1 else grey
    if grey.dtype == np.uint8:
        hist = cv2.calcHist([sample], [0], None, [256], [0, 256]).ravel().astype(float)
    else:
        hist = np.bincount(sample.ravel(), minlength=65536).astype(float)
    return hist * (grey.size / sample.size)


def detect_style(grey: NDArray, hist: NDArray[np.float64]) -> str:
    """``"filled"`` when most dark pixels lie in solid areas, else ``"line"``."""
    import cv2

    t = _otsu(hist)
    size = 7
    if grey.size > _SUBSAMPLE_ABOVE:  # every other row and column: a 4 x 4 px erosion
        grey, size = np.ascontiguousarray(grey[::2, ::2]), 4
    if grey.dtype == np.uint8:
        dark = cv2.threshold(grey, t, 1, cv2.THRESH_BINARY_INV)[1]
    else:
        dark = (grey <= t).astype(np.uint8)
    n_dark = cv2.countNonZero(dark)
    if n_dark == 0:
        return "line"
    solid = cv2.countNonZero(cv2.erode(dark, np.ones((size, size), np.uint8)))
    return "filled" if solid > _FILLED_FRACTION * n_dark else "line"


def levels_of(hist: NDArray[np.float64], style: str, *, name: str) -> Levels:
    """Paper and ink levels for a style (see the module docstring)."""
    maxval = hist.size - 1
    nz = np.nonzero(hist)[0]
    if nz.size < 2 or (nz[-1] - nz[0]) < 0.1 * maxval:
        raise InputError(f"{name}: the image has no contrast (grey levels {nz[0]}..{nz[-1]}); "
                         "expected dark outlines or parts on a light sheet")
    t = _otsu(hist)
    paper = _quantile(hist, t + 1, hist.size, 0.5)
    ink = _quantile(hist, 0, t + 1, _LINE_INK_QUANTILE if style == "line" else 0.5)
    if paper - ink < 0.1 * maxval:
        raise InputError(f"{name}: ink and paper levels too close ({ink:g} vs {paper:g})")
    return Levels(paper=paper, ink=ink, maxval=maxval,
                  dark_coverage=_LINE_DARK_COVERAGE if style == "line" else 0.5)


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
            r2 = np.clip(rr + dr, 0, rows - 1)
            c2 = np.clip(cc + dc, 0, cols - 1)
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


@dataclass(frozen=True, kw_only=True)
class Tree:
    """The contour hierarchy of the dark mask (cv2.findContours, RETR_TREE)."""

    contours: tuple[NDArray[np.int32], ...]
    parent: NDArray[np.int64]
    is_hole: NDArray[np.bool_]
    area: NDArray[np.float64]  # |contourArea| of each contour in px^2

    def children(self, i: int) -> NDArray[np.int64]:
        """Indices of the direct children of contour ``i`` (-1: top level)."""
        return np.nonzero(self.parent == i)[0]


def contour_tree(dark: NDArray[np.uint8]) -> Tree:
    """Contours of the dark mask with their parents and hole flags."""
    import cv2

    contours, hier = cv2.findContours(dark, cv2.RETR_TREE, cv2.CHAIN_APPROX_SIMPLE)
    if hier is None:
        return Tree(contours=(), parent=np.zeros(0, np.int64), is_hole=np.zeros(0, bool),
                    area=np.zeros(0))
    parent = hier[0][:, 3].astype(np.int64)
    depth = np.zeros(len(contours), np.int64)
    for i in range(len(contours)):  # parents always precede children in RETR_TREE order
        p = parent[i]
        depth[i] = 0 if p < 0 else depth[p] + 1
    area = np.array([abs(cv2.contourArea(c)) for c in contours])
    return Tree(contours=tuple(contours), parent=parent, is_hole=depth % 2 == 1, area=area)


def _touches_border(contour: NDArray[np.int32], shape: tuple[int, int]) -> bool:
    x, y = contour[:, 0, 0], contour[:, 0, 1]
    return bool(x.min() <= 0 or y.min() <= 0 or x.max() >= shape[1] - 1
                or y.max() >= shape[0] - 1)


def find_sheet(tree: Tree, shape: tuple[int, int], style: str) -> int | None:
    """Index of the sheet's contour (a light region enclosed by ink), or None (the page)."""
    holes = np.nonzero(tree.is_hole)[0]
    if holes.size == 0:
        return None
    best = holes[np.argmax(tree.area[holes])]
    if tree.area[best] < _SHEET_MIN_FRACTION * shape[0] * shape[1]:
        return None
    return int(best)


def _centroid(contour: NDArray[np.int32]) -> tuple[float, float]:
    import cv2

    m = cv2.moments(contour)
    if m["m00"] > 0:
        return m["m10"] / m["m00"] + 0.5, m["m01"] / m["m00"] + 0.5
    p = contour[:, 0, :].mean(axis=0)
    return float(p[0]) + 0.5, float(p[1]) + 0.5


def segment(grey: NDArray, *, style: str = "auto", min_blob_px: float | None = None,
            name: str = "<image>", sheet_index: int | None = -1,
            prepared: tuple | None = None) -> Segmentation:
    """Segment a grey plan image (see the module docstring).

    Parameters
    ----------
    grey : ndarray of uint8 or uint16, shape (rows, cols)
    style : {"auto", "line", "filled"}
    min_blob_px : float or None
        Regions and dark components below this area (px^2) are left out as blobs;
        None: 0 (keep everything that encloses a region).
    name : str
        File name for messages.
    sheet_index : int or None
        -1: find the sheet; None: no sheet outline (the page is the sheet); else a contour.
    prepared : tuple or None
        ``(style, levels, dark, tree, hist)`` from :func:`prepare` to avoid repeating that
        work.
    """
    style_, levels, dark, tree, hist = prepared if prepared is not None else prepare(
        grey, style=style, name=name)
    shape = grey.shape[:2]
    lut = levels.lut()
    min_px = 0.0 if min_blob_px is None else float(min_blob_px)
    sheet_i = find_sheet(tree, shape, style_) if sheet_index == -1 else sheet_index
    blobs: list[Blob] = []
    parts: list[Region] = []
    line = style_ == "line"
    stroke = stroke_width(hist, lut, tree) if line else 0.0
    reach = int(np.clip(np.ceil(stroke) + 2, 3, 16))

    def area_of(i: int, light: bool) -> float:
        c = tree.contours[i]
        if line:
            return _area_line(grey, lut, dark, c, reach, stroke)
        return _area_filled(grey, lut, c, bool(tree.is_hole[i]), light)

    def offset(light: bool) -> float:
        # light regions are traced on the dark pixels bordering them
        if line:
            return 0.5 * stroke - 0.5
        return -0.5 if light else 0.5

    def blob(i: int, where: str, light: bool) -> None:
        x, y = _centroid(tree.contours[i])
        blobs.append(Blob(x_px=x, y_px=y, area_px=float(tree.area[i]), where=where,
                          light=light))

    def regions_inside(i: int) -> list[int]:
        """Region contours directly inside contour i (a light region or the page = -1)."""
        if line:  # light regions: holes of the dark components inside i
            out = []
            for d in tree.children(i):
                kids = [h for h in tree.children(d) if tree.area[h] >= max(min_px, 1.0)]
                if not kids:
                    blob(d, where_of[i], False)
                elif len(kids) > 1:  # outlines sharing strokes: touching parts (or pockets)
                    touching.append(len(kids))
                for h in tree.children(d):
                    if tree.area[h] >= max(min_px, 1.0):
                        out.append(int(h))
            return out
        out = []
        for d in tree.children(i):
            if tree.area[d] >= max(min_px, 1.0):
                out.append(int(d))
            else:
                blob(d, where_of[i], False)
        return out

    where_of: dict[int, str] = {}
    touching: list[int] = []

    def walk(i: int, depth: int) -> None:
        # i: a part contour (light region in a line drawing, dark outer in a filled plan)
        region = Region(index=i, kind="part", contour=tree.contours[i], depth=depth,
                        area_px=area_of(i, line), offset_px=offset(line))
        parts.append(region)
        where_of[i] = "part"
        hole_ids: list[int] = []
        if line:
            hole_ids = regions_inside(i)
        else:
            for h in tree.children(i):
                if tree.area[h] >= max(min_px, 1.0):
                    hole_ids.append(int(h))
                else:  # a light speck: not a hole, but not material either
                    blob(int(h), "part", True)
                    region.area_px -= area_of(int(h), True)
        for h in hole_ids:
            hole = Region(index=h, kind="hole", contour=tree.contours[h], depth=depth + 1,
                          area_px=area_of(h, True), offset_px=offset(True))
            region.holes.append(hole)
            where_of[h] = "hole"
            for p in regions_inside(h):
                walk(p, depth + 2)

    frame = False
    sheet = None
    if sheet_i is not None:
        where_of[sheet_i] = "sheet"
        sheet = Region(index=sheet_i, kind="sheet", contour=tree.contours[sheet_i], depth=0,
                       area_px=area_of(sheet_i, True), offset_px=offset(True))
        frame = not line
        top = regions_inside(sheet_i)
        # everything outside the sheet: blobs
        outside = [i for i in range(len(tree.contours)) if tree.parent[i] < 0]
        for i in outside:
            if i != tree.parent[sheet_i]:
                blob(i, "outside", False)
    else:
        where_of[-1] = "sheet"
        if line:
            top = regions_inside(-1)
        else:
            top = []
            for d in tree.children(-1):
                if _touches_border(tree.contours[d], shape):
                    blob(int(d), "outside", False)
                elif tree.area[d] >= max(min_px, 1.0):
                    top.append(int(d))
                else:
                    blob(int(d), "sheet", False)
    for p in top:
        walk(p, 1)
    return Segmentation(style=style_, levels=levels, shape=shape, sheet=sheet, parts=parts,
                        blobs=blobs, stroke_px=stroke, frame=frame, sheet_is_page=sheet is None,
                        touching_regions=sum(touching))


def prepare(grey: NDArray, *, style: str = "auto", name: str = "<image>") -> tuple:
    """Style, levels, dark mask, contour tree and histogram of a grey image."""
    import cv2

    if style not in STYLES:
        raise InputError(f"style: expected one of {', '.join(STYLES)}, got {style!r}")
    hist = histogram(grey)
    style_ = detect_style(grey, hist) if style == "auto" else style
    levels = levels_of(hist, style_, name=name)
    if grey.dtype == np.uint8:
        _, dark = cv2.threshold(grey, levels.threshold, 1, cv2.THRESH_BINARY_INV)
    else:
        dark = (grey <= levels.threshold).astype(np.uint8)
    dark = dark.astype(np.uint8, copy=False)
    tree = contour_tree(dark)
    return style_, levels, dark, tree, hist
