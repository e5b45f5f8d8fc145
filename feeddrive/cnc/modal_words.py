"""Words of a block that set state: M codes, dwell, cutter compensation, path control,
coordinate offsets and Fanuc's G65 (methods of :class:`feeddrive.cnc.modal.Modal`).

Sources: LinuxCNC G-code and M-code manuals (G4, G10 L1/L2/L20, G28.1, G40-G42.1, G52 is
Fanuc's, G61/G64, G92-G92.3, M3-M9, M48-M53, M62-M68, M98/M99, M100-M199); Fanuc 0i-MF
B-64604EN (G04 P in ms, X/U in s; G52 local coordinate system; M98 P with repeat digits;
G65 argument specification I); Marlin "G4" (P ms, S s).
"""

from __future__ import annotations

from feeddrive.cnc.limits import MAX_DWELL_S
from feeddrive.cnc.tokens import Block

__all__ = ["Words"]

#: M codes whose P/Q/E/L words belong to them (LinuxCNC M-code manual)
_M_ARGS = {"M48", "M49", "M50", "M51", "M52", "M53", "M62", "M63", "M64", "M65", "M66",
           "M67", "M68", "M61", "M19", "M70", "M71", "M72", "M73"}


class Words:
    """State-setting words (mixed into :class:`~feeddrive.cnc.modal.Modal`)."""

    def _mcodes(self, b: Block, ms: dict, mlist: list, values: dict, spindle: int) -> tuple | None:
        jump = None
        rule = self.beam
        for code, w in mlist:
            if rule.kind == "mcode" and code in (rule.on, rule.off):
                self.mcode_on = code == rule.on
                self.ignore(code, b)
                values.pop("P", None)
                continue
            if code in ("M3", "M4", "M5"):
                targets = range(0, 9) if spindle < 0 else (spindle,)
                for k in targets:
                    self.spindle[k] = code
                continue
            if code in ("M0", "M1", "M2", "M30", "M60"):
                continue
            if code == "M98":
                if "P" not in values:
                    raise self.err(b, w.pos, "M98 without P (the subprogram's O number)")
                p, _ = values.pop("P")
                number = int(round(p))
                repeats = 1
                if "L" in values:
                    repeats = int(round(values.pop("L")[0]))
                elif "Q" not in values and number > 9999 and self.dialect.name == "fanuc":
                    repeats, number = divmod(number, 10000)  # M98 P00051234: 5 x O1234
                    repeats = repeats or 1
                jump = ("M98", number, repeats, {})
                continue
            if code == "M99":
                values.pop("P", None)
                jump = ("M99",)
                continue
            if code in ("M62", "M63", "M64", "M65"):
                if "P" in values:
                    n = int(round(values.pop("P")[0]))
                    self.outputs[n] = code in ("M62", "M64")
            elif code in ("M67", "M68"):
                if "E" in values:
                    n = int(round(values.pop("E")[0]))
                    self.analog[n] = values.pop("Q")[0] if "Q" in values else 0.0
            if code in _M_ARGS or code not in ("M6", "M7", "M8", "M9"):
                for k in ("P", "Q", "E", "L", "R"):
                    values.pop(k, None)
            self.ignore(code, b)
        return jump

    def _dwell(self, b: Block, values: dict, gs: dict) -> None:
        given = [k for k in ("P", "X", "U", "S") if k in values]
        if not given:
            raise self.err(b, gs["non-modal"][1].pos, "G4 without its dwell time (P)")
        if len(given) > 1:
            raise self.err(b, values[given[1]][1].pos, f"G4 with both {given[0]} and "
                           f"{given[1]}; give one")
        k = given[0]
        v, w = values.pop(k)
        if k in ("X", "U") and self.dialect.name != "fanuc":
            raise self.err(b, w.pos, f"G4 {k}: a dwell in {k} is Fanuc's; use P (or "
                           "--dialect fanuc)")
        if v < 0:
            raise self.err(b, w.pos, f"G4 {k}{v:g}: dwell must be >= 0")
        seconds = v / 1000.0 if (k == "P" and self.dwell_p_units == "ms") else v
        if seconds > MAX_DWELL_S:
            raise self.err(b, w.pos, f"G4 {k}{v:g}: a dwell of {seconds:.6g} s is longer "
                           "than a day; check the number and its unit (--dwell-p-units)")
        if k == "P" and self.dwell_p_note:
            self.mo.warn("dwell-p-units", f"G4 P read in {self.dwell_p_units}: the "
                         f"{self.dialect.name} dialect ({self.dwell_p_note}); give --dialect "
                         "or --dwell-p-units if the control reads it otherwise", b.line)
        self.mo.dwell(self, seconds, b.line)

    def _comp(self, b: Block, gw: tuple, values: dict) -> None:
        code, w = gw
        if code == "G40":
            self.mo.comp_off(b.line)
            return
        if self.plane != "G17":
            raise self.err(b, w.pos, f"{code}: cutter compensation only in the XY plane (G17)")
        if self.mo.comp_side is not None:
            raise self.err(b, w.pos, f"{code}: cutter compensation is already on; give G40 "
                           "before changing it (LinuxCNC refuses it too)")
        side = "left" if code.startswith("G41") else "right"
        if code in ("G41.1", "G42.1"):
            if "D" not in values:
                raise self.err(b, w.pos, f"{code} needs D (the kerf width, program units)")
            width = self.mm(values.pop("D")[0])
        else:
            d = int(round(values.pop("D")[0])) if "D" in values else self.tool
            width = self._kerf(b, w, code, d)
        if width < 0:
            raise self.err(b, w.pos, f"{code}: negative kerf width {width:g} mm")
        self.mo.comp_on(side, width / 2.0, b.line)

    def _kerf(self, b: Block, w, code: str, d: int) -> float:  # noqa: ANN001
        if self.kerf_mm is not None:
            return self.kerf_mm
        if d == 0:
            return 0.0
        if d in self.kerf_table:
            return self.kerf_table[d]
        raise self.err(b, w.pos, f"{code}: no kerf width for D{d}/T{d}; give --kerf-mm, a "
                       "[cnc.kerf] table in the preset, or G10 L1 P.. R.. in the program")

    def _path_control(self, b: Block, code: str, values: dict) -> None:
        if code == "G64":
            self.exact_stop = False
            self.tolerance_mm = None
            if "P" in values:
                p, w = values.pop("P")
                if p < 0:
                    raise self.err(b, w.pos, f"G64 P{p:g}: tolerance must be >= 0")
                self._need_units(b)
                self.tolerance_mm = self.mm(p) if p > 0 else None
            if "Q" in values:
                values.pop("Q")
                self.ignore("G64 Q", b)
        else:
            self.exact_stop = True
            self.tolerance_mm = None

    def _coords(self, b: Block, code: str, values: dict) -> None:
        axes = {k: values.pop(k) for k in ("X", "Y", "Z") if k in values}
        mm = {k: self.mm(v) for k, (v, _) in axes.items()}
        idx = {"X": 0, "Y": 1, "Z": 2}
        pos = self.mo.position
        if code == "G10":
            if "L" not in values:
                raise self.err(b, None, "G10 without L (L1 tool, L2/L20 coordinate system)")
            lv, lw = values.pop("L")
            level = int(round(lv))
            p = int(round(values.pop("P")[0])) if "P" in values else None
            if level in (1, 10, 11):
                if "R" in values and p is not None:
                    r = self.mm(values.pop("R")[0])
                    self.kerf_table[p] = 2.0 * r
                for k in ("Q", "I", "J", "D"):
                    values.pop(k, None)
                return
            if level not in (2, 20):
                raise self.err(b, lw.pos, f"G10 L{level} is not supported (L1, L2, L10, "
                               "L11, L20 are)")
            if "R" in values:
                raise self.err(b, values["R"][1].pos, "G10 R: rotated coordinate systems "
                               "are not supported")
            n = self.cs if not p else p
            if not 1 <= n <= 9:
                raise self.err(b, lw.pos, f"G10 L{level} P{p}: coordinate system 1..9")
            origin = list(self.origins[n])
            g92 = self.g92 if self.g92_on else (0.0, 0.0, 0.0)
            for k, v in mm.items():
                i = idx[k]
                origin[i] = v if level == 2 else pos[i] - g92[i] - self.g52[i] - v
            self.origins[n] = tuple(origin)
        elif code == "G92":
            if not axes:
                raise self.err(b, None, "G92 without axis words")
            off = list(self.g92 if self.g92_on else (0.0, 0.0, 0.0))
            o = self.origins[self.cs]
            for k, v in mm.items():
                i = idx[k]
                off[i] = pos[i] - o[i] - self.g52[i] - v
            self.g92, self.g92_on = tuple(off), True
        elif code == "G92.1":
            self.g92, self.g92_on = (0.0, 0.0, 0.0), False
        elif code == "G92.2":
            self.g92_on = False
        elif code == "G92.3":
            p = self.params.numbered
            self.g92 = tuple(p.get(5211 + k, 0.0) for k in range(3))
            self.g92_on = True
        elif code == "G52":
            if self.dialect.name != "fanuc":
                raise self.err(b, None, "G52 (local coordinate system) is Fanuc's; use "
                               "--dialect fanuc, or G92 for LinuxCNC")
            shift = list(self.g52)
            for k, v in mm.items():
                shift[idx[k]] = v
            self.g52 = tuple(shift)
        elif code in ("G28.1", "G30.1"):
            self.stored[code[:3]] = tuple(pos)
        self._sync_params()

    def _g65(self, b: Block, values: dict) -> tuple:
        if self.dialect.name != "fanuc":
            raise self.err(b, None, "G65 macro call is Fanuc's; use --dialect fanuc")
        if "P" not in values:
            raise self.err(b, None, "G65 without P (the macro's O number)")
        number = int(round(values.pop("P")[0]))
        repeats = int(round(values.pop("L")[0])) if "L" in values else 1
        args = {k: v for k, (v, _) in values.items()}
        values.clear()
        return ("G65", number, repeats, args)
