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
from metro.io.iges_points import _assemble, _batch_points, _check_coordinates
from metro.io.nurbs import arc_length_samples, bspline_points

#: Largest IGES file read, in bytes (512 MiB: about two million points written one entity
#: 116 per point, three 81-byte lines each, as CMMs export them).
MAX_IGES_BYTES = 512 * 2**20
#: Highest B-spline degree read (entity 126; CAD systems write at most about 25): evaluation
#: costs degree squared per point.
MAX_BSPLINE_DEGREE = 50
_COPIOUS_POINT_FORMS = {1: 1, 2: 2, 3: 3, 11: 1, 12: 2, 13: 3, 63: 1}
_COPIOUS_ANNOTATION = {20: "centerline", 21: "centerline", 31: "section", 32: "section",
                       33: "section", 34: "section", 35: "section", 36: "section",
                       37: "section", 38: "section", 40: "witness line"}

def _file_bytes(path: Path, name: str) -> bytes:
    """The file's bytes, at most :data:`MAX_IGES_BYTES`."""
    from metro.io import read_file_bytes

    return read_file_bytes(path, max_bytes=MAX_IGES_BYTES, name=name)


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
    # the bytes are only referenced by the line arrays: freed once those are dropped below
    sections, sizes, plines, d_rows = _read_lines(_file_bytes(path, name), err)
    problems: list[Problem] = []
    if not sizes["T"]:
        last = next(s for s in reversed(_SECTIONS) if sizes[s])
        raise err(last, sizes[last], "file ends here without a T section (truncated)")
    if sizes["D"] % 2:
        raise err("D", sizes["D"], "directory entry has only its first line (truncated)")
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
    del d_rows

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

    step_model = None if curve_step_mm is None else curve_step_mm / unit_mm
    referenced_xforms = set(np.unique(dir_entries.xform[dir_entries.xform != 0]).tolist())
    batch_k, batch_xyz = _batch_points(dir_entries, plines, pd, rd)
    rest = np.ones(len(dir_entries), dtype=bool)
    rest[batch_k] = False
    others: list[tuple[int, NDArray[np.float64], EntityRecord]] = []   # entry, points, record
    last_k, last_point = -1, None          # the last entity read one by one, its last point
    for ek in np.flatnonzero(rest).tolist():
        seq = 2 * ek + 1
        e = dir_entries[seq]
        etype, form = e["type"], e["form"]
        if etype == 116 and not e["xform"] and e["use"] not in ("01", "05"):
            f = params(seq)
            if len(f) < 4:
                raise err("P", e["pptr"], f"entity 116 (D {seq}) needs 3 values from "
                                          f"parameter 2, got {len(f) - 1}")
            try:
                xyz = (to_float(f[1]), to_float(f[2]), to_float(f[3]))
            except ValueError as exc:
                raise err("P", e["pptr"], f"entity 116 (D {seq}): {exc}") from None
            others.append((ek, np.array([xyz], dtype=float),
                           EntityRecord(entity_type=116, form=form, d_sequence=seq,
                                        n_points=1, name="point")))
            last_k, last_point = ek, xyz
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
        if etype == 110:
            j = int(np.searchsorted(batch_k, ek)) - 1     # the last point entity read at once
            prev = batch_xyz[j] if j >= 0 and batch_k[j] > last_k else last_point
            if prev is not None and np.array_equal(np.asarray(prev), pts[0]):
                pts = pts[1:]
        if len(pts) == 0:
            problems.append(Problem(code="empty-entity", where=where,
                                    message=f"entity {label} has no points"))
            continue
        others.append((ek, pts, EntityRecord(entity_type=etype, form=form, d_sequence=seq,
                                            n_points=len(pts), name=ename)))
        last_k, last_point = ek, pts[-1]
    plines.release()    # the last reference to the file's bytes
    p3, cid, entities = _assemble(batch_k, batch_xyz, dir_entries.form[batch_k], others)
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
