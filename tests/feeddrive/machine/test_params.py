"""Loading, validating and overriding machine presets (feeddrive.machine.params)."""

from __future__ import annotations

import dataclasses
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.errors import InputError
from feeddrive.machine import derived, units
from feeddrive.machine.params import Machine, list_presets, load_machine, parse_override
from feeddrive.machine.sections import Controller
from metro.resources import data_path

MAZAK = data_path("machines/mazak-stx48.toml").read_text(encoding="utf-8")


def write(tmp_path, text, name="m.toml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_presets_listed_and_load():
    names = list_presets()
    assert {"mazak-stx48", "fibre-gantry-ac"} <= set(names)
    for name in names:
        m = load_machine(name)
        assert isinstance(m, Machine) and m.axis_names


def test_mazak_values_and_types():
    m = load_machine("mazak-stx48")
    x = m.axis("X")
    assert m.axis_names == ("x", "y")
    assert x.motor.kt_nm_per_a == 0.6 and isinstance(x.motor.kt_nm_per_a, float)
    assert x.encoder.pulses_per_rev == 2500 and isinstance(x.encoder.pulses_per_rev, int)
    assert x.speed_loop.ka is None
    assert m.cnc.ts_s == 0.001 and m.dac.bits == 16
    assert x.controller == Controller(kp=2730.7, kd=0.0, kff=0.0)


def test_dataclasses_frozen_and_kw_only():
    x = load_machine("mazak-stx48").axis("x")
    with pytest.raises(dataclasses.FrozenInstanceError):
        x.motor.r_ohm = 1.0  # type: ignore[misc]
    with pytest.raises(TypeError):
        Controller(3000.0)  # type: ignore[misc]


def test_direct_construction_validates():
    with pytest.raises(InputError, match=r"Controller.kp: expected a positive number"):
        Controller(kp=-1.0)


def test_to_dict_round_trip_keys():
    m = load_machine("mazak-stx48")
    d = m.to_dict()
    assert d["axes"]["x"]["load"]["mass_kg"] == 400.0
    assert set(d["axes"]["x"]) == {"name", "motor", "speed_loop", "transmission", "encoder",
                                   "load", "controller"}


def test_override_axis_cnc_dac():
    m = load_machine("mazak-stx48", overrides=["x.controller.kp=3000", "cnc.ts_s=2e-3",
                                               "dac.bits=12", "axes.y.load.mass_kg=500"])
    assert m.axis("x").controller.kp == 3000.0
    assert m.axis("y").controller.kp == 2730.7
    assert m.cnc.ts_s == 0.002 and m.dac.bits == 12
    assert m.axis("y").load.mass_kg == 500.0


def test_override_conventional_replaces_panel():
    m = load_machine("mazak-stx48", overrides=["x.controller.kv_per_s=50"])
    c = derived.axis_constants(m, "x")
    assert c.kv_per_s == pytest.approx(50.0, rel=1e-12)
    # and back: a panel value replaces a conventional one of the fibre preset
    f = load_machine("fibre-gantry-ac", overrides=["x.controller.kp=1000"])
    assert f.axis("x").controller.kp == 1000.0


def test_conventional_keys_in_preset():
    f = load_machine("fibre-gantry-ac")
    c = derived.axis_constants(f, "x")
    assert c.kv_per_s == pytest.approx(60.0, rel=1e-12)


def test_conventional_td_and_ff(tmp_path):
    text = MAZAK.replace("kp = 2730.7                  # bit/mm", "kv_per_s = 40.0 #", 1)
    text = text.replace("kd = 0.0\nkff = 0.0", "td_s = 0.002\nff_percent = 50.0", 1)
    m = load_machine(write(tmp_path, text))
    c = derived.axis_constants(m, "x")
    assert c.kv_per_s == pytest.approx(40.0, rel=1e-12)
    assert c.td_s == pytest.approx(0.002, rel=1e-12)
    assert c.ff_percent == pytest.approx(50.0, rel=1e-12)
    # panel Kd = Kp * Td / 10 ms (units.py)
    assert m.axis("x").controller.kd == pytest.approx(m.axis("x").controller.kp * 0.2, rel=1e-12)


def test_with_controller_copy():
    m = load_machine("mazak-stx48")
    m2 = m.with_controller("x", kp=20480.0, kd=10.0)
    assert m2.axis("x").controller.kd == 10.0 and m.axis("x").controller.kd == 0.0


# ----------------------------------------------------------------------------- errors
@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("r_ohm = 0.18                 # R\n", "",
         r"m\.toml: \[axes\.x\.motor\] missing key 'r_ohm' \(armature resistance R \[ohm\]\)"),
        ("r_ohm = 0.18                 # R\n", "r_ohm = 0.18\nr_ohms = 1\n",
         r"m\.toml: \[axes\.x\.motor\] unknown key 'r_ohms' \(valid: rated_torque_nm, "),
        ("mass_kg = 400.0", "mass_kg = 0.0",
         r"m\.toml: \[axes\.x\.load\] mass_kg: expected a positive number \(kg\), got 0\.0"),
        ("preload_nm = 0.5             # Mpr", "preload_nm = -0.5  #",
         r"\[axes\.x\.load\] preload_nm: expected a number >= 0 \(N m\), got -0\.5"),
        ("screw_efficiency = 0.9       # eta_sb", "screw_efficiency = 1.2",
         r"\[axes\.x\.transmission\] screw_efficiency: expected a number in \(0, 1\]"),
        ("quadrature = 1\n", "quadrature = 3\n",
         r"\[axes\.x\.encoder\] quadrature: expected 1, 2 or 4"),
        ("bits = 16 ", "bits = 16.5 ", r"\[dac\] bits: expected an integer from 2 to 32"),
        ("ts_s = 0.001", 'ts_s = "fast"', r"\[cnc\] ts_s: expected a positive number \(s\), "
         r"got 'fast'"),
        ("kd = 0.0\nkff = 0.0\n\n# ---", "kd = 0.0\ntd_s = 0.001\nkff = 0.0\n\n# ---",
         r"\[axes\.x\.controller\] give 'kd' or 'td_s', not both"),
        ("[axes.x.encoder]", "[axes.x.encoders]",
         r"\[axes\.x\] unknown section 'encoders' \(valid: motor, speed_loop, "),
        ("[cnc]", "[cnc_]", r"m\.toml: unknown table \[cnc_\]"),
    ],
)
def test_validation_errors_name_file_and_key(tmp_path, old, new, message):
    assert old in MAZAK
    path = write(tmp_path, MAZAK.replace(old, new, 1))
    with pytest.raises(InputError, match=message):
        load_machine(path)


def test_missing_section(tmp_path):
    start = MAZAK.index("[axes.y.encoder]")
    end = MAZAK.index("[axes.y.load]")
    path = write(tmp_path, MAZAK[:start] + MAZAK[end:])
    with pytest.raises(InputError, match=r"\[axes\.y\] missing section \[axes\.y\.encoder\]"):
        load_machine(path)


def test_bad_toml_and_missing_file(tmp_path):
    with pytest.raises(InputError, match=r"bad\.toml: not valid TOML"):
        load_machine(write(tmp_path, "[cnc\n", "bad.toml"))
    with pytest.raises(InputError, match=r"nothere\.toml: no such machine file"):
        load_machine(tmp_path / "nothere.toml")


def test_unknown_preset_lists_valid():
    with pytest.raises(InputError, match=r"unknown machine preset 'mazak' \(valid: .*mazak-stx48"):
        load_machine("mazak")


def test_unknown_axis():
    with pytest.raises(InputError, match=r"no axis 'z' \(valid: x, y\)"):
        load_machine("mazak-stx48").axis("z")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("x.controller.kp", r"expected KEY=VALUE"),
        ("x.kp=3", r"expected <axis>\.<section>\.<key>=VALUE"),
        ("z.controller.kp=3", r"no axis 'z' \(valid: x, y\)"),
        ("x.control.kp=3", r"unknown section 'control' \(valid: motor, "),
        ("x.controller.gain=3", r"unknown key 'gain' in \[axes\.x\.controller\] \(valid: kp, kd, "
         r"kff, kv_per_s, td_s, ff_percent\)"),
        ("cnc.ts=3", r"unknown key 'ts' in \[cnc\]"),
        ("x.controller.kp=-3", r"\[axes\.x\.controller\] kp: expected a positive number"),
        ("x..kp=3", r"empty name"),
    ],
)
def test_override_errors(text, message):
    with pytest.raises(InputError, match=message):
        load_machine("mazak-stx48", overrides=[text])


@settings(max_examples=50, deadline=None)
@given(st.floats(min_value=1e-9, max_value=1e9, allow_nan=False, allow_infinity=False))
def test_parse_override_numbers_round_trip(value):
    parts, parsed = parse_override(f"x.controller.kp={value!r}")
    assert parts == ["axes", "x", "controller", "kp"]
    assert parsed == value


@settings(max_examples=30, deadline=None)
@given(st.integers(min_value=1, max_value=10**6),
       st.sampled_from(["", " "]), st.sampled_from(["x", "X", "axes.x"]))
def test_parse_override_forms(value, space, axis):
    parts, parsed = parse_override(f"{axis}.load.mass_kg{space}={space}{value}")
    assert parts == ["axes", "x", "load", "mass_kg"] and parsed == value


def test_override_string_value_rejected_by_validation():
    with pytest.raises(InputError, match=re.escape("got 'abc'")):
        load_machine("mazak-stx48", overrides=["x.motor.r_ohm=abc"])


def test_conventional_round_trip_through_loader():
    m = load_machine("mazak-stx48", overrides=["x.controller.kv_per_s=43.666278716306"])
    assert m.axis("x").controller.kp == pytest.approx(2730.7, rel=1e-9)
    g = derived.loop_gains(m, "x")
    assert g.kp_v_per_m == pytest.approx(2730.7 * units.MM_PER_M * 10 / 2**15, rel=1e-9)


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int | float):
        return repr(v)
    return '"' + str(v).replace("\\", "\\\\").replace('"', '\\"') + '"'


def _to_toml(m: Machine) -> str:
    """A minimal TOML writer for a Machine (independent of the loader)."""
    lines = ["[machine]", f"name = {_toml_value(m.name)}"]
    for sec in ("cnc", "dac"):
        lines.append(f"[{sec}]")
        lines += [f"{k} = {_toml_value(v)}" for k, v in getattr(m, sec).to_dict().items()]
    for name, ax in m.axes.items():
        for sec, values in ax.to_dict().items():
            if sec == "name":
                continue
            lines.append(f"[axes.{name}.{sec}]")
            lines += [f"{k} = {_toml_value(v)}" for k, v in values.items() if v is not None]
    return "\n".join(lines) + "\n"


@settings(max_examples=25, deadline=None)
@given(mass=st.floats(1e-3, 1e5, allow_nan=False), pitch=st.floats(0.1, 100.0),
       bits=st.integers(2, 32), quad=st.sampled_from([1, 2, 4]),
       fmt=st.sampled_from(["{!r}", "{:.17e}", "{:.17g}"]))
def test_toml_round_trip(tmp_path_factory, mass, pitch, bits, quad, fmt):
    base = load_machine("mazak-stx48")
    ax = base.axis("x")
    ax = dataclasses.replace(
        ax, load=dataclasses.replace(ax.load, mass_kg=mass),
        transmission=dataclasses.replace(ax.transmission, pitch_mm=pitch),
        encoder=dataclasses.replace(ax.encoder, quadrature=quad))
    m = dataclasses.replace(base, dac=dataclasses.replace(base.dac, bits=bits),
                            axes={"x": ax, "y": base.axis("y")})
    text = _to_toml(m).replace(f"mass_kg = {mass!r}", "mass_kg = " + fmt.format(mass), 1)
    path = tmp_path_factory.mktemp("rt") / "rt.toml"
    path.write_text(text, encoding="utf-8")
    back = load_machine(path)
    assert back.axis("x") == m.axis("x") and back.axis("y") == m.axis("y")
    assert back.dac == m.dac and back.cnc == m.cnc
