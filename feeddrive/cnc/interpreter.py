"""The program driver: runs the tokenized blocks in order, with parameters and control flow.

Blocks are tokenized once (:mod:`feeddrive.cnc.tokens`), jump targets indexed once
(:mod:`feeddrive.cnc.flow`); then a program counter walks the blocks: o-word statements and
Fanuc macro statements move it, every other block goes to the modal machine
(:mod:`feeddrive.cnc.modal`), which turns words into moves and dwells. A program ends at
``M2``/``M30``, at the closing ``%`` of a ``%``-framed file, or at its last line. A limit on
the number of executed blocks turns an endless loop into a clear error.
"""

from __future__ import annotations

from collections.abc import Sequence

from feeddrive.cnc.dialect import Dialect
from feeddrive.cnc.flow import FlowIndex
from feeddrive.cnc.modal import Modal
from feeddrive.cnc.parameters import Parameters
from feeddrive.cnc.plain import run_plain
from feeddrive.cnc.tokens import Block, FanucStatement, OWord
from feeddrive.errors import InputError

__all__ = ["run_blocks", "MAX_EXECUTED_BLOCKS"]

#: executed blocks before a program is taken to loop forever
MAX_EXECUTED_BLOCKS = 20_000_000
#: G65 argument letters -> local parameter numbers (Fanuc argument specification I)
_G65_ARGS = {"A": 1, "B": 2, "C": 3, "I": 4, "J": 5, "K": 6, "D": 7, "E": 8, "F": 9, "H": 11,
             "M": 13, "Q": 17, "R": 18, "S": 19, "T": 20, "U": 21, "V": 22, "W": 23, "X": 24,
             "Y": 25, "Z": 26}


class _Frame:
    __slots__ = ("return_pc", "kind", "repeats", "label", "sub_start")

    def __init__(self, return_pc: int, kind: str, label: str | None = None,
                 repeats: int = 1, sub_start: int = -1) -> None:
        self.return_pc = return_pc
        self.kind = kind  # "call" (o-word or G65: new locals) or "m98"
        self.label = label
        self.repeats = repeats
        self.sub_start = sub_start


def run_blocks(blocks: Sequence[Block], modal: Modal, *, dialect: Dialect, source: str,
               max_blocks: int | None = None) -> None:
    """Run ``blocks`` through ``modal`` (see the module docstring)."""
    max_blocks = max_blocks or MAX_EXECUTED_BLOCKS
    flow = FlowIndex(blocks, source=source)
    params = modal.params
    frames: list[_Frame] = []
    repeat_left: list[dict[int, int]] = [{}]
    n = len(blocks)
    percent_open = any(b.percent for b in blocks[:1]) or _first_is_percent(blocks)
    pc = 0
    executed = 0
    seen_percent = False
    lookup = params.read
    while pc < n:
        b = blocks[pc]
        executed += 1
        if executed > max_blocks:
            raise InputError(f"{source} line {b.line}: more than {max_blocks} blocks executed "
                             "- an endless loop? (check the loop's condition)")
        params.line = b.line
        if b.plain is not None and run_plain(modal, b):  # the common block: its fast path
            pc += 1
            continue
        if b.percent:
            if seen_percent and percent_open:
                modal.end(b, "%")
                return
            seen_percent = True
            pc += 1
            continue
        if b.oword is not None:
            if not dialect.owords:
                raise _dialect_err(source, b, f"o-word 'o{b.oword.label} {b.oword.keyword}'",
                                   dialect, "linuxcnc")
            pc = _oword(b.oword, b, pc, blocks, flow, frames, repeat_left, params, source)
            continue
        if b.fanuc is not None and b.fanuc.kind != "if-then":
            if not dialect.fanuc_macros:
                raise _dialect_err(source, b, "Fanuc macro statement", dialect, "fanuc")
            pc = _fanuc(b.fanuc, b, pc, flow, lookup, source)
            continue
        if b.fanuc is not None:  # IF [..] THEN #i=..
            if not dialect.fanuc_macros:
                raise _dialect_err(source, b, "Fanuc macro statement", dialect, "fanuc")
            if _evaluate(b.fanuc.condition, lookup, b, source) == 0:
                pc += 1
                continue
        if not dialect.parameters and b.plain is None and (
                b.assignments or "[" in b.code or _has_expressions(b)):
            raise _dialect_err(source, b, "parameters and expressions", dialect, "linuxcnc")
        jump = modal.block(b)
        if modal.ended:
            _after_end(blocks, pc + 1, modal)
            return
        if jump is None:
            pc += 1
            continue
        pc = _subprogram(jump, b, pc, flow, frames, params, source)
        if pc < 0:
            modal.end(b, "M99")
            return
    if frames:
        raise InputError(f"{source}: the program ended inside a subroutine called at line "
                         f"{blocks[frames[-1].return_pc - 1].line}")
    if not any(b.percent for b in blocks):
        modal.mo.warn("no-program-end", "the program ends without M2, M30 or '%': a "
                      "truncated file? (grbl and Marlin programs often end so)", None)
    modal.end(None, "end of file")


def _after_end(blocks: Sequence[Block], start: int, modal: Modal) -> None:
    for b in blocks[start:]:
        if b.percent:
            return
        if not b.empty:
            modal.mo.warn("after-end", "blocks after the program end are not run", b.line)
            return


def _first_is_percent(blocks: Sequence[Block]) -> bool:
    for b in blocks:
        if b.percent:
            return True
        if not b.empty or b.controller is not None:
            return False
    return False


def _has_expressions(b: Block) -> bool:
    return any(type(w.value) is not float for w in b.words)


def _dialect_err(source: str, b: Block, what: str, dialect: Dialect, other: str) -> InputError:
    return InputError(f"{source} line {b.line}: {what} is not part of the {dialect.name} "
                      f"dialect; if the program is written for {other}, use --dialect {other}")


def _evaluate(node, lookup, b: Block, source: str) -> float:  # noqa: ANN001
    try:
        return node.evaluate(lookup)
    except InputError:
        raise  # already names the file and line (an undefined parameter)
    except ValueError as exc:
        raise InputError(f"{source} line {b.line}: {exc}") from None


def _oword(o: OWord, b: Block, pc: int, blocks: Sequence[Block], flow: FlowIndex,
           frames: list[_Frame], repeat_left: list[dict[int, int]], params: Parameters,
           source: str) -> int:
    kw = o.keyword
    lookup = params.read

    def arg(k: int = 0) -> float:
        if len(o.args) <= k:
            raise InputError(f"{source} line {b.line}: o{o.label} {kw} needs [condition]")
        return _evaluate(o.args[k], lookup, b, source)

    if kw == "sub":
        return flow.end[pc] + 1  # a definition: skipped in the normal flow
    if kw == "call":
        start = flow.subs.get(o.label)
        if start is None:
            raise InputError(f"{source} line {b.line}: o{o.label} call: no 'o{o.label} sub' "
                             "in this file (subroutines in other files are not read)")
        values = {k + 1: _evaluate(a, lookup, b, source) for k, a in enumerate(o.args)}
        params.push(values)
        frames.append(_Frame(pc + 1, "call", o.label, sub_start=start))
        repeat_left.append({})
        return start + 1
    if kw in ("endsub", "return"):
        if not frames or frames[-1].kind != "call":
            if kw == "endsub":
                return pc + 1
            raise InputError(f"{source} line {b.line}: o{o.label} return outside a call")
        value = arg() if o.args else None
        frame = frames.pop()
        repeat_left.pop()
        params.pop()
        if value is not None:
            params.globals["_value"] = value
            params.globals["_value_returned"] = 1.0
        else:
            params.globals["_value_returned"] = 0.0
        return frame.return_pc
    if kw == "while":
        if pc in flow.start:  # closes a do
            return flow.start[pc] + 1 if arg() != 0 else pc + 1
        return pc + 1 if arg() != 0 else flow.end[pc] + 1
    if kw == "endwhile":
        return flow.start[pc]
    if kw == "do":
        return pc + 1
    if kw == "if":
        return pc + 1 if arg() != 0 else _next_branch(blocks, flow, pc, params, source)
    if kw in ("elseif", "else"):
        return flow.end[pc] + 1  # reached by falling out of the branch above: to the endif
    if kw == "endif":
        return pc + 1
    if kw == "repeat":
        left = repeat_left[-1]
        if pc not in left:
            left[pc] = int(round(arg()))
        if left[pc] <= 0:
            del left[pc]
            return flow.end[pc] + 1
        left[pc] -= 1
        return pc + 1
    if kw == "endrepeat":
        return flow.start[pc]
    if kw in ("break", "continue"):
        loop = flow.start[pc]
        if kw == "continue":
            # while: re-evaluate its condition; repeat: its next iteration (the repeat line
            # counts down); do: the closing while's test
            head = blocks[loop].oword
            return flow.end[loop] if head is not None and head.keyword == "do" else loop
        repeat_left[-1].pop(loop, None)
        return flow.end[loop] + 1
    raise InputError(f"{source} line {b.line}: o-word keyword {kw!r} is not supported")


def _next_branch(blocks: Sequence[Block], flow: FlowIndex, pc: int, params: Parameters,
                 source: str) -> int:
    """Index to continue at when the condition of the ``if`` at ``pc`` is false: the body of
    the first following ``elseif`` whose condition is true, else the body of the ``else``,
    else the line after the ``endif``. (An ``elseif``/``else`` reached by falling out of a
    branch body jumps to its ``endif`` instead.)"""
    k = flow.next_branch[pc]
    while True:
        o = blocks[k].oword
        if o is None or o.keyword != "elseif":
            return k + 1  # the else's body, or after the endif
        if not o.args:
            raise InputError(f"{source} line {blocks[k].line}: o{o.label} elseif needs "
                             "[condition]")
        params.line = blocks[k].line
        if _evaluate(o.args[0], params.read, blocks[k], source) != 0:
            return k + 1
        k = flow.next_branch[k]


def _fanuc(st: FanucStatement, b: Block, pc: int, flow: FlowIndex, lookup, source: str) -> int:  # noqa: ANN001
    if st.kind in ("goto", "if-goto"):
        if st.kind == "if-goto" and _evaluate(st.condition, lookup, b, source) == 0:
            return pc + 1
        target = int(round(_evaluate(st.target, lookup, b, source)))
        if target not in flow.n_numbers:
            raise InputError(f"{source} line {b.line}: GOTO {target}: no block N{target} in "
                             "the program")
        return flow.n_numbers[target]
    if st.kind == "while":
        return pc + 1 if _evaluate(st.condition, lookup, b, source) != 0 else flow.end[pc] + 1
    if st.kind == "do":
        return pc + 1
    if st.kind == "end":
        return flow.start[pc]
    raise InputError(f"{source} line {b.line}: macro statement {st.kind} is not supported")


def _subprogram(jump: tuple, b: Block, pc: int, flow: FlowIndex, frames: list[_Frame],
                params: Parameters, source: str) -> int:
    """M98 P.. L.. / G65 P.. L.. calls and M99 returns (Fanuc, LinuxCNC 2.9)."""
    kind = jump[0]
    if kind == "M99":
        if not frames or frames[-1].kind == "call" and frames[-1].label is not None:
            return -1  # M99 in the main program: its end (a Fanuc control would restart)
        frame = frames[-1]
        frame.repeats -= 1
        if frame.repeats > 0:
            return frame.sub_start + 1
        frames.pop()
        if frame.kind == "g65":
            params.pop()
        return frame.return_pc
    _, number, repeats, args = jump
    start = flow.programs.get(number)
    if start is None:
        raise InputError(f"{source} line {b.line}: {kind} P{number}: no O{number} in this file "
                         "(subprograms in other files are not read)")
    if repeats <= 0:
        return pc + 1
    if kind == "G65":
        params.push({_G65_ARGS[k]: v for k, v in args.items() if k in _G65_ARGS})
        frames.append(_Frame(pc + 1, "g65", None, repeats, start))
    else:
        frames.append(_Frame(pc + 1, "m98", None, repeats, start))
    return start + 1

