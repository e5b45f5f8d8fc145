"""Reader of IGES files (the 80-column fixed ASCII format) for point clouds.

What is read
------------
Sections S (start), G (global), D (directory entries, two 80-column lines each),
P (parameter data) and T (terminate) are checked: section letters in order, sequence
numbers counting 1, 2, 3 ... in each section, D-entry pointers into P and P lines
pointing back at their D entry, the T-section counts. The parameter and record
delimiters come from the first two global fields; Hollerith strings (``5HHELLO``) may
contain either delimiter. Numbers may use ``E`` or ``D`` exponents (``1.5D-3``).

Entities giving points (model space, in mm after the global section's units):

=====  =========================================================================
116    point
106    copious data, forms 1, 2, 3 (point sets), 11, 12, 13 (piecewise linear
       curves), 63 (closed planar curve); annotation forms 20, 21, 31-38, 40 are
       skipped as annotation
110    line: its two end points (a start point equal to the previous end is dropped)
126    rational B-spline curve, evaluated at ``curve_points`` parameter values or at
       ``curve_step_mm`` arc-length steps (de Boor / Cox recursion, own implementation)
=====  =========================================================================

A transformation matrix (entity 124, chained through its own pointer) is applied when
an entity points to one. Every other entity, annotation entities (use flag 01) and
parameter-space curves (use flag 05) are listed in ``skipped`` with the reason. Blank
fields take the IGES defaults. Truncated or inconsistent files raise
:class:`~metro.errors.InputError` naming the section and sequence number, e.g.
``part.igs: P section sequence 12: entity 106 (D 5) needs 300 coordinates, got 60``.

References
----------
US PRO/IPO-100, Initial Graphics Exchange Specification 5.3 (1996), sections 2.2
(file structure), 4.7 (entity 106), 4.13 (110), 4.21 (116), 4.23 (124), 4.24 (126).
"""

from __future__ import annotations

import re
from os import PathLike
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from metro.errors import InputError
from metro.io.cloud import EntityRecord, PointCloud, Problem, build_cloud, check_units
from metro.io.iges_directory import ENTITY_NAMES, _check_counts, _directory
from metro.io.iges_format import (
    _SECTIONS,
    _Err,
    _int,
    _parse_global,
    _read_lines,
    _units_from_global,
    to_float,
    tokenize,
)
from metro.io.nurbs import arc_length_samples, bspline_points

#: Highest B-spline degree read (entity 126; CAD systems write at most about 25): evaluation
#: costs degree squared per point.
MAX_BSPLINE_DEGREE = 50
_COPIOUS_POINT_FORMS = {1: 1, 2: 2, 3: 3, 11: 1, 12: 2, 13: 3, 63: 1}
_COPIOUS_ANNOTATION = {20: "centerline", 21: "centerline", 31: "section", 32: "section",
                       33: "section", 34: "section", 35: "section", 36: "section",
                       37: "section", 38: "section", 40: "witness line"}

def _batch_points(dir_entries: dict[int, dict], plines, pd: str, rd: str
                  ) -> dict[int, tuple[float, float, float]]:
    """Many one-line point entities (116) read in one pass; {} when anything is unusual
    (Hollerith text, ``D`` exponents, blanks...), so that the careful path reports it."""
    cand = [seq for seq, e in dir_entries.items() if e["type"] == 116 and not e["xform"]
            and e["use"] not in ("01", "05") and e["pcount"] == 1]
    if len(cand) < 64:
        return {}
    rows = plines.rows[np.array([dir_entries[q]["pptr"] - 1 for q in cand]), :64]
    text = np.hstack([rows, np.full((len(cand), 1), 10, np.uint8)]).tobytes().decode("latin-1")
    if any(c in text for c in "HhDd_"):
        return {}
    p, r = re.escape(pd), re.escape(rd)
    field = rf"([^{p}{r}\n]*)"
    found = re.findall(rf"^\s*116\s*{p}{field}{p}{field}{p}{field}[{p}{r}]", text, re.M)
    if len(found) != len(cand):
        return {}
    try:
        values = np.array(found, dtype=float)
    except ValueError:
        return {}
    if not np.all(np.isfinite(values)):
        return {}
    return dict(zip(cand, map(tuple, values.tolist()), strict=True))


def _check_coordinates(p3: NDArray[np.float64], cid: NDArray[np.int64],
                       entities: list[EntityRecord], unit_mm: float | None, units: str | None,
                       err: _Err) -> None:
    """Refuse non-finite coordinates and those beyond +/-MAX_COORDINATE_MM (in mm), naming the
    first entity that has one."""
    from metro.io.cloud import UNITS_TO_MM
    from metro.io.csv import MAX_COORDINATE_MM

    mm = UNITS_TO_MM[units] if unit_mm is None else unit_mm
    with np.errstate(all="ignore"):
        bad = ~(np.abs(p3 * mm) <= MAX_COORDINATE_MM).all(axis=1)
    if bad.any():
        i = int(np.argmax(bad))
        rec = entities[int(cid[i])]
        v = p3[i][~(np.abs(p3[i] * mm) <= MAX_COORDINATE_MM)][0]
        what = "beyond" if np.isfinite(v * mm) else "not finite, or beyond"
        raise err("D", rec.d_sequence, f"entity {rec.entity_type} (D {rec.d_sequence}): "
                                       f"coordinate {v:g} {what} +/-{MAX_COORDINATE_MM:g} mm "
                                       "(metro.io.csv.MAX_COORDINATE_MM); not read")


def read_iges(path: str | PathLike, *, units: str | None = None, plane: str | None = None,
              curve_points: int = 200, curve_step_mm: float | None = None) -> PointCloud:
    """Read the points of an IGES file into a :class:`~metro.io.cloud.PointCloud` (mm).

    Parameters
    ----------
    path : path-like
    units : {"mm", "inch", "um"}, optional
        Override the global section's units (noted as ``units-override`` when different).
    plane : {"best", "xy", "yz", "zx", "xz"}, optional
        Projection plane for the 3-D points (default: z = const kept as x, y; otherwise the
        best-fit plane).
    curve_points : int
        Points per B-spline curve (entity 126), uniform in the curve parameter; >= 2.
    curve_step_mm : float, optional
        Instead of ``curve_points``: sample B-spline curves at this arc-length step (mm).

    Returns
    -------
    PointCloud
        ``entities`` lists what was read, ``skipped`` what was not and why.

    Raises
    ------
    InputError
        Truncated or inconsistent file (message names section and sequence number).
    """
    path = Path(path)
    name = path.name
    err = _Err(name)
    units = check_units(units, what=f"{name}: units")
    if int(curve_points) < 2:
        raise InputError(f"curve_points must be >= 2, got {curve_points}")
    if curve_step_mm is not None and not curve_step_mm > 0:
        raise InputError(f"curve_step_mm must be > 0, got {curve_step_mm}")
    from metro.io import MAX_CSV_BYTES, read_file_bytes

    sections, plines, d_rows = _read_lines(read_file_bytes(path, max_bytes=MAX_CSV_BYTES,
                                                           name=name), err)
    problems: list[Problem] = []
    sizes = {k: len(v) for k, v in sections.items()}
    sizes["P"] = len(plines)
    if not sizes["T"]:
        last = next(s for s in reversed(_SECTIONS) if sizes[s])
        raise err(last, sizes[last], "file ends here without a T section (truncated)")
    dlines = sections["D"]
    if len(dlines) % 2:
        raise err("D", len(dlines), "directory entry has only its first line (truncated)")
    pd, rd, gfields = _parse_global(sections["G"], err)
    _check_counts(sections, sizes, err)
    unit_name, unit_mm, stated = _units_from_global(gfields, problems)
    try:
        scale = to_float(gfields[12]) if len(gfields) > 12 else 1.0
    except ValueError:
        scale = 1.0
    if scale not in (0.0, 1.0):
        problems.append(Problem(code="model-scale", where="G field 13",
                                message=f"model space scale {scale:g} ignored "
                                        "(coordinates read as model units)"))

    dir_entries = _directory(d_rows, plines, err)

    def raw_text(seq: int) -> str:
        e = dir_entries[seq]
        return plines.text(e["pptr"] - 1, e["pptr"] - 1 + e["pcount"])

    def params(seq: int, text: str | None = None) -> list[str]:
        e = dir_entries[seq]
        fields = tokenize(raw_text(seq) if text is None else text, pd, rd)
        try:
            first = _int(fields[0])
        except (ValueError, IndexError):
            first = None
        if first != e["type"]:
            raise err("P", e["pptr"], f"parameter data starts with {fields[:1]}, expected "
                                      f"entity type {e['type']} of D {seq}")
        return fields

    def fast_numbers(seq: int) -> NDArray[np.float64] | None:
        """All parameters as floats when the text is plain numbers (big copious data)."""
        import warnings

        text = raw_text(seq)
        if "H" in text or "h" in text or "D" in text or "d" in text:
            return None
        end = text.find(rd)
        body = text if end < 0 else text[:end]
        if pd != ",":
            body = body.replace(",", " ").replace(pd, ",")
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            try:
                values = np.fromstring(body, dtype=float, sep=",")
            except (ValueError, DeprecationWarning):
                return None
        if len(values) != body.count(",") + 1:
            return None
        return values

    def numbers(seq: int, fields: list[str], start: int, count: int) -> NDArray[np.float64]:
        e = dir_entries[seq]
        vals = fields[start:start + count]
        if len(vals) < count:
            raise err("P", e["pptr"], f"entity {e['type']} (D {seq}) needs {count} values "
                                      f"from parameter {start + 1}, got {len(vals)}")
        try:
            return np.array(vals, dtype=float)
        except ValueError:
            try:
                return np.array([to_float(v) for v in vals])
            except ValueError as exc:
                raise err("P", e["pptr"], f"entity {e['type']} (D {seq}): {exc}") from None

    xform_cache: dict[int, tuple[NDArray, NDArray]] = {}

    def matrix(seq: int, chain: tuple[int, ...] = ()) -> tuple[NDArray, NDArray]:
        # iterative: follow the chain to its end (or a cached matrix), then compose back
        walk: list[int] = []
        seen = set(chain)
        prev = chain[-1] if chain else seq
        while seq and seq not in xform_cache:
            if seq not in dir_entries:
                raise err("D", prev, f"transformation pointer {seq} is not a directory entry")
            e = dir_entries[seq]
            if e["type"] != 124:
                raise err("D", prev, f"transformation pointer {seq} is entity {e['type']}, "
                                     "not 124")
            if seq in seen:
                raise err("D", seq, "transformation matrices point at each other in a loop")
            seen.add(seq)
            walk.append(seq)
            prev, seq = seq, e["xform"]
        r2, t2 = xform_cache[seq] if seq else (np.eye(3), np.zeros(3))
        for s in reversed(walk):
            v = numbers(s, params(s), 1, 12).reshape(3, 4)
            with np.errstate(all="ignore"):
                r2, t2 = r2 @ v[:, :3], r2 @ v[:, 3] + t2
            xform_cache[s] = (r2, t2)
        return r2, t2

    chunks: list[NDArray[np.float64]] = []
    pending: list[tuple[float, float, float]] = []    # points of 116 entities, batched
    counts: list[int] = []
    entities: list[EntityRecord] = []
    last_point: tuple[float, ...] | NDArray[np.float64] | None = None
    step_model = None if curve_step_mm is None else curve_step_mm / unit_mm
    referenced_xforms = {e["xform"] for e in dir_entries.values() if e["xform"]}
    batch = _batch_points(dir_entries, plines, pd, rd)
    for seq, e in dir_entries.items():
        etype, form = e["type"], e["form"]
        if seq in batch:
            xyz = batch[seq]
            pending.append(xyz)
            counts.append(1)
            entities.append(EntityRecord(entity_type=116, form=form, d_sequence=seq,
                                         n_points=1, name="point"))
            last_point = xyz
            continue
        if etype == 116 and not e["xform"] and e["use"] not in ("01", "05"):
            f = params(seq)
            if len(f) < 4:
                raise err("P", e["pptr"], f"entity 116 (D {seq}) needs 3 values from "
                                          f"parameter 2, got {len(f) - 1}")
            try:
                xyz = (to_float(f[1]), to_float(f[2]), to_float(f[3]))
            except ValueError as exc:
                raise err("P", e["pptr"], f"entity 116 (D {seq}): {exc}") from None
            pending.append(xyz)
            counts.append(1)
            entities.append(EntityRecord(entity_type=116, form=form, d_sequence=seq,
                                         n_points=1, name="point"))
            last_point = xyz
            continue
        label = f"{etype} ({ENTITY_NAMES.get(etype, 'unknown entity')})"
        where = f"D {seq}"
        if etype == 124:
            if seq not in referenced_xforms:
                problems.append(Problem(code="skipped-entity", where=where,
                                        message=f"entity {label} not used by any entity"))
            continue
        if etype not in (106, 110, 116, 126):
            problems.append(Problem(code="skipped-entity", where=where,
                                    message=f"entity {label} form {form}: not a point entity "
                                            "metro reads (116, 106, 110, 126)"))
            continue
        if e["use"] == "01":
            problems.append(Problem(code="annotation-entity", where=where,
                                    message=f"entity {label} form {form} is annotation "
                                            "(use flag 01)"))
            continue
        if e["use"] == "05":
            problems.append(Problem(code="skipped-entity", where=where,
                                    message=f"entity {label} is a curve in a surface's "
                                            "parameter space (use flag 05)"))
            continue
        if etype == 106 and form in _COPIOUS_ANNOTATION:
            problems.append(Problem(code="annotation-entity", where=where,
                                    message=f"entity 106 form {form} is a "
                                            f"{_COPIOUS_ANNOTATION[form]} (annotation)"))
            continue
        if etype == 106 and form not in _COPIOUS_POINT_FORMS:
            problems.append(Problem(code="skipped-entity", where=where,
                                    message=f"entity 106 form {form} not read (forms read: "
                                            "1, 2, 3, 11, 12, 13, 63)"))
            continue
        fast = fast_numbers(seq) if etype == 106 and e["pcount"] > 8 else None
        if fast is not None and (len(fast) < 1 or fast[0] != 106):
            fast = None
        f = params(seq) if fast is None else []

        def get(start: int, count: int, seq=seq, f=f, fast=fast, e=e) -> NDArray[np.float64]:
            if fast is None:
                return numbers(seq, f, start, count)
            if len(fast) < start + count:
                raise err("P", e["pptr"], f"entity {e['type']} (D {seq}) needs {count} values "
                                          f"from parameter {start + 1}, "
                                          f"got {max(0, len(fast) - start)}")
            return fast[start:start + count]

        if etype == 116:
            pts = numbers(seq, f, 1, 3).reshape(1, 3)
            ename = "point"
        elif etype == 110:
            pts = numbers(seq, f, 1, 6).reshape(2, 3)
            ename = "line"
        elif etype == 106:
            head = ([str(v) for v in fast[:3]] if fast is not None else f[:3]) + ["", "", ""]
            try:
                ip, n = _int(head[1]), _int(head[2])
            except ValueError as exc:
                raise err("P", e["pptr"], f"entity 106 (D {seq}): {exc}") from None
            if ip not in (1, 2, 3):
                raise err("P", e["pptr"], f"entity 106 (D {seq}): interpretation flag IP = "
                                          f"{ip}, expected 1, 2 or 3")
            if n < 0:
                raise err("P", e["pptr"], f"entity 106 (D {seq}): negative point count {n}")
            if ip == 1:
                zt = get(3, 1)[0]
                xy = get(4, 2 * n).reshape(n, 2)
                pts = np.column_stack([xy, np.full(n, zt)])
            else:
                width = 3 if ip == 2 else 6
                pts = get(3, width * n).reshape(n, width)[:, :3]
            ename = "copious data"
        else:  # 126
            try:
                k, m = _int(f[1]), _int(f[2])
                prop = [_int(x) for x in f[3:7]]
            except (ValueError, IndexError):
                raise err("P", e["pptr"], f"entity 126 (D {seq}): bad K, M or PROP fields"
                          ) from None
            if m < 0 or k < m:
                raise err("P", e["pptr"], f"entity 126 (D {seq}): needs K >= M >= 0, "
                                          f"got K = {k}, M = {m}")
            if m > MAX_BSPLINE_DEGREE:
                raise err("P", e["pptr"], f"entity 126 (D {seq}): degree {m} above the limit "
                                          f"of {MAX_BSPLINE_DEGREE} "
                                          "(metro.io.iges.MAX_BSPLINE_DEGREE)")
            nk = k + m + 2
            vals = numbers(seq, f, 7, nk + 4 * (k + 1) + 2)
            knots = vals[:nk]
            w = vals[nk:nk + k + 1]
            cp = vals[nk + k + 1:nk + 4 * (k + 1)].reshape(k + 1, 3)
            t0, t1 = vals[-2], vals[-1]
            if not np.isfinite(vals).all():
                raise err("P", e["pptr"], f"entity 126 (D {seq}): a knot, weight, control "
                                          "point or parameter is not a finite number")
            if np.any(np.diff(knots) < 0):
                raise err("P", e["pptr"], f"entity 126 (D {seq}): knots decrease")
            if np.any(w <= 0):
                raise err("P", e["pptr"], f"entity 126 (D {seq}): weights must be positive")
            if not (knots[m] <= t0 < t1 <= knots[k + 1]):
                problems.append(Problem(code="parameter-range", where=where,
                                        message=f"entity 126 range [{t0:g}, {t1:g}] outside the "
                                                "knots; the knot range is used"))
                t0, t1 = knots[m], knots[k + 1]

            def curve(t, knots=knots, w=w, cp=cp, m=m):
                return bspline_points(knots, w, cp, m, t)

            pts = arc_length_samples(curve, t0, t1, int(curve_points), step_model)
            if prop[1] == 1 and len(pts) > 2 and np.allclose(pts[0], pts[-1], atol=1e-12,
                                                              rtol=0):
                pts = pts[:-1]
            ename = "rational B-spline curve"
        if etype == 106 and form == 63 and len(pts) > 2 and np.array_equal(pts[0], pts[-1]):
            pts = pts[:-1]
        if e["xform"]:
            r, tr = matrix(e["xform"], (seq,))
            with np.errstate(all="ignore"):
                pts = pts @ r.T + tr
        if etype == 110 and last_point is not None and \
                np.array_equal(np.asarray(last_point), pts[0]):
            pts = pts[1:]
        if len(pts) == 0:
            problems.append(Problem(code="empty-entity", where=where,
                                    message=f"entity {label} has no points"))
            continue
        if pending:
            chunks.append(np.array(pending, dtype=float))
            pending.clear()
        chunks.append(pts)
        counts.append(len(pts))
        last_point = pts[-1]
        entities.append(EntityRecord(entity_type=etype, form=form, d_sequence=seq,
                                     n_points=len(pts), name=ename))
    if pending:
        chunks.append(np.array(pending, dtype=float))
    p3 = np.concatenate(chunks) if chunks else np.zeros((0, 3))
    cid = np.repeat(np.arange(len(counts), dtype=np.int64), counts)
    _check_coordinates(p3, cid, entities, unit_mm if units is None else None, units, err)
    has_z = bool(np.any(p3[:, 2] != 0))
    if units is not None:
        from metro.io.cloud import UNITS_TO_MM

        if units != unit_name:
            problems.append(Problem(code="units-override", where="G field 14",
                                    message=f"file says {unit_name}, read as {units} (--units)"))
        unit_name, unit_mm, source = units, UNITS_TO_MM[units], "option"
    else:
        source = "file" if stated else "default"
    return build_cloud(p3 * unit_mm, curve_ids=cid, source=name, format="iges", units=unit_name,
                       units_source=source, problems=problems, plane=plane, has_z=has_z,
                       entities=tuple(entities))
