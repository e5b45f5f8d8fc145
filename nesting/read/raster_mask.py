"""The dark mask of a plan image: grey levels, style, and the mask's contour tree (in pixels).

Steps 1-2 of the method of :mod:`nesting.read.raster_segment`, and the contour hierarchy it
walks (step 3):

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

:func:`prepare` runs them all: style, levels, dark mask, contour tree and histogram.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from nesting.errors import InputError

STYLES = ("auto", "line", "filled")
_FILLED_FRACTION = 0.30
_LINE_INK_QUANTILE = 0.02
_LINE_DARK_COVERAGE = 0.3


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


@dataclass(frozen=True, kw_only=True)
class Tree:
    """The contour hierarchy of the dark mask (cv2.findContours, RETR_TREE)."""

    contours: tuple[NDArray[np.int32], ...]
    parent: NDArray[np.int64]
    is_hole: NDArray[np.bool_]
    area: NDArray[np.float64]  # |contourArea| of each contour in px^2

    def children(self, i: int) -> NDArray[np.int64]:
        """Indices of the direct children of contour ``i`` (-1: top level), ascending."""
        kids = self.__dict__.get("_kids")
        if kids is None:  # one grouping of all contours by parent, made on the first call
            order = np.argsort(self.parent, kind="stable")
            keys, first = np.unique(self.parent[order], return_index=True)
            groups = np.split(order, first[1:]) if len(order) else []
            kids = dict(zip(keys.tolist(), groups, strict=True))
            object.__setattr__(self, "_kids", kids)
        return kids.get(int(i), np.zeros(0, np.int64))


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
