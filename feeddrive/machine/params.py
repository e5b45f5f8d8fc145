"""Machine parameters of a feed drive, loaded from a TOML preset (thesis ch. 3-4).

API (for the simulator and the studies)
---------------------------------------
``load_machine(preset_or_path, *, overrides=()) -> Machine``
    Read a bundled preset (``"mazak-stx48"``, ``"fibre-gantry-ac"``) or a TOML file;
    ``overrides`` are ``"x.controller.kp=3000"`` strings (the CLI's ``--set``; also
    ``"axes.x.controller.kp=3000"``, ``"cnc.ts_s=0.002"``, ``"dac.bits=12"``).
    Every problem raises :class:`feeddrive.errors.InputError` naming file and key.
``list_presets() -> list[str]``
    Names of the bundled presets.
``Machine``  (``name``, ``description``, ``source``, ``cnc``, ``dac``, ``axes``)
    ``machine.axis("x") -> Axis``; ``machine.axis_names -> ("x", "y")``;
    ``machine.with_controller("x", kp=...) -> Machine`` (a copy with new gains).
``Cnc``  ``ts_s`` (position-loop period [s]), ``fmax_mm_min`` (rapid feed, 3.21).
``Dac``  ``umax_v`` [V], ``bits``.
``Axis``  ``name``, ``motor``, ``speed_loop``, ``transmission``, ``encoder``, ``load``,
    ``controller``.
``Motor``  ``rated_torque_nm``, ``max_torque_nm``, ``rated_current_a``, ``max_current_a``,
    ``max_speed_rpm``, ``b_nms_per_rad``, ``j_kgm2``, ``r_ohm``, ``l_h`` (0: neglected),
    ``kt_nm_per_a``, ``kemf_v_s_per_rad`` (the thesis's motor "Kv").
``SpeedLoop``  ``kth_v_s_per_rad`` (tacho), ``ka`` (amplifier gain, ``None``: Ub/Umax, 4.3).
``Transmission``  ``ratio`` (i = w_motor / w_screw, 3.28), ``pitch_mm``,
    ``screw_diameter_mm``, ``screw_length_mm``, ``density_kg_m3``, ``screw_efficiency``,
    ``gear_efficiency``, ``coupling_j_kgm2``, ``pinion_j_kgm2``, ``wheel_j_kgm2``.
``Encoder``  ``pulses_per_rev``, ``quadrature`` (1, 2 or 4).
``AxisLoad``  ``mass_kg``, ``friction_coefficient``, ``preload_nm``, ``rapid_feed_mm_min``,
    ``rapid_accel_m_s2``, ``rapid_force_n``, ``cutting_feed_mm_min``, ``cutting_accel_m_s2``,
    ``cutting_force_n``.
``Controller``  panel units of the thesis: ``kp`` [bit/mm], ``kd``, ``kff`` (eq. 3.23).
    In TOML (or ``--set``) each may instead be given in conventional units:
    ``kv_per_s`` for kp, ``td_s`` for kd, ``ff_percent`` for kff; they are converted to
    panel units on loading with :mod:`feeddrive.machine.units`.

``Machine`` and the loading are here; its tables (``Cnc``, ``Dac``, ``Axis`` and the axis's
sections, the validated dataclasses) are in :mod:`feeddrive.machine.sections`.

Derived constants (Ub, Ka, tau, K1, Kc, Kg, BLU, Kv, ...) are in :mod:`feeddrive.machine.derived`;
the controller unit conversions (panel <-> V/m, V/(m/s)) in :mod:`feeddrive.machine.units`.

Example
-------
>>> from feeddrive.machine.params import load_machine
>>> m = load_machine("mazak-stx48", overrides=["x.controller.kp=20480"])
>>> m.axis("x").controller.kp
20480.0
"""

from __future__ import annotations

import dataclasses
import tomllib
import types
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from feeddrive.errors import InputError
from feeddrive.machine.program_setup import program_setup_from
from feeddrive.machine.sections import (
    _AXIS_SECTIONS,
    _CHECK_TEXT,
    _MACHINE_SECTIONS,
    Axis,
    Cnc,
    Controller,
    Dac,
    _validate_value,
)

__all__ = ["Machine", "load_machine", "list_presets", "parse_override"]

# conventional alternatives accepted in a [controller] table: key -> panel key it replaces
_CONVENTIONAL = {"kv_per_s": "kp", "td_s": "kd", "ff_percent": "kff"}


@dataclass(frozen=True, kw_only=True)
class Machine:
    """A machine preset: CNC, DAC and the axes (a read-only mapping name -> Axis)."""

    name: str
    description: str = ""
    source: str = ""
    cnc: Cnc
    dac: Dac
    axes: Mapping[str, Axis]
    #: values G-code programs read from the machine (``[cnc.params]``: ``#<_hal[..]>`` ...)
    gcode_params: Mapping[str, float] = dataclasses.field(default_factory=dict)
    #: kerf width [mm] by tool/D number (``[cnc.kerf]``) for G41/G42
    kerf_table_mm: Mapping[int, float] = dataclasses.field(default_factory=dict)
    #: the stored G28/G30 position, machine coordinates [mm] (``[cnc] home_mm``)
    home_mm: tuple[float, float] = (0.0, 0.0)
    #: the CNC's corner rule and look-ahead (``[cnc.lookahead]``, feeddrive.cnc.corners)
    lookahead: Any = None

    def __post_init__(self) -> None:
        if not self.axes:
            raise InputError(f"{self.source or self.name}: no axes defined ([axes.x] ...)")
        object.__setattr__(self, "axes", types.MappingProxyType(dict(self.axes)))

    @property
    def axis_names(self) -> tuple[str, ...]:
        """Names of the axes in file order."""
        return tuple(self.axes)

    def axis(self, name: str) -> Axis:
        """The axis called ``name`` (case-insensitive); InputError lists the valid ones."""
        key = str(name).lower()
        if key not in self.axes:
            raise InputError(
                f"{self.source or self.name}: no axis {name!r} (valid: {', '.join(self.axes)})"
            )
        return self.axes[key]

    def with_controller(self, axis: str, **changes: float) -> Machine:
        """A copy with the controller of ``axis`` changed (panel units: kp, kd, kff)."""
        ax = self.axis(axis)
        new_ax = dataclasses.replace(ax, controller=dataclasses.replace(ax.controller, **changes))
        axes = dict(self.axes)
        axes[ax.name] = new_ax
        return dataclasses.replace(self, axes=axes)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict of the whole preset."""
        return {
            "name": self.name, "description": self.description, "source": self.source,
            "cnc": self.cnc.to_dict(), "dac": self.dac.to_dict(),
            "axes": {k: a.to_dict() for k, a in self.axes.items()},
        }


# ----------------------------------------------------------------------------- loading

def list_presets() -> list[str]:
    """Names of the bundled machine presets (``data/machines/*.toml``)."""
    from metro.resources import list_data

    return [p.stem for p in list_data("machines", "*.toml")]


#: Largest machine TOML file read, in bytes (a preset is a few KB).
MAX_TOML_BYTES = 1 * 2**20


def _resolve(preset_or_path: str | Path) -> Path:
    text = str(preset_or_path)
    path = Path(text)
    if text.endswith(".toml") or path.parent != Path(".") or path.exists():
        if not path.exists():
            raise InputError(f"{text}: no such machine file")
        return path  # what is not a regular file is refused when read
    from metro.resources import data_path

    try:
        return data_path(f"machines/{text}.toml")
    except FileNotFoundError:
        raise InputError(
            f"unknown machine preset {text!r} (valid: {', '.join(list_presets())}; "
            "or give a path to a .toml file)"
        ) from None


def parse_override(text: str) -> tuple[list[str], Any]:
    """Split ``"x.controller.kp=3000"`` into the key path and the value.

    The value is read as a TOML value (``3000``, ``1e-3``, ``true``, ``"name"``); a bare
    word that is not valid TOML is taken as a string. Shorthand ``x.<section>.<key>``
    means ``axes.x.<section>.<key>``.

    Raises
    ------
    InputError
        Without ``=``, with an empty key or with a path that is not
        ``cnc.<key>``, ``dac.<key>``, ``machine.<key>`` or ``[axes.]<axis>.<section>.<key>``.
    """
    key, sep, raw = str(text).partition("=")
    key = key.strip()
    raw = raw.strip()
    if not sep or not key or not raw:
        raise InputError(f"--set {text!r}: expected KEY=VALUE, e.g. x.controller.kp=3000")
    parts = [p.strip().lower() for p in key.split(".")]
    if any(not p for p in parts):
        raise InputError(f"--set {text!r}: empty name in key {key!r}")
    if parts[0] in _MACHINE_SECTIONS or parts[0] == "machine":
        if len(parts) != 2:
            raise InputError(f"--set {text!r}: expected {parts[0]}.<key>=VALUE")
    else:
        if parts[0] == "axes":
            parts = parts[1:]
        if len(parts) != 3:
            raise InputError(
                f"--set {text!r}: expected <axis>.<section>.<key>=VALUE "
                f"(sections: {', '.join(_AXIS_SECTIONS)}) or cnc.<key> / dac.<key>"
            )
        parts = ["axes", *parts]
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw
    return parts, value


def _apply_override(doc: dict[str, Any], text: str) -> None:
    parts, value = parse_override(text)
    if parts[0] == "axes":
        axes = doc.get("axes")
        if not isinstance(axes, dict) or parts[1] not in axes:
            valid = ", ".join(axes) if isinstance(axes, dict) else "none"
            raise InputError(f"--set {text!r}: no axis {parts[1]!r} (valid: {valid})")
        if parts[2] not in _AXIS_SECTIONS:
            raise InputError(
                f"--set {text!r}: unknown section {parts[2]!r} "
                f"(valid: {', '.join(_AXIS_SECTIONS)})"
            )
        cls = _AXIS_SECTIONS[parts[2]]
        table = axes[parts[1]].setdefault(parts[2], {})
        where = f"axes.{parts[1]}.{parts[2]}"
    else:
        cls = _MACHINE_SECTIONS.get(parts[0])
        table = doc.setdefault(parts[0], {})
        where = parts[0]
    key = parts[-1]
    valid = _valid_keys(cls) if cls is not None else ["name", "description"]
    if key not in valid:
        raise InputError(f"--set {text!r}: unknown key {key!r} in [{where}] "
                         f"(valid: {', '.join(valid)})")
    if cls is Controller:  # a conventional value replaces its panel twin and vice versa
        twins = {**_CONVENTIONAL, **{v: k for k, v in _CONVENTIONAL.items()}}
        table.pop(twins.get(key, ""), None)
    table[key] = value


def _valid_keys(cls: type) -> list[str]:
    keys = [f.name for f in dataclasses.fields(cls)]
    if cls is Controller:
        keys += list(_CONVENTIONAL)
    return keys


def _build(cls: type, table: Any, where: str, source: str) -> Any:
    """Build one section dataclass from a TOML table, naming file and key on errors."""
    if not isinstance(table, dict):
        raise InputError(f"{source}: [{where}] must be a table, got {type(table).__name__}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(table) - set(fields))
    if unknown:
        raise InputError(f"{source}: [{where}] unknown key {unknown[0]!r} "
                         f"(valid: {', '.join(fields)})")
    kwargs = {}
    for name, f in fields.items():
        required = (f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING)
        if name not in table:
            if required:
                raise InputError(f"{source}: [{where}] missing key {name!r} "
                                 f"({f.metadata['doc']} [{f.metadata['unit']}])")
            continue
        value = table[name]
        check = f.metadata["check"]
        if not _validate_value(value, check):
            raise InputError(f"{source}: [{where}] {name}: expected {_CHECK_TEXT[check]} "
                             f"({f.metadata['unit']}), got {value!r}")
        kwargs[name] = value
    return cls(**kwargs)


def _build_controller(table: Any, where: str, source: str, *, axis_parts: dict[str, Any],
                      cnc: Cnc, dac: Dac) -> Controller:
    """Controller table: panel keys, or their conventional twins converted (units.py)."""
    if not isinstance(table, dict):
        raise InputError(f"{source}: [{where}] must be a table, got {type(table).__name__}")
    conv = {k: table[k] for k in _CONVENTIONAL if k in table}
    panel = {k: v for k, v in table.items() if k not in _CONVENTIONAL}
    for ckey, pkey in _CONVENTIONAL.items():
        if ckey in conv and pkey in panel:
            raise InputError(f"{source}: [{where}] give {pkey!r} or {ckey!r}, not both")
    checks = {"kv_per_s": "positive", "td_s": "nonnegative", "ff_percent": "nonnegative"}
    for ckey, value in conv.items():
        if not _validate_value(value, checks[ckey]):
            raise InputError(f"{source}: [{where}] {ckey}: expected "
                             f"{_CHECK_TEXT[checks[ckey]]}, got {value!r}")
    if conv:
        from feeddrive.machine import derived, units

        k1 = derived.k1_rad_per_v_s(axis_parts["motor"], axis_parts["speed_loop"], dac)
        kg = derived.kg_m_per_rad(axis_parts["transmission"])
        kc = derived.kc_v_per_bit(dac)
        if "kv_per_s" in conv:
            panel["kp"] = units.kv_per_s_to_kp(conv["kv_per_s"], kc_v_per_bit=kc,
                                               k1_rad_per_v_s=k1, kg_m_per_rad=kg)
        kp = panel.get("kp")
        if "td_s" in conv and isinstance(kp, int | float) and not isinstance(kp, bool):
            panel["kd"] = units.td_s_to_kd(conv["td_s"], kp=kp)
        elif "td_s" in conv:
            raise InputError(f"{source}: [{where}] td_s needs kp or kv_per_s")
        if "ff_percent" in conv:
            panel["kff"] = units.ff_percent_to_kff(
                conv["ff_percent"], kc_v_per_bit=kc, umax_v=dac.umax_v,
                fmax_mm_min=cnc.fmax_mm_min, k1_rad_per_v_s=k1, kg_m_per_rad=kg)
    return _build(Controller, panel, where, source)


def _machine_from_doc(doc: dict[str, Any], source: str) -> Machine:
    allowed = {"machine", "cnc", "dac", "axes"}
    unknown = sorted(set(doc) - allowed)
    if unknown:
        raise InputError(f"{source}: unknown table [{unknown[0]}] "
                         f"(valid: {', '.join(sorted(allowed))})")
    meta = doc.get("machine", {})
    if not isinstance(meta, dict):
        raise InputError(f"{source}: [machine] must be a table")
    bad = sorted(set(meta) - {"name", "description"})
    if bad:
        raise InputError(f"{source}: [machine] unknown key {bad[0]!r} (valid: name, description)")
    for key in ("cnc", "dac", "axes"):
        if key not in doc:
            raise InputError(f"{source}: missing table [{key}]")
    cnc_doc = dict(doc["cnc"]) if isinstance(doc["cnc"], dict) else doc["cnc"]
    program_setup = program_setup_from(cnc_doc, source) if isinstance(cnc_doc, dict) else {}
    cnc = _build(Cnc, cnc_doc, "cnc", source)
    dac = _build(Dac, doc["dac"], "dac", source)
    axes_doc = doc["axes"]
    if not isinstance(axes_doc, dict) or not axes_doc:
        raise InputError(f"{source}: [axes] must hold at least one axis table ([axes.x] ...)")
    axes = {}
    for ax_name, ax_doc in axes_doc.items():
        where = f"axes.{ax_name}"
        if not isinstance(ax_doc, dict):
            raise InputError(f"{source}: [{where}] must be a table")
        unknown = sorted(set(ax_doc) - set(_AXIS_SECTIONS))
        if unknown:
            raise InputError(f"{source}: [{where}] unknown section {unknown[0]!r} "
                             f"(valid: {', '.join(_AXIS_SECTIONS)})")
        parts: dict[str, Any] = {}
        for sec, cls in _AXIS_SECTIONS.items():
            if sec not in ax_doc:
                raise InputError(f"{source}: [{where}] missing section [{where}.{sec}]")
            if cls is Controller:
                continue
            parts[sec] = _build(cls, ax_doc[sec], f"{where}.{sec}", source)
        parts["controller"] = _build_controller(ax_doc["controller"], f"{where}.controller",
                                                source, axis_parts=parts, cnc=cnc, dac=dac)
        axes[ax_name.lower()] = Axis(name=ax_name.lower(), **parts)
    return Machine(name=str(meta.get("name", Path(source).stem)),
                   description=str(meta.get("description", "")),
                   source=source, cnc=cnc, dac=dac, axes=axes, **program_setup)


def load_machine(preset_or_path: str | Path, *, overrides: Iterable[str] = ()) -> Machine:
    """Load a machine preset or TOML file, apply ``--set`` overrides and validate it.

    Parameters
    ----------
    preset_or_path : str or Path
        A bundled preset name (see :func:`list_presets`) or the path of a TOML file.
    overrides : iterable of str
        ``"<axis>.<section>.<key>=<value>"``, ``"cnc.<key>=<value>"`` or
        ``"dac.<key>=<value>"``, applied in order before validation.

    Returns
    -------
    Machine

    Raises
    ------
    InputError
        Unknown preset, unreadable TOML, missing or unknown keys, values of the wrong
        sign or type (the message names the file, the table and the key).

    Examples
    --------
    >>> m = load_machine("mazak-stx48")
    >>> m.axis("x").load.mass_kg
    400.0
    """
    from metro.io import read_file_bytes

    path = _resolve(preset_or_path)
    source = path.name
    raw = read_file_bytes(path, max_bytes=MAX_TOML_BYTES, name=source, error=InputError)
    try:
        doc = tomllib.loads(raw.decode("utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{source}: not valid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise InputError(f"{source}: not UTF-8 text (byte {exc.start}); save the file as "
                         "UTF-8") from None
    if isinstance(overrides, str):
        overrides = [overrides]
    for text in overrides:
        _apply_override(doc, text)
    _check_magnitudes(doc, source)
    try:
        return _machine_from_doc(doc, source)
    except InputError as exc:
        if source in str(exc):
            raise
        raise InputError(f"{source}: {exc}") from None  # every message names the file


#: Largest integer a machine file may hold (beyond it a float conversion overflows).
MAX_TOML_INT = 10**15


def _check_magnitudes(doc: Any, source: str, where: str = "") -> None:
    """Refuse integers too large to be a machine parameter (a 400-digit ``mass_kg``)."""
    items = doc.items() if isinstance(doc, dict) else enumerate(doc) \
        if isinstance(doc, list) else ()
    for key, value in items:
        name = f"{where}.{key}" if where else str(key)
        if isinstance(value, int) and not isinstance(value, bool) and abs(value) > MAX_TOML_INT:
            raise InputError(f"{source}: {name}: {str(value)[:20]}... has {len(str(value))} "
                             f"digits; expected at most {MAX_TOML_INT:.0e}")
        if isinstance(value, dict | list):
            _check_magnitudes(value, source, name)
