"""Tokenizer for G-code blocks: RS274/NGC (LinuxCNC), grbl, Marlin and Fanuc spelling.

One source line becomes one :class:`Block`: its words (a letter and a value, which may be an
expression: :mod:`feeddrive.cnc.expr`), its parameter settings (``#1=..``, ``#<name>=..``),
an o-word statement (LinuxCNC ``o100 sub`` ...) or a Fanuc macro statement (``IF [..] GOTO
n``, ``WHILE [..] DO m``, ``END m``, ``GOTO n``), its comments, and markers (``%``, block
delete ``/``, a controller line such as grbl's ``$H``/``?``). Following RS274/NGC (Kramer et
al., NIST 2000, sec. 3.3) and the LinuxCNC manual:

* letters in either case; spaces and tabs anywhere outside comments, also inside words;
* comments ``( ... )`` (several per line) and ``; ...`` to the end of the line;
* the ``$`` word (LinuxCNC spindle selector, ``M3 $0``);
* Marlin: ``*nn`` checksums at the end (checked: the XOR of the line's bytes), ``M117``/``M118``
  message text.

Columns are 1-based columns of the source line; they are computed only for messages.
Errors raise :class:`~feeddrive.errors.InputError` naming file, line and column.
"""

from __future__ import annotations

import dataclasses
import math
import re

from feeddrive.cnc.expr import Const, ExprError, Node, Param, parse_expression, parse_value
from feeddrive.errors import InputError

__all__ = ["Block", "FanucStatement", "OWord", "Word", "tokenize_line"]

OWORD_KEYWORDS = ("sub", "endsub", "call", "do", "while", "endwhile", "if", "elseif", "else",
                  "endif", "repeat", "endrepeat", "break", "continue", "return")
_OWORD = re.compile(r"O(<[^>]*>|\d+)(" + "|".join(sorted((k.upper() for k in OWORD_KEYWORDS),
                                                         key=len, reverse=True)) + ")")
_CONTROLLER = re.compile(r"\$(?:\$|[A-Z#]|\d+=|$)|[?!~]$")
_CHECKSUM = re.compile(r"\*\d+$")
_MESSAGE_M = re.compile(r"(?:N\d+)?M11[78](?!\d)")
_LETTERS = frozenset("ABCDEFGHIJKLMNOPQRSTUVWXYZ$")
#: a word of a block of plain words (no parameters, expressions, statements): one regex
_SIMPLE_WORD = re.compile(r"([A-NP-Z$])([+-]?(?:\d+\.?\d*|\.\d+))")
#: the letters of a plain motion block, in the order of :attr:`Block.plain`, and its G codes
PLAIN_LETTERS = "NGXYZIJRF"
_PLAIN_SET = frozenset(PLAIN_LETTERS)
_PLAIN_G = (0.0, 1.0, 2.0, 3.0)
#: a plain motion block with its words in the usual order (N G X Y Z I J R F): one match;
#: its numbers are matched loosely (digits and points) and checked by float()
_PLAIN_BLOCK = re.compile(r"(?:N([0-9]+))?(?:G(0*[0-3](?:\.0*)?))?"
                          + "".join(f"(?:{k}([-+]?[0-9.]+))?" for k in PLAIN_LETTERS[2:]))


class Word:
    """One word: a letter (``"G"``, ``"X"``, ``"$"`` ...) and its value (a constant or an
    expression), at index ``pos`` of the block's stripped text. (A plain slotted class:
    programs have millions of words.)"""

    __slots__ = ("letter", "value", "pos")

    def __init__(self, letter: str, value: float | Node, pos: int) -> None:
        self.letter, self.value, self.pos = letter, value, pos

    def __repr__(self) -> str:
        return f"Word({self.letter!r}, {self.value!r}, {self.pos})"

    @property
    def constant(self) -> float | None:
        """The value if it is a plain number, else None."""
        v = self.value
        return v if type(v) is float else None


@dataclasses.dataclass(frozen=True, slots=True)
class OWord:
    """A LinuxCNC o-word statement: ``o<label> keyword [arg] ...``."""

    label: str
    keyword: str
    args: tuple[Node, ...]
    pos: int


@dataclasses.dataclass(frozen=True, slots=True)
class FanucStatement:
    """A Fanuc Custom Macro B statement: ``IF [c] GOTO n`` (kind ``"if-goto"``), ``IF [c]
    THEN #i=..`` (``"if-then"``), ``GOTO n``, ``WHILE [c] DO m`` (``"while"``), ``END m``."""

    kind: str
    condition: Node | None
    target: Node | None
    pos: int


class Block:
    """One tokenized source line (see the module docstring).

    ``code`` is the line without comments and blanks, upper case: the text the ``pos``
    indices of words refer to; :meth:`column` maps them back to the source line.

    ``plain`` is set for the common block of CAM output, a *plain motion block*: constant
    words of the letters N, G (0-3), X, Y, Z, I, J, R and F only, each at most once, N
    first. It holds their values in the order of :data:`PLAIN_LETTERS` (None for a letter
    not given), and the program driver runs such a block on its fast path
    (:mod:`feeddrive.cnc.plain`). Its :attr:`words` are made when first asked for. (A plain
    slotted class: programs have millions of blocks.)
    """

    __slots__ = ("line", "raw", "code", "_words", "plain", "assignments", "oword",
                 "fanuc", "comments", "percent", "block_delete", "controller",
                 "program_number")

    def __init__(self, *, line: int, raw: str, code: str = "", words: tuple[Word, ...] = (),
                 assignments: tuple[tuple[Param, Node, int], ...] = (),
                 oword: OWord | None = None, fanuc: FanucStatement | None = None,
                 comments: tuple[str, ...] = (), percent: bool = False,
                 block_delete: bool = False, controller: str | None = None,
                 program_number: int | None = None) -> None:
        self.line, self.raw, self.code = line, raw, code
        self._words, self.plain = words, None
        self.assignments, self.oword, self.fanuc = assignments, oword, fanuc
        self.comments, self.percent, self.block_delete = comments, percent, block_delete
        self.controller, self.program_number = controller, program_number

    @classmethod
    def plain_block(cls, line: int, raw: str, code: str, values: tuple) -> Block:
        """A plain motion block (see the class docstring) with its ``values``."""
        b = cls.__new__(cls)
        b.line, b.raw, b.code = line, raw, code
        b._words, b.plain = None, values
        b.assignments, b.oword, b.fanuc, b.comments = (), None, None, ()
        b.percent = b.block_delete = False
        b.controller = b.program_number = None
        return b

    @property
    def words(self) -> tuple[Word, ...]:
        """The block's words in order."""
        words = self._words
        if words is None:
            words = self._words = _words(_SIMPLE_WORD.findall(self.code))
        return words

    def __repr__(self) -> str:
        return f"Block(line={self.line}, code={self.code!r})"

    @property
    def empty(self) -> bool:
        return not (self.words or self.assignments or self.oword or self.fanuc)

    def column(self, pos: int | None) -> int | None:
        """1-based source column of index ``pos`` of :attr:`code`."""
        if pos is None:
            return None
        k = -1
        i, n = 0, len(self.raw)
        while i < n:
            c = self.raw[i]
            if c == "(":
                close = self.raw.find(")", i + 1)
                i = n if close < 0 else close + 1
                continue
            if c == ";":
                break
            if c not in " \t":
                k += 1
                if k == pos:
                    return i + 1
            i += 1
        return max(1, n)


def _checksum(raw: str, source: str, line: int) -> int:
    """Index of the Marlin host checksum ``*nn`` that ends ``raw``, checked; -1 for none.

    Marlin (queue.cpp, and the RepRap wiki "G-code: Checking"): the checksum is the XOR of
    every byte of the line before ``*``; a line with a checksum must begin with its N line
    number ("No Line Number with checksum"); a wrong one is refused ("checksum mismatch").
    A ``*`` in a line with parameters or brackets is multiplication (Fanuc ``#1=2*3``).
    """
    star = raw.rfind("*")
    digits = raw[star + 1:].strip()
    body = raw[:star]
    if not digits.isdigit() or "#" in body or "[" in body:
        return -1
    if body.lstrip()[:1] not in ("N", "n"):
        raise InputError(f"{_where(source, line, star + 1)}: checksum *{digits} without a "
                         "line number N first (Marlin refuses it: 'No Line Number with "
                         "checksum')")
    got = 0
    for byte in body.encode("latin-1", "replace"):
        got ^= byte
    if got != int(digits):
        raise InputError(f"{_where(source, line, star + 1)}: checksum *{digits} does not "
                         f"match the line (its bytes XOR to {got}): a corrupted line, which "
                         "Marlin refuses")
    return star


def _words(pairs: list[tuple[str, str]]) -> tuple[Word, ...]:
    out = []
    at = 0  # the code is exactly its words: each starts where the last one ended
    for letter, number in pairs:
        out.append(Word(letter, float(number), at))
        at += 1 + len(number)
    return tuple(out)


def _where(source: str, line: int, column: int | None) -> str:
    return f"{source} line {line}" + (f" column {column}" if column else "")


def _strip(text: str, source: str, line: int) -> tuple[str, list[str]]:
    """The code without comments and blanks, and the comments."""
    if "(" not in text and ";" not in text and ")" not in text:
        return text.replace(" ", "").replace("\t", ""), []
    comments: list[str] = []
    parts: list[str] = []
    i = 0
    while True:
        paren, semi = text.find("(", i), text.find(";", i)
        stop = paren if paren >= 0 and (semi < 0 or paren < semi) else semi
        part = text[i:] if stop < 0 else text[i:stop]
        if ")" in part:
            raise InputError(f"{_where(source, line, i + part.index(')') + 1)}: ')' without an "
                             "opening '('")
        parts.append(part)
        if stop < 0:
            break
        if stop == semi:
            comments.append(text[stop + 1:].strip())
            break
        close = text.find(")", stop + 1)
        if close < 0:
            raise InputError(f"{_where(source, line, stop + 1)}: comment '(' is not closed "
                             "by ')' on the same line")
        nested = text.find("(", stop + 1, close)
        if nested >= 0:
            raise InputError(f"{_where(source, line, nested + 1)}: nested '(' inside a "
                             "comment is not allowed")
        comments.append(text[stop + 1:close].strip())
        i = close + 1
    return "".join(parts).replace(" ", "").replace("\t", ""), comments


def tokenize_line(text: str, *, line: int = 1, source: str = "<string>") -> Block:
    """Split one line of G-code into words, parameter settings, statements and comments.

    Raises
    ------
    InputError
        A malformed line (unclosed comment, letter without a value, bad expression, stray
        character); the message names ``source``, ``line`` and the 1-based column.

    Examples
    --------
    >>> b = tokenize_line("n10 g 01 x-.5 Y[1+#1] (cut) ; rest")
    >>> [w.letter for w in b.words], b.words[2].constant, b.comments
    (['N', 'G', 'X', 'Y'], -0.5, ('cut', 'rest'))
    """
    raw = text.rstrip("\r\n") if text.endswith(("\r", "\n")) else text
    if "(" not in raw and ";" not in raw and ")" not in raw:  # the common case: fast path
        code = raw.replace(" ", "").replace("\t", "").upper()
        if not code:
            return Block(line=line, raw=raw)
        m = _PLAIN_BLOCK.fullmatch(code) if len(code) <= 300 else None
        if m:  # numbers of at most 300 digits: finite
            n, g, x, y, z, i, j, r, f = m.groups()
            try:
                values = (n and float(n), g and float(g), x and float(x), y and float(y),
                          z and float(z), i and float(i), j and float(j), r and float(r),
                          f and float(f))
            except ValueError:
                pass  # a malformed number ("1.2.3", "."): the general reader names it
            else:
                return Block.plain_block(line, raw, code, values)
        pairs = _SIMPLE_WORD.findall(code)
        if pairs:
            values = {}
            covered = len(pairs)
            for letter, number in pairs:
                values[letter] = float(number)
                covered += len(number)
            # the words cover the code: nothing else is on the line (no gap between them)
            if covered == len(code) and not code.startswith(("NIF", "NWHILE", "NGOTO",
                                                              "NEND")):
                if len(code) > 300 and not all(math.isfinite(v) for v in values.values()):
                    b = Block(line=line, raw=raw, code=code)
                    letter = next(k for k, v in values.items() if not math.isfinite(v))
                    w = next(w for w in _words(pairs) if w.letter == letter)
                    raise InputError(f"{_where(source, line, b.column(w.pos))}: {w.letter} has "
                                     "more digits than a float can hold")
                if len(values) == len(pairs) and _PLAIN_SET.issuperset(values) and \
                        values.get("G", 0.0) in _PLAIN_G and ("N" not in values
                                                              or pairs[0][0] == "N"):
                    return Block.plain_block(line, raw, code,
                                             tuple(values.get(k) for k in PLAIN_LETTERS))
                return Block(line=line, raw=raw, code=code, words=_words(pairs))
    stripped, comments = _strip(raw, source, line)
    code = stripped.upper()
    if not code:
        return Block(line=line, raw=raw, comments=tuple(comments))
    if code[0] == "%":
        if len(code) > 1:
            b = Block(line=line, raw=raw, code=code)
            raise InputError(f"{_where(source, line, b.column(1))}: text after '%' on a "
                             "tape-marker line; put the program on the next line")
        return Block(line=line, raw=raw, code=code, comments=tuple(comments), percent=True)
    if _CONTROLLER.match(code):
        return Block(line=line, raw=raw, code=code, comments=tuple(comments),
                     controller=stripped)
    block_delete = code[0] == "/"
    start = 1 if block_delete else 0
    star = _checksum(raw, source, line) if "*" in code else -1
    m = _MESSAGE_M.match(code, start)
    if m:  # Marlin M117/M118 <text>: the text is not G-code
        comments.append(raw[raw.upper().find("M11") + 4:star if star >= 0 else None].strip())
        code = code[:m.end()]
    if star >= 0 and "*" in code:
        code = _CHECKSUM.sub("", code)
    block = Block(line=line, raw=raw, code=code)
    try:
        return _parse(block, code, start, comments, block_delete, source)
    except ExprError as exc:
        raise InputError(f"{_where(source, line, block.column(exc.pos))}: {exc}") from None


def _parse(block: Block, code: str, pos: int, comments: list[str], block_delete: bool,
           source: str) -> Block:
    words: list[Word] = []
    assignments: list[tuple[Param, Node, int]] = []
    oword: OWord | None = None
    fanuc: FanucStatement | None = None
    program_number: int | None = None
    n = len(code)
    if code.startswith("N", pos):  # N number first: it may precede a statement
        i = pos + 1
        while i < n and (code[i].isdigit() or code[i] == "."):
            i += 1
        if i > pos + 1:
            try:
                words.append(Word("N", float(code[pos + 1:i]), pos))
            except ValueError:  # "N." or "N1.2.3"
                raise ExprError(f"N{code[pos + 1:i]}: not a line number", pos) from None
            pos = i
    m = _OWORD.match(code, pos)
    if m:
        keyword = m.group(2).lower()
        label = m.group(1).lower()
        pos = m.end()
        args: list[Node] = []
        while pos < n and code[pos] == "[":
            node, pos = parse_value(code, pos)
            args.append(node)
        if pos < n:
            raise ExprError(f"unexpected {code[pos:pos + 10]!r} after 'o{label} {keyword}'",
                            pos)
        oword = OWord(label=label, keyword=keyword, args=tuple(args), pos=m.start())
        return Block(line=block.line, raw=block.raw, code=code, words=tuple(words),
                     oword=oword, comments=tuple(comments), block_delete=block_delete)
    fanuc, pos = _fanuc_statement(code, pos)
    if fanuc is not None and fanuc.kind != "if-then":
        return Block(line=block.line, raw=block.raw, code=code, words=tuple(words),
                     fanuc=fanuc, comments=tuple(comments), block_delete=block_delete)
    if code.startswith("O", pos) and pos + 1 < n and code[pos + 1].isdigit():
        i = pos + 1
        while i < n and code[i].isdigit():
            i += 1
        program_number = int(code[pos + 1:i])
        pos = i
    while pos < n:
        c = code[pos]
        if c == "#":
            param, end = parse_value(code, pos)
            if end >= n or code[end] != "=":
                raise ExprError("a parameter on its own needs '=' and a value (#1=2)", end)
            value, end = parse_expression(code, end + 1) if fanuc is not None or _bare(
                code, end + 1) else parse_value(code, end + 1)
            assignments.append((param, value, pos))  # type: ignore[arg-type]
            pos = end
            continue
        if c not in _LETTERS:
            if c.isdigit() or c in "+-.":
                raise ExprError(f"number without a letter ({code[pos:pos + 12]!r}); every "
                                "number needs an address letter such as X or F", pos)
            raise ExprError(f"unexpected character {code[pos]!r}", pos)
        if pos + 1 >= n:
            raise ExprError(f"letter {c} without a value", pos)
        try:
            value, end = parse_value(code, pos + 1)
        except ExprError as exc:
            if exc.pos == pos + 1 and str(exc).startswith("a value is expected"):
                raise ExprError(f"letter {c} without a value", pos) from None
            raise
        words.append(Word(c, value.value if type(value) is Const else value, pos))
        pos = end
    return Block(line=block.line, raw=block.raw, code=code, words=tuple(words),
                 assignments=tuple(assignments), fanuc=fanuc, comments=tuple(comments),
                 block_delete=block_delete, program_number=program_number)


def _bare(code: str, pos: int) -> bool:
    """A parameter's value written as a bare expression (``#3=#1*2``, Fanuc style)."""
    try:
        _, end = parse_value(code, pos)
    except ExprError:
        return False
    return end < len(code) and code.startswith(("+", "-", "*", "/", "MOD", "EQ", "NE", "GT",
                                                "GE", "LT", "LE", "AND", "OR", "XOR"), end)


def _fanuc_statement(code: str, pos: int) -> tuple[FanucStatement | None, int]:
    n = len(code)
    if code.startswith("IF[", pos):
        cond, end = parse_value(code, pos + 2)
        if code.startswith("GOTO", end):
            target, end = parse_value(code, end + 4)
            if end < n:
                raise ExprError(f"unexpected {code[end:end + 10]!r} after GOTO", end)
            return FanucStatement("if-goto", cond, target, pos), end
        if code.startswith("THEN", end):
            return FanucStatement("if-then", cond, None, pos), end + 4
        raise ExprError("IF [..] needs GOTO n or THEN", end)
    if code.startswith("WHILE[", pos):
        cond, end = parse_value(code, pos + 5)
        if not code.startswith("DO", end):
            raise ExprError("WHILE [..] needs DO m", end)
        target, end = parse_value(code, end + 2)
        if end < n:
            raise ExprError(f"unexpected {code[end:end + 10]!r} after DO", end)
        return FanucStatement("while", cond, target, pos), end
    for kw, kind in (("GOTO", "goto"), ("END", "end"), ("DO", "do")):
        if code.startswith(kw, pos) and pos + len(kw) < n and (
                code[pos + len(kw)].isdigit() or code[pos + len(kw)] in "#["):
            target, end = parse_value(code, pos + len(kw))
            if end < n:
                raise ExprError(f"unexpected {code[end:end + 10]!r} after {kw}", end)
            return FanucStatement(kind, None, target, pos), end
    return None, pos
