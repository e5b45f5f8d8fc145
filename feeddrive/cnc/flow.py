"""Control flow of a program: where each o-word, subprogram and macro statement jumps to.

Built once over the tokenized blocks (linear in the program's length) before the program
runs, so that a jump is a table lookup:

* LinuxCNC o-words (manual, "O Codes"): ``sub``/``endsub``/``return``, ``call``,
  ``while``/``endwhile``, ``do``/``while``, ``if``/``elseif``/``else``/``endif``,
  ``repeat``/``endrepeat``, ``break``/``continue``; the label (``o100``, ``o<name>``) pairs
  the statements of one construct;
* Fanuc: ``O`` numbers (subprograms for ``M98 P..`` and ``G65 P..``), ``N`` numbers (targets
  of ``GOTO``), ``WHILE [..] DO m`` / ``END m`` (Fanuc 0i-MF manual B-64604EN, "Custom macro":
  "Repetition (WHILE statement)").

Unbalanced constructs raise :class:`~feeddrive.errors.InputError` with the line.
"""

from __future__ import annotations

from collections.abc import Sequence

from feeddrive.cnc.tokens import Block
from feeddrive.errors import InputError

__all__ = ["FlowIndex"]

_OPENERS = {"sub": "endsub", "while": "endwhile", "do": "while", "if": "endif",
            "repeat": "endrepeat"}


class FlowIndex:
    """Jump targets of a tokenized program (block indices, see the module docstring).

    Attributes
    ----------
    end : dict
        Index of an opener (``sub``, ``while``, ``do``, ``if``, ``repeat``, Fanuc ``WHILE``)
        -> index of its closer; and of every ``elseif``/``else`` -> its ``endif``.
    start : dict
        Index of a closer (``endwhile``, the ``while`` closing a ``do``, ``endrepeat``,
        Fanuc ``END``) -> index of its opener; of ``break``/``continue`` -> the loop's opener.
    next_branch : dict
        Index of ``if``/``elseif`` -> index of the next ``elseif``/``else``/``endif``.
    subs : dict
        LinuxCNC sub label -> index of its ``sub`` line.
    programs : dict
        Fanuc O number -> index of its line.
    n_numbers : dict
        N number -> index of its first line (Fanuc GOTO).
    """

    def __init__(self, blocks: Sequence[Block], *, source: str) -> None:
        self.source = source
        self.end: dict[int, int] = {}
        self.start: dict[int, int] = {}
        self.next_branch: dict[int, int] = {}
        self.subs: dict[str, int] = {}
        self.programs: dict[int, int] = {}
        self.n_numbers: dict[int, int] = {}
        stack: list[tuple[str, str, int]] = []  # (label, keyword, index)
        fanuc: list[tuple[int, int]] = []  # (DO number, index)
        branches: dict[int, list[int]] = {}  # if index -> its elseif/else indices
        for i, b in enumerate(blocks):
            if b.program_number is not None and b.program_number not in self.programs:
                self.programs[b.program_number] = i
            if b.plain is not None:
                if b.plain[0] is not None:  # its N
                    self.n_numbers.setdefault(int(b.plain[0]), i)
            elif b.words and b.words[0].letter == "N":
                n = int(b.words[0].constant or 0)
                self.n_numbers.setdefault(n, i)
            if b.fanuc is not None:
                self._fanuc(b, i, fanuc)
            o = b.oword
            if o is None:
                continue
            kw = o.keyword
            if kw == "while" and stack and stack[-1][0] == o.label and stack[-1][1] == "do":
                _, _, j = stack.pop()
                self.end[j], self.start[i] = i, j
            elif kw in _OPENERS:
                if kw == "sub":
                    if o.label in self.subs:
                        raise self._err(b, f"o{o.label} sub defined twice")
                    self.subs[o.label] = i
                stack.append((o.label, kw, i))
            elif kw in ("elseif", "else"):
                j = self._open(stack, o.label, ("if",), b)
                branches.setdefault(j, []).append(i)
            elif kw in ("endsub", "endwhile", "endif", "endrepeat"):
                want = {"endsub": "sub", "endwhile": "while", "endif": "if",
                        "endrepeat": "repeat"}[kw]
                j = self._open(stack, o.label, (want,), b)
                stack.pop()
                self.end[j], self.start[i] = i, j
                if kw == "endif":
                    chain = [j, *branches.pop(j, []), i]
                    for a, c in zip(chain, chain[1:], strict=False):
                        self.next_branch[a] = c
                        self.end[a] = i
            elif kw in ("break", "continue"):
                j = self._loop(stack, o.label, b)
                self.start[i] = j
            elif kw == "return":
                self._open(stack, o.label, ("sub",), b, search=True)
        if stack:
            label, kw, j = stack[-1]
            raise self._err(blocks[j], f"o{label} {kw} is never closed "
                            f"(no o{label} {_OPENERS[kw]})")
        if fanuc:
            raise self._err(blocks[fanuc[-1][1]], f"WHILE .. DO{fanuc[-1][0]} has no "
                            f"END{fanuc[-1][0]}")

    def _err(self, b: Block, msg: str) -> InputError:
        return InputError(f"{self.source} line {b.line}: {msg}")

    def _open(self, stack: list[tuple[str, str, int]], label: str, kinds: tuple[str, ...],
              b: Block, *, search: bool = False) -> int:
        for lab, kw, j in reversed(stack):
            if lab == label and kw in kinds:
                return j
            if not search:
                break
        kw = b.oword.keyword if b.oword else "?"
        raise self._err(b, f"o{label} {kw} without a matching o{label} {' / '.join(kinds)}")

    def _loop(self, stack: list[tuple[str, str, int]], label: str, b: Block) -> int:
        for lab, kw, j in reversed(stack):
            if lab == label and kw in ("while", "do", "repeat"):
                return j
        kw = b.oword.keyword if b.oword else "?"
        raise self._err(b, f"o{label} {kw} outside an o{label} while/do/repeat loop")

    def _fanuc(self, b: Block, i: int, stack: list[tuple[int, int]]) -> None:
        st = b.fanuc
        assert st is not None
        if st.kind not in ("while", "end", "do"):
            return
        if st.target is None or getattr(st.target, "value", None) is None:
            raise self._err(b, "DO/END need a plain number (DO1 .. END1)")
        m = int(st.target.value)  # type: ignore[attr-defined]
        if st.kind in ("while", "do"):
            stack.append((m, i))
        else:
            if not stack or stack[-1][0] != m:
                raise self._err(b, f"END{m} without a matching WHILE .. DO{m}")
            _, j = stack.pop()
            self.end[j], self.start[i] = i, j
