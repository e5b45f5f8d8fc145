"""Read a nesting plan from a DXF file (ezdxf), exactly.

Entities: LINE, ARC, CIRCLE, ELLIPSE, LWPOLYLINE (with bulges), POLYLINE (2D and 3D, R12
too), SPLINE, and INSERT of blocks (also MINSERT arrays; nested, scaled, rotated, mirrored;
non-uniformly scaled arcs become ellipses). TEXT, MTEXT, ATTRIB, DIMENSION, LEADER, POINT
and HATCH are left out and counted; other entities are reported as ``unsupported_entity``.

Curves are flattened to the chordal tolerance ``chord_tolerance_mm`` (default 0.001 mm) and
the exact area between each chord and its arc is added back (:mod:`nesting.read.curves`), so areas
are exact for circular and elliptic arcs (spline areas to fourth order in the chord length,
far below 1e-6 relative at the default tolerance) whatever the tolerance.

Loose pieces (lines, arcs, open polylines) are chained into closed contours when their ends
are within ``join_tolerance_mm`` (default 0.01 mm). Chains that do not close are reported
with the coordinates of their gap and excluded (``open_loops="exclude"``, the default) or
closed by a straight segment (``open_loops="close"``). Pieces drawn twice (same ends and
length within the join tolerance) are removed and counted.

Units: from ``$INSUNITS`` -- 4 mm, 5 cm, 6 m, 1 inch (converted, and noted). A drawing
without units (``$INSUNITS`` 0 or missing) needs ``units=``; a ``units=`` that contradicts
``$INSUNITS`` is refused. Nothing is guessed.

A damaged file is read again with ``ezdxf.recover``; what it fixed is listed in the plan's
problems (code ``recovered``).

This module loads the file, settles the units and runs the stages: entities are walked and
flattened by :mod:`nesting.read.dxf_entities`, pieces become closed contours in
:mod:`nesting.read.dxf_loops`.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Iterable
from typing import Any

from nesting.edge import DEFAULT_EDGE_TOLERANCE_MM
from nesting.errors import InputError, UnitsError
from nesting.plan import Ignored, Plan, Problem
from nesting.read import curves
from nesting.read.dxf_entities import (
    MAX_EXPANDED_ENTITIES,
    _entities,
    _flatten,
    _planar,
    _Raw,
    _where,
    _xy,
    expanded_count,
)
from nesting.read.dxf_loops import _chain, _loops_from, _Piece
from nesting.regions import classify

log = logging.getLogger(__name__)

UNITS_MM = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "inch": 25.4}
OPEN_LOOP_CHOICES = ("exclude", "close")
INSUNITS_NAMES = {0: "unitless", 1: "inch", 2: "feet", 3: "miles", 4: "mm", 5: "cm", 6: "m",
                  7: "km", 8: "microinches", 9: "mils", 10: "yards", 13: "microns"}
_INSUNITS_SUPPORTED = {1: "inch", 4: "mm", 5: "cm", 6: "m"}
_TEXT_TYPES = {"TEXT", "MTEXT", "ATTRIB", "ATTDEF", "DIMENSION", "LEADER", "MLEADER", "POINT",
               "HATCH"}
_OPEN_TYPES = {"LINE", "ARC"}


def _units_factor(doc: Any, units: str | None, source: str) -> tuple[float, str, list[Problem]]:
    problems: list[Problem] = []
    if units is not None and units not in UNITS_MM:
        raise UnitsError(f"--units: expected one of {', '.join(UNITS_MM)}, got {units!r}")
    has_header = _has_header(source)
    raw = doc.header.get("$INSUNITS", 0) if has_header else 0
    try:
        code = int(raw or 0)
    except (TypeError, ValueError, OverflowError):
        raise UnitsError(f"{source}: $INSUNITS = {raw!r} is not a units code; expected "
                         f"{', '.join(f'{k} ({v})' for k, v in _INSUNITS_SUPPORTED.items())}"
                         ) from None
    if code == 0:
        if units is None:
            what = "$INSUNITS = 0" if has_header else "no HEADER section"
            raise UnitsError(f"{source}: the drawing has no units ({what}); give them "
                             f"with --units ({', '.join(UNITS_MM)})")
        return UNITS_MM[units], units, problems
    name = _INSUNITS_SUPPORTED.get(code)
    if name is None:
        raise UnitsError(f"{source}: $INSUNITS = {code} ({INSUNITS_NAMES.get(code, 'unknown')}) "
                         f"is not supported; expected {', '.join(UNITS_MM)}")
    if units is not None and units != name:
        raise UnitsError(f"{source}: --units {units} contradicts $INSUNITS = {code} ({name})")
    if name != "mm":
        problems.append(Problem(code="units_converted",
                                message=f"coordinates converted from {name} to mm "
                                        f"($INSUNITS = {code})"))
    return UNITS_MM[name], name, problems


def _has_header(path: str) -> bool:
    """Whether the file's first section is a HEADER (binary DXF: trust the header read)."""
    with open(path, "rb") as fh:
        head = fh.read(1 << 16)
    if head.startswith(b"AutoCAD Binary DXF"):
        return True
    lines = [ln.strip().upper() for ln in head.splitlines()]
    for k in range(len(lines) - 3):
        if lines[k] == b"0" and lines[k + 1] == b"SECTION" and lines[k + 2] == b"2":
            return lines[k + 3] == b"HEADER"
    return False


def _one_line(text: str) -> str:
    """``text`` on one line: ezdxf quotes the damaged file's text, line breaks and all
    (``\\r``, ``\\x85``, ``\\u2028``, ...)."""
    return " ".join(text.splitlines())


def _load(path: str) -> tuple[Any, list[Problem]]:
    """The document (``ezdxf.readfile``, ``ezdxf.recover`` after any read error)."""
    import ezdxf
    from ezdxf import recover

    if not os.path.exists(path):
        raise InputError(f"{path}: no such file")
    if os.path.isdir(path):
        raise InputError(f"{path}: is a folder, not a DXF file")
    try:
        doc = ezdxf.readfile(path)
        return doc, []
    except OSError as exc:
        raise InputError(f"{path}: not a readable DXF file ({_one_line(str(exc))})") from exc
    except Exception as exc:  # any read error: DXFStructureError, DXFTypeError, ValueError, ...
        first = _one_line(f"{type(exc).__name__}: {exc}")
        log.info("%s: %s; reading again with ezdxf.recover", path, first)
    try:
        doc, auditor = recover.readfile(path)
    except Exception as exc:
        raise InputError(f"{path}: not a readable DXF file ({first}; ezdxf.recover: "
                         f"{_one_line(f'{type(exc).__name__}: {exc}')})") from exc
    problems = [Problem(code="recovered",
                        message=f"the file was damaged ({first}); read with ezdxf.recover")]
    for fix in auditor.fixes:
        problems.append(Problem(code="recovered", message=str(fix.message)))
    for err in auditor.errors:
        problems.append(Problem(code="recover_error", message=str(err.message)))
    return doc, problems


def read_dxf(path: str | os.PathLike, *, units: str | None = None,
             sheet_size: tuple[float, float] | None = None, sheet_layer: str | None = None,
             part_layers: Iterable[str] | None = None, ignore_layers: Iterable[str] | None = None,
             chord_tolerance_mm: float = curves.DEFAULT_CHORD_TOLERANCE_MM,
             join_tolerance_mm: float = 0.01, open_loops: str = "exclude",
             edge_tolerance_mm: float = DEFAULT_EDGE_TOLERANCE_MM,
             max_entities: int = MAX_EXPANDED_ENTITIES) -> Plan:
    """Read a nesting plan from a DXF file.

    Parameters
    ----------
    path : path-like
    units : {"mm", "cm", "m", "inch"} or None
        Drawing units when ``$INSUNITS`` is 0 (must agree with it otherwise).
    sheet_size : (width_mm, height_mm) or None
        Sheet size when the drawing has no sheet outline (see :mod:`nesting.regions`).
    sheet_layer, part_layers, ignore_layers
        Classification by layers (see :func:`nesting.regions.classify`).
    chord_tolerance_mm : float
        Chordal tolerance for flattening arcs, ellipses and splines (mm).
    join_tolerance_mm : float
        Largest distance between piece ends that are chained (mm).
    open_loops : {"exclude", "close"}
        What to do with chains that do not close.
    edge_tolerance_mm : float
        Parts reaching at most this far over the sheet edge are clipped to it and reported
        (:mod:`nesting.edge`).
    max_entities : int
        Refuse drawings that expand (blocks, MINSERT arrays) to more entities than this,
        counted before anything is expanded (``--max-entities``). The flattened curves of a
        plan are limited to ``nesting.read.curves.MAX_SEGMENTS`` segments.

    Returns
    -------
    Plan
        ``kind="dxf"``, in mm, with exact areas (``*_measured``) on parts and sheet.

    Raises
    ------
    InputError
        Unreadable or damaged file (non-finite or out-of-range numbers, undefined blocks),
        limits exceeded, no sheet, parts off the sheet: one line naming the file (and the
        entity where there is one). ``UnitsError`` for missing or contradicting units.

    Example
    -------
    >>> from metro.resources import data_path
    >>> plan = read_dxf(data_path("samples/thesis-like.dxf"))
    >>> len(plan.parts), plan.sheet.width_mm, plan.sheet.height_mm
    (7, 600.0, 400.0)
    """
    if open_loops not in OPEN_LOOP_CHOICES:
        raise InputError(f"open_loops: expected one of {', '.join(OPEN_LOOP_CHOICES)}, "
                         f"got {open_loops!r}")
    if not (join_tolerance_mm > 0):
        raise InputError(f"join tolerance: expected a number > 0 mm, got {join_tolerance_mm!r}")
    if not (chord_tolerance_mm >= curves.MIN_CHORD_TOLERANCE_MM):
        raise InputError(f"chord tolerance: expected a number >= "
                         f"{curves.MIN_CHORD_TOLERANCE_MM:g} mm, got {chord_tolerance_mm!r}")
    if not (isinstance(max_entities, int) and max_entities >= 1):
        raise InputError(f"max_entities: expected a whole number >= 1, got {max_entities!r}")
    source = os.fspath(path)
    doc, problems = _load(source)
    try:
        return _read(doc, problems, source, units=units, sheet_size=sheet_size,
                     sheet_layer=sheet_layer, part_layers=part_layers,
                     ignore_layers=ignore_layers, chord_tolerance_mm=chord_tolerance_mm,
                     join_tolerance_mm=join_tolerance_mm, open_loops=open_loops,
                     edge_tolerance_mm=edge_tolerance_mm, max_entities=max_entities)
    except InputError as exc:
        if source in str(exc):
            raise
        raise type(exc)(f"{source}: {exc}") from exc
    except Exception as exc:  # ezdxf or geometry errors on a damaged file: located, exit 3
        raise InputError(f"{source}: cannot read the drawing ({type(exc).__name__}: "
                         f"{str(exc).splitlines()[0] if str(exc) else ''})") from exc


def _read(doc: Any, problems: list[Problem], source: str, *, units: str | None,
          sheet_size: tuple[float, float] | None, sheet_layer: str | None,
          part_layers: Iterable[str] | None, ignore_layers: Iterable[str] | None,
          chord_tolerance_mm: float, join_tolerance_mm: float, open_loops: str,
          edge_tolerance_mm: float, max_entities: int) -> Plan:
    factor, unit_name, unit_problems = _units_factor(doc, units, source)
    n_entities = expanded_count(doc, doc.modelspace())
    if n_entities > max_entities:
        raise InputError(f"{source}: the drawing expands to {n_entities:,} entities (blocks and "
                         f"MINSERT arrays), more than the limit of {max_entities:,} expanded "
                         f"entities; --max-entities raises it")
    segments = 0
    problems += unit_problems
    tol = chord_tolerance_mm / factor  # flatten in drawing units, then scale
    ignore = {s.upper() for s in ignore_layers} if ignore_layers else set()
    ignored: list[Ignored] = []
    pending: list[tuple[curves.Flat, str, str, bool]] = []
    raws: list[tuple[_Raw, str, str, bool]] = []
    open_pieces: list[_Piece] = []
    unsupported: dict[str, int] = {}
    ignored_layer: dict[str, int] = {}
    text_count = 0
    for e, layer in _entities(doc.modelspace(), problems=problems):
        t = e.dxftype()
        if layer.upper() in ignore:
            ignored_layer[layer] = ignored_layer.get(layer, 0) + 1
            continue
        if t in _TEXT_TYPES:
            text_count += 1
            try:
                ins = _xy(e.dxf.insert) if e.dxf.hasattr("insert") else (0.0, 0.0)
            except (AttributeError, TypeError):
                ins = (0.0, 0.0)
            ignored.append(Ignored(kind="text", x_mm=ins[0] * factor, y_mm=ins[1] * factor,
                                   detail=f"{t} on layer {layer}"))
            continue
        if t not in {"LINE", "ARC", "CIRCLE", "ELLIPSE", "LWPOLYLINE", "POLYLINE", "SPLINE"}:
            unsupported[t] = unsupported.get(t, 0) + 1
            continue
        if not _planar(e) and t not in ("LINE", "POLYLINE", "SPLINE", "ELLIPSE"):
            problems.append(Problem(code="not_planar", message="entity not in the XY plane; "
                                    "left out", where=_where(e)))
            continue
        try:
            res = _flatten(e, tol, factor)
        except curves.SegmentLimitError as exc:
            raise _too_many_segments(source, _where(e), exc.needed, chord_tolerance_mm) from exc
        except InputError as exc:
            raise InputError(f"{source}: {_where(e)}: {exc}") from exc
        except Exception as exc:  # any geometry error becomes a located problem
            problems.append(Problem(code="bad_entity", where=_where(e),
                                    message=f"cannot use entity: {type(exc).__name__}: {exc}"))
            continue
        if res is None:
            problems.append(Problem(code="degenerate", message="entity without length; left out",
                                    where=_where(e)))
            continue
        flat, closed = res
        if isinstance(flat, _Raw):
            raws.append((flat, layer, _where(e), t == "CIRCLE"))
            continue
        segments += len(flat.points) - 1
        if segments > curves.MAX_SEGMENTS:
            raise _too_many_segments(source, f"up to {_where(e)}", segments, chord_tolerance_mm)
        if factor != 1.0:
            flat = curves.Flat(points=flat.points * factor,
                               area_correction_mm2=flat.area_correction_mm2 * factor * factor,
                               length_mm=flat.length_mm * factor)
        if closed:
            pending.append((flat, layer, _where(e), t == "ELLIPSE"))
        else:
            open_pieces.append(_Piece(flat=flat, layer=layer, where=_where(e)))
    try:
        flats = curves.bulge_polylines([(r.points * factor, r.bulges, r.closed)
                                        for r, *_ in raws], tol=chord_tolerance_mm,
                                       max_segments=curves.MAX_SEGMENTS - segments)
    except curves.SegmentLimitError as exc:
        where = raws[exc.index][2] if exc.index is not None else "the polylines"
        raise _too_many_segments(source, f"{where} and the rest", exc.needed + segments,
                                 chord_tolerance_mm) from exc
    for flat, (raw, layer, where, is_circle) in zip(flats, raws, strict=True):
        if raw.closed:
            pending.append((flat, layer, where, is_circle))
        else:
            open_pieces.append(_Piece(flat=flat, layer=layer, where=where))
    for t, n in sorted(unsupported.items()):
        problems.append(Problem(code="unsupported_entity", message=f"{n} {t} entit"
                                f"{'y' if n == 1 else 'ies'} not supported; left out"))
    for lay, n in sorted(ignored_layer.items()):
        problems.append(Problem(code="layer_ignored",
                                message=f"{n} entit{'y' if n == 1 else 'ies'} on ignored layer "
                                        f"{lay}"))
    if text_count:
        log.info("%s: %d text/dimension entities left out", source, text_count)
    closed_loops = _loops_from(pending, problems)
    closed_loops += _chain(open_pieces, join_tolerance_mm, open_loops, problems, ignored)
    try:
        cls = classify(closed_loops, sheet_size=sheet_size, sheet_layer=sheet_layer,
                       part_layers=part_layers, ignore_layers=None, source=source,
                       edge_tolerance_mm=edge_tolerance_mm)
    except InputError as exc:
        gaps = _gaps_summary(problems)
        if gaps:
            raise InputError(f"{exc}; {gaps}") from exc
        raise
    layers = sorted({lp.layer or "0" for lp in closed_loops})
    return Plan(sheet=cls.sheet, parts=cls.parts, source=source, kind="dxf",
                ignored=tuple(ignored) + cls.ignored, problems=tuple(problems) + cls.problems,
                source_units=unit_name, chord_tolerance_mm=chord_tolerance_mm,
                info={"dxf_version": doc.dxfversion, "layers": layers,
                      "join_tolerance_mm": join_tolerance_mm, "open_loops": open_loops})


def _too_many_segments(source: str, where: str, needed: float, tol: float) -> InputError:
    shown = f"{needed:,.0f}" if needed < float("inf") else "infinitely many"
    return InputError(f"{source}: {where}: flattening needs {shown} segments, more than the "
                      f"limit of {curves.MAX_SEGMENTS:,} (nesting.read.curves.MAX_SEGMENTS); a "
                      f"larger --chord-tol (now {tol:g} mm) needs fewer")


def _gaps_summary(problems: list[Problem]) -> str:
    """One clause naming the open chains left out: their gaps and the options that close them."""
    from nesting.read.dxf_loops import _closing_tol

    gaps = [p for p in problems if p.code == "open_loop"]
    if not gaps:
        return ""
    sizes = [float(p.message.split("gap of ", 1)[1].split(" mm", 1)[0]) for p in gaps]
    shown = "; ".join(p.message.split("open contour: ", 1)[1].split("; excluded", 1)[0]
                      + (f" ({p.where})" if p.where else "") for p in gaps[:3])
    more = f"; and {len(gaps) - 3} more" if len(gaps) > 3 else ""
    return (f"{len(gaps)} open chain{'s' if len(gaps) != 1 else ''} left out: {shown}{more} "
            f"(--join-tol {_closing_tol(max(sizes)):g} would chain "
            f"{'them' if len(gaps) != 1 else 'it'}, --open-loops close closes "
            f"{'them' if len(gaps) != 1 else 'it'} with a line)")
