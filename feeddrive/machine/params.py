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
import math
import tomllib
import types
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from feeddrive.errors import InputError

__all__ = [
    "Motor", "SpeedLoop", "Transmission", "Encoder", "Dac", "AxisLoad", "Cnc", "Controller",
    "Axis", "Machine", "load_machine", "list_presets", "parse_override",
]

# checks: "positive" (> 0), "nonnegative" (>= 0), "fraction" (0 < x <= 1), "any" (finite),
# "bits" (integer 2..32), "quadrature" (1, 2 or 4), "count" (integer >= 1)
_CHECK_TEXT = {
    "positive": "a positive number",
    "nonnegative": "a number >= 0",
    "fraction": "a number in (0, 1]",
    "any": "a finite number",
    "bits": "an integer from 2 to 32",
    "quadrature": "1, 2 or 4",
    "count": "an integer >= 1",
}


def _f(check: str, unit: str, doc: str, **kw: Any) -> Any:
    """A dataclass field with its validation rule, unit and meaning as metadata."""
    return field(metadata={"check": check, "unit": unit, "doc": doc}, **kw)


def _validate_value(value: Any, check: str) -> bool:
    if check in {"bits", "quadrature", "count"}:
        if isinstance(value, bool) or not isinstance(value, int):
            return False
        if check == "bits":
            return 2 <= value <= 32
        if check == "quadrature":
            return value in (1, 2, 4)
        return value >= 1
    if isinstance(value, bool) or not isinstance(value, int | float):
        return False
    if not math.isfinite(value):
        return False
    return {
        "positive": value > 0,
        "nonnegative": value >= 0,
        "fraction": 0 < value <= 1,
        "any": True,
    }[check]


class _Checked:
    """Mixin: validate every field against its metadata rule in ``__post_init__``."""

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            check = f.metadata.get("check")
            if check is None:
                continue
            value = getattr(self, f.name)
            if value is None and f.default is None:
                continue
            if not _validate_value(value, check):
                raise InputError(
                    f"{type(self).__name__}.{f.name}: expected {_CHECK_TEXT[check]} "
                    f"({f.metadata['unit']}), got {value!r}"
                )
            if check in {"positive", "nonnegative", "fraction", "any"}:
                object.__setattr__(self, f.name, float(value))

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict of the fields (the same keys as the TOML table)."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}  # type: ignore


@dataclass(frozen=True, kw_only=True)
class Motor(_Checked):
    """DC (or DC-equivalent AC) servo motor data (thesis 3.1-3.8, 4.1)."""

    rated_torque_nm: float = _f("positive", "N m", "rated (continuous) torque M")
    max_torque_nm: float = _f("positive", "N m", "peak torque Mmax")
    rated_current_a: float = _f("positive", "A", "rated current I (rms)")
    max_current_a: float = _f("positive", "A", "maximum admissible current Imax")
    max_speed_rpm: float = _f("positive", "rpm", "maximum speed nmax")
    b_nms_per_rad: float = _f("nonnegative", "N m s/rad", "viscous friction B")
    j_kgm2: float = _f("positive", "kg m^2", "rotor inertia J")
    r_ohm: float = _f("positive", "ohm", "armature resistance R")
    l_h: float = _f("nonnegative", "H", "armature inductance L (0: neglected, 3.8)", default=0.0)
    kt_nm_per_a: float = _f("positive", "N m/A", "torque constant Kt")
    kemf_v_s_per_rad: float = _f("positive", "V s/rad", "back-emf constant (the thesis's Kv)")


@dataclass(frozen=True, kw_only=True)
class SpeedLoop(_Checked):
    """Analog speed loop: power amplifier Ka and tachogenerator Kth (3.11-3.16)."""

    kth_v_s_per_rad: float = _f("positive", "V s/rad", "tachogenerator constant Kth")
    ka: float | None = _f("positive", "1", "amplifier gain Ka (None: Ub/Umax as 4.1-4.3)",
                          default=None)


@dataclass(frozen=True, kw_only=True)
class Transmission(_Checked):
    """Reducer (optional) and ball screw (3.18, 3.27-3.36)."""

    ratio: float = _f("positive", "1", "reducer ratio i = w_motor/w_screw (3.28), 1: direct")
    pitch_mm: float = _f("positive", "mm", "ball-screw pitch p")
    screw_diameter_mm: float = _f("positive", "mm", "ball-screw outer diameter d")
    screw_length_mm: float = _f("positive", "mm", "ball-screw length incl. bearings L")
    density_kg_m3: float = _f("positive", "kg/m^3", "screw density rho", default=7800.0)
    screw_efficiency: float = _f("fraction", "1", "ball-screw efficiency eta_sb")
    gear_efficiency: float = _f("fraction", "1", "gear efficiency eta_ang (1: no gears)",
                                default=1.0)
    coupling_j_kgm2: float = _f("nonnegative", "kg m^2", "coupling inertia (motor side)",
                                default=0.0)
    pinion_j_kgm2: float = _f("nonnegative", "kg m^2", "pinion inertia Jz1", default=0.0)
    wheel_j_kgm2: float = _f("nonnegative", "kg m^2", "wheel inertia Jz2", default=0.0)


@dataclass(frozen=True, kw_only=True)
class Encoder(_Checked):
    """Incremental rotary encoder on the motor shaft (3.17)."""

    pulses_per_rev: int = _f("count", "1/rev", "pulses per motor revolution N_imp")
    quadrature: int = _f("quadrature", "1", "edge multiplication (1, 2, 4)", default=1)


@dataclass(frozen=True, kw_only=True)
class Dac(_Checked):
    """Digital-to-analog converter of the speed command (3.19)."""

    umax_v: float = _f("positive", "V", "full-scale output Umax")
    bits: int = _f("bits", "1", "resolution n (signed: Kc = Umax / 2^(n-1))")


@dataclass(frozen=True, kw_only=True)
class AxisLoad(_Checked):
    """Moving mass, guides and the two duty points of an axis (3.24-3.33, 4.3)."""

    mass_kg: float = _f("positive", "kg", "moving mass m_s")
    friction_coefficient: float = _f("nonnegative", "1", "guide friction mu")
    preload_nm: float = _f("nonnegative", "N m", "nut preload moment Mpr")
    rapid_feed_mm_min: float = _f("positive", "mm/min", "rapid traverse speed v_R")
    rapid_accel_m_s2: float = _f("positive", "m/s^2", "rapid acceleration a_AR")
    rapid_force_n: float = _f("nonnegative", "N", "technological force in rapid F_rt",
                              default=0.0)
    cutting_feed_mm_min: float = _f("positive", "mm/min", "maximum cutting feed v_T")
    cutting_accel_m_s2: float = _f("positive", "m/s^2", "cutting acceleration a_AT")
    cutting_force_n: float = _f("nonnegative", "N", "technological force in cutting F_rt",
                                default=0.0)
    travel_mm: float = _f("positive", "mm", "stroke of the axis, from 0 (table 5.1)")


@dataclass(frozen=True, kw_only=True)
class Cnc(_Checked):
    """The CNC's position loop: sampling period and the feed that maps to Umax (3.21)."""

    ts_s: float = _f("positive", "s", "position-loop period Ts")
    fmax_mm_min: float = _f("positive", "mm/min", "rapid feed Fmax (Umax <-> Fmax, 3.21)")


@dataclass(frozen=True, kw_only=True)
class Controller(_Checked):
    """Position-controller settings in the thesis's panel units (eq. 3.23).

    ``kp`` is in bit per **mm** of following error (see :mod:`feeddrive.machine.units`);
    ``kd`` and ``kff`` as defined by 3.23. Convert with :mod:`feeddrive.machine.units`.
    """

    kp: float = _f("positive", "bit/mm", "proportional constant Kp")
    kd: float = _f("nonnegative", "Kd*Kc V per 1 mm/10 ms", "derivative constant Kd (3.23)",
                  default=0.0)
    kff: float = _f("nonnegative", "bit/V", "feed-forward constant Kff (3.23)", default=0.0)


# conventional alternatives accepted in a [controller] table: key -> panel key it replaces
_CONVENTIONAL = {"kv_per_s": "kp", "td_s": "kd", "ff_percent": "kff"}


@dataclass(frozen=True, kw_only=True)
class Axis:
    """One feed axis: motor, speed loop, transmission, encoder, load and controller."""

    name: str
    motor: Motor
    speed_loop: SpeedLoop
    transmission: Transmission
    encoder: Encoder
    load: AxisLoad
    controller: Controller

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict, one sub-dict per section."""
        return {"name": self.name, **{s: getattr(self, s).to_dict() for s in _AXIS_SECTIONS}}


_AXIS_SECTIONS: dict[str, type] = {
    "motor": Motor, "speed_loop": SpeedLoop, "transmission": Transmission,
    "encoder": Encoder, "load": AxisLoad, "controller": Controller,
}
_MACHINE_SECTIONS: dict[str, type] = {"cnc": Cnc, "dac": Dac}


@dataclass(frozen=True, kw_only=True)
class Machine:
    """A machine preset: CNC, DAC and the axes (a read-only mapping name -> Axis)."""

    name: str
    description: str = ""
    source: str = ""
    cnc: Cnc
    dac: Dac
    axes: Mapping[str, Axis]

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


def _resolve(preset_or_path: str | Path) -> Path:
    text = str(preset_or_path)
    path = Path(text)
    if text.endswith(".toml") or path.parent != Path(".") or path.exists():
        if not path.is_file():
            raise InputError(f"{text}: no such machine file")
        return path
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
    cnc = _build(Cnc, doc["cnc"], "cnc", source)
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
                   source=source, cnc=cnc, dac=dac, axes=axes)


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
    path = _resolve(preset_or_path)
    source = path.name
    try:
        doc = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{source}: not valid TOML: {exc}") from None
    except UnicodeDecodeError:
        raise InputError(f"{source}: not a UTF-8 text file") from None
    if isinstance(overrides, str):
        overrides = [overrides]
    for text in overrides:
        _apply_override(doc, text)
    return _machine_from_doc(doc, source)
