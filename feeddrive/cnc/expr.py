"""Expressions and parameter references of RS274/NGC (LinuxCNC) and Fanuc Custom Macro B.

A word's value, a parameter's new value or an o-word's condition is parsed once into a
small tree (:class:`Node`) and evaluated when the block runs, against the interpreter's
parameters. The grammar follows the LinuxCNC manual ("G-code overview": numbers,
parameters, expressions, binary operators, functions):

* numbers ``1``, ``-.5``, ``+3.``; parameters ``#12``, ``#[#1+2]``, ``##1`` (indirect),
  ``#<name>`` (named; ``_`` first: global, else local to the subroutine; ``#<_hal[pin]>``
  and ``#<_ini[section]name>`` read values given from outside);
* ``[ ... ]`` groups; binary operators by precedence, highest first:
  ``**`` · ``*`` ``/`` ``MOD`` · ``+`` ``-`` · ``EQ NE GT GE LT LE`` · ``AND OR XOR``,
  left to right within a level;
* functions ``ABS ACOS ASIN COS EXP FIX FUP LN ROUND SIN SQRT TAN`` of ``[arg]`` (angles in
  degrees), ``ATAN[y]/[x]`` (and Fanuc's ``ATAN[y,x]``), ``EXISTS[#<name>]``; Fanuc's
  ``BIN``/``BCD`` are refused.

Parsing works on the block text already upper-cased and stripped of spaces (see
:mod:`feeddrive.cnc.tokens`); positions are indices into that text, mapped back to source
columns by the caller.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable

__all__ = ["Const", "ExprError", "Node", "Param", "parse_value", "parse_expression"]


class ExprError(Exception):
    """A malformed expression: ``pos`` is the index in the stripped block text."""

    def __init__(self, message: str, pos: int) -> None:
        super().__init__(message)
        self.pos = pos


class Node:
    """An expression: ``evaluate(lookup)`` with ``lookup(key) -> float`` for parameters."""

    __slots__ = ()

    def evaluate(self, lookup: Callable[[int | str], float]) -> float:  # pragma: no cover
        raise NotImplementedError


class Const(Node):
    """A number."""

    __slots__ = ("value",)

    def __init__(self, value: float) -> None:
        self.value = value

    def __repr__(self) -> str:
        return f"Const({self.value!r})"

    def evaluate(self, lookup: Callable[[int | str], float]) -> float:
        return self.value


class Param(Node):
    """A parameter reference: ``#12`` (key 12), ``#<name>`` (key ``"name"``), ``#[expr]``."""

    __slots__ = ("key", "index")

    def __init__(self, key: int | str | None, index: Node | None = None) -> None:
        self.key = key
        self.index = index

    def resolve(self, lookup: Callable[[int | str], float]) -> int | str:
        """The parameter's key: a number (evaluated for ``#[..]``/``##``) or a name."""
        if self.index is None:
            return self.key  # type: ignore[return-value]
        value = self.index.evaluate(lookup)
        key = round(value)
        if abs(value - key) > 1e-4:
            raise ValueError(f"parameter number {value:g} is not an integer")
        return key

    def evaluate(self, lookup: Callable[[int | str], float]) -> float:
        return lookup(self.resolve(lookup))


class Exists(Node):
    """``EXISTS[#<name>]``: 1 if the named parameter is defined, else 0."""

    __slots__ = ("name",)

    def __init__(self, name: str) -> None:
        self.name = name

    def evaluate(self, lookup: Callable[[int | str], float]) -> float:
        try:
            lookup(self.name)
        except KeyError:
            return 0.0
        return 1.0


def _degrees(fn: Callable[[float], float]) -> Callable[[float], float]:
    return lambda a: fn(math.radians(a))


def _round(a: float) -> float:
    # LinuxCNC rounds half away from zero (C's rint would round half to even)
    return float(math.floor(abs(a) + 0.5)) * (1.0 if a >= 0 else -1.0)


def _checked(name: str, fn: Callable[[float], float], ok: Callable[[float], bool],
             why: str) -> Callable[[float], float]:
    def f(a: float) -> float:
        if not ok(a):
            raise ValueError(f"{name}[{a:g}]: {why}")
        return fn(a)
    return f


_FUNCTIONS: dict[str, Callable[[float], float]] = {
    "ABS": abs,
    "ACOS": _checked("ACOS", lambda a: math.degrees(math.acos(a)), lambda a: -1 <= a <= 1,
                     "argument outside [-1, 1]"),
    "ASIN": _checked("ASIN", lambda a: math.degrees(math.asin(a)), lambda a: -1 <= a <= 1,
                     "argument outside [-1, 1]"),
    "COS": _degrees(math.cos),
    "EXP": _checked("EXP", math.exp, lambda a: a < 709, "overflow"),
    "FIX": lambda a: float(math.floor(a)),
    "FUP": lambda a: float(math.ceil(a)),
    "LN": _checked("LN", math.log, lambda a: a > 0, "argument must be > 0"),
    "ROUND": _round,
    "SIN": _degrees(math.sin),
    "SQRT": _checked("SQRT", math.sqrt, lambda a: a >= 0, "argument must be >= 0"),
    "TAN": _degrees(math.tan),
}
_FUNCTION_NAMES = sorted([*_FUNCTIONS, "ATAN", "EXISTS"], key=len, reverse=True)


def _div(a: float, b: float) -> float:
    if b == 0:
        raise ValueError("division by zero")
    return a / b


def _mod(a: float, b: float) -> float:
    if b == 0:
        raise ValueError("MOD by zero")
    return math.fmod(a, b) if (a >= 0) == (b >= 0) else a - b * math.floor(a / b)


def _pow(a: float, b: float) -> float:
    if a < 0 and b != int(b):
        raise ValueError(f"{a:g} ** {b:g}: negative base with a non-integer power")
    try:
        return math.pow(a, b)
    except (OverflowError, ValueError) as exc:
        raise ValueError(f"{a:g} ** {b:g}: {exc}") from None


_BINARY: dict[str, tuple[int, Callable[[float, float], float]]] = {
    "**": (5, _pow),
    "*": (4, lambda a, b: a * b), "/": (4, _div), "MOD": (4, _mod),
    "+": (3, lambda a, b: a + b), "-": (3, lambda a, b: a - b),
    "EQ": (2, lambda a, b: float(a == b)), "NE": (2, lambda a, b: float(a != b)),
    "GT": (2, lambda a, b: float(a > b)), "GE": (2, lambda a, b: float(a >= b)),
    "LT": (2, lambda a, b: float(a < b)), "LE": (2, lambda a, b: float(a <= b)),
    "AND": (1, lambda a, b: float(a != 0 and b != 0)),
    "OR": (1, lambda a, b: float(a != 0 or b != 0)),
    "XOR": (1, lambda a, b: float((a != 0) != (b != 0))),
}
_OPERATORS = sorted(_BINARY, key=len, reverse=True)


class _Unary(Node):
    __slots__ = ("fn", "arg")

    def __init__(self, fn: Callable[[float], float], arg: Node) -> None:
        self.fn, self.arg = fn, arg

    def evaluate(self, lookup: Callable[[int | str], float]) -> float:
        return self.fn(self.arg.evaluate(lookup))


class _Binary(Node):
    __slots__ = ("fn", "left", "right")

    def __init__(self, fn: Callable[[float, float], float], left: Node, right: Node) -> None:
        self.fn, self.left, self.right = fn, left, right

    def evaluate(self, lookup: Callable[[int | str], float]) -> float:
        return self.fn(self.left.evaluate(lookup), self.right.evaluate(lookup))


def _atan2(y: float, x: float) -> float:
    return math.degrees(math.atan2(y, x))


_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)")


def _number(text: str, pos: int) -> tuple[Const, int] | None:
    m = _NUMBER.match(text, pos)
    if m is None:
        return None
    value = float(m.group())
    if not math.isfinite(value):
        raise ExprError("a number with more digits than a float can hold", pos)
    return Const(value), m.end()


def parse_value(text: str, pos: int) -> tuple[Node, int]:
    """A real value at ``text[pos:]``: number, parameter, ``[expr]``, function or signed value.

    Returns the node and the index after it; raises :class:`ExprError`.
    """
    if pos >= len(text):
        raise ExprError("a value is missing at the end of the block", pos)
    c = text[pos]
    if c.isdigit() or c == ".":
        got = _number(text, pos)
        if got is None:
            raise ExprError("a number is malformed", pos)
        return got
    if c in "+-":
        got = _number(text, pos)
        if got is not None:
            return got
        node, end = parse_value(text, pos + 1)
        return (node if c == "+" else _Unary(lambda a: -a, node)), end
    if c == "#":
        return _parameter(text, pos)
    if c == "[":
        node, end = parse_expression(text, pos + 1)
        if end >= len(text) or text[end] != "]":
            raise ExprError("']' is missing", end)
        return node, end + 1
    for name in _FUNCTION_NAMES:
        if text.startswith(name, pos):
            return _function(text, pos, name)
    raise ExprError(f"a value is expected here, not {text[pos:pos + 8]!r}", pos)


def _parameter(text: str, pos: int) -> tuple[Param, int]:
    nxt = pos + 1
    if nxt < len(text) and text[nxt] == "<":
        close = text.find(">", nxt)
        if close < 0:
            raise ExprError("named parameter '#<' is not closed by '>'", pos)
        name = text[nxt + 1:close].lower()
        if not name:
            raise ExprError("named parameter '#<>' has no name", pos)
        return Param(name), close + 1
    if nxt < len(text) and (text[nxt].isdigit()):
        i = nxt
        while i < len(text) and text[i].isdigit():
            i += 1
        if i < len(text) and text[i] == ".":
            raise ExprError("a parameter number must be an integer", pos)
        return Param(int(text[nxt:i])), i
    index, end = parse_value(text, nxt)  # ##1, #[expr]
    return Param(None, index), end


def _function(text: str, pos: int, name: str) -> tuple[Node, int]:
    start = pos + len(name)
    if start >= len(text) or text[start] != "[":
        raise ExprError(f"{name} needs its argument in brackets: {name}[...]", start)
    if name == "EXISTS":
        if not text.startswith("#<", start + 1):
            raise ExprError("EXISTS takes a named parameter: EXISTS[#<name>]", start + 1)
        param, end = _parameter(text, start + 1)
        if end >= len(text) or text[end] != "]":
            raise ExprError("']' is missing", end)
        return Exists(str(param.key)), end + 1
    arg, end = parse_expression(text, start + 1)
    if name == "ATAN":
        if end < len(text) and text[end] == ",":  # Fanuc ATAN[y,x]
            x, end = parse_expression(text, end + 1)
            if end >= len(text) or text[end] != "]":
                raise ExprError("']' is missing", end)
            return _Binary(_atan2, arg, x), end + 1
        if end >= len(text) or text[end] != "]":
            raise ExprError("']' is missing", end)
        if not text.startswith("/[", end + 1):
            raise ExprError("ATAN needs two arguments: ATAN[y]/[x]", end + 1)
        x, end2 = parse_expression(text, end + 3)
        if end2 >= len(text) or text[end2] != "]":
            raise ExprError("']' is missing", end2)
        return _Binary(_atan2, arg, x), end2 + 1
    if end >= len(text) or text[end] != "]":
        raise ExprError("']' is missing", end)
    return _Unary(_FUNCTIONS[name], arg), end + 1


def parse_expression(text: str, pos: int) -> tuple[Node, int]:
    """A binary expression (operators by precedence) at ``text[pos:]``, up to a ``]`` or end."""
    operands = []
    ops: list[tuple[int, Callable[[float, float], float]]] = []
    node, pos = parse_value(text, pos)
    operands.append(node)
    while pos < len(text) and text[pos] not in "],":
        for op in _OPERATORS:
            if text.startswith(op, pos):
                break
        else:
            raise ExprError(f"a binary operator is expected here, not {text[pos:pos + 6]!r}",
                            pos)
        prec, fn = _BINARY[op]
        while ops and ops[-1][0] >= prec:  # left to right within a level (LinuxCNC)
            _reduce(operands, ops)
        ops.append((prec, fn))
        node, pos = parse_value(text, pos + len(op))
        operands.append(node)
    while ops:
        _reduce(operands, ops)
    return operands[0], pos


def _reduce(operands: list[Node], ops: list[tuple[int, Callable[[float, float], float]]]) -> None:
    right = operands.pop()
    left = operands.pop()
    _, fn = ops.pop()
    if isinstance(left, Const) and isinstance(right, Const):
        try:
            operands.append(Const(fn(left.value, right.value)))
            return
        except (ValueError, ZeroDivisionError):
            pass  # reported when the block runs, with its line
    operands.append(_Binary(fn, left, right))
