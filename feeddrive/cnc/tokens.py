"""Tokenizer for G-code blocks (RS274/NGC and Fanuc spelling).

One source line becomes one :class:`Block`: its words (letter + number) in order, with the
1-based column of each word's letter, and the comments it carried. What the tokenizer
accepts, following RS274/NGC (Kramer et al., NIST 2000, section 3.3):

* letters in either case (``g1`` is ``G1``);
* spaces and tabs anywhere outside comments, also inside a word (``G 0 1``, ``X1 0.5``);
* numbers ``1``, ``1.``, ``.5``, ``-.5``, ``+3``, ``007`` (no exponent, no decimal comma);
* comments ``( ... )`` (several per line, not nested) and ``; ...`` to the end of the line;
* ``%`` lines (tape start/end), a leading ``/`` (block delete, reported to the caller);
* ``N`` line numbers and ``O`` program numbers as ordinary words.

What it refuses, with an :class:`~feeddrive.errors.InputError` naming file, line and column
(never silently misread): parameters ``#1``, expressions ``[...]``, o-word control flow
(``o100 sub``, ``o<name> call``, ``while`` ...), a letter without a number, a number
without a letter, an unclosed or nested comment, any other character.
"""

from __future__ import annotations

import dataclasses
import re

from feeddrive.errors import InputError

__all__ = ["Block", "Word", "tokenize_line"]

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)")
_OWORD_KEYWORDS = (
    "sub", "endsub", "call", "do", "while", "endwhile", "if", "elseif", "else", "endif",
    "repeat", "endrepeat", "break", "continue", "return",
)


@dataclasses.dataclass(frozen=True, kw_only=True)
class Word:
    """One G-code word: a letter and its number.

    Attributes
    ----------
    letter : str
        Upper-case letter (``"G"``, ``"X"`` ...).
    value : float
        The number as written (units are the program's; the interpreter converts).
    text : str
        The number's digits as written, without spaces (``"90.1"``, ``"-.5"``); lets the
        interpreter tell ``G90.1`` from ``G90.10`` and read code numbers exactly.
    column : int
        1-based column of the letter in the source line.
    """

    letter: str
    value: float
    text: str
    column: int

    @property
    def code(self) -> str:
        """The word as a code name: ``G1``, ``G90.1``, ``M3`` (leading zeros dropped)."""
        return f"{self.letter}{_code_number(self.text)}"


@dataclasses.dataclass(frozen=True, kw_only=True)
class Block:
    """One tokenized source line.

    Attributes
    ----------
    line : int
        1-based line number in the file.
    words : tuple of Word
        The words in the order written.
    comments : tuple of str
        Comment texts (without the parentheses or the ``;``), stripped.
    percent : bool
        The line is a ``%`` tape marker.
    block_delete : bool
        The line starts with ``/`` (optional block skip).
    """

    line: int
    words: tuple[Word, ...]
    comments: tuple[str, ...] = ()
    percent: bool = False
    block_delete: bool = False


def _code_number(text: str) -> str:
    """Normalise a code number: ``"01"`` -> ``"1"``, ``"90.1"`` stays, ``"1."`` -> ``"1"``."""
    sign = ""
    if text[:1] in "+-":
        sign, text = ("-" if text[0] == "-" else ""), text[1:]
    whole, _, frac = text.partition(".")
    whole = whole.lstrip("0") or "0"
    frac = frac.rstrip("0")
    return f"{sign}{whole}.{frac}" if frac else f"{sign}{whole}"


def _where(source: str, line: int, column: int) -> str:
    return f"{source} line {line} column {column}"


def tokenize_line(text: str, *, line: int = 1, source: str = "<string>") -> Block:
    """Split one line of G-code into words and comments.

    Parameters
    ----------
    text : str
        The line, without its line ending (a trailing ``\\r`` is accepted).
    line : int
        1-based line number, for messages and the result.
    source : str
        File name, for messages.

    Returns
    -------
    Block
        The line's words (upper-case letters, numbers), comments and markers.

    Raises
    ------
    InputError
        For parameters, expressions, o-word control flow, unclosed comments, a letter
        without a number, a stray number or character; the message names ``source``,
        ``line`` and the 1-based column.

    Examples
    --------
    >>> b = tokenize_line("n10 g 01 x-.5 Y1. (cut) ; rest")
    >>> [w.code for w in b.words[:2]], b.words[2].value, b.words[3].value, b.comments
    (['N10', 'G1'], -0.5, 1.0, ('cut', 'rest'))
    """
    text = text.rstrip("\r\n")
    comments: list[str] = []
    # 1. strip comments, keep (character, column) pairs of the code text
    chars: list[tuple[str, int]] = []
    i = 0
    n = len(text)
    while i < n:
        c = text[i]
        if c == "(":
            close = text.find(")", i + 1)
            nested = text.find("(", i + 1)
            if close < 0:
                raise InputError(f"{_where(source, line, i + 1)}: comment '(' is not closed "
                                 "by ')' on the same line")
            if 0 <= nested < close:
                raise InputError(f"{_where(source, line, nested + 1)}: nested '(' inside a "
                                 "comment is not allowed")
            comments.append(text[i + 1:close].strip())
            i = close + 1
            continue
        if c == ";":
            comments.append(text[i + 1:].strip())
            break
        if c == ")":
            raise InputError(f"{_where(source, line, i + 1)}: ')' without an opening '('")
        if c not in " \t":
            chars.append((c, i + 1))
        i += 1

    code = "".join(c for c, _ in chars)
    cols = [col for _, col in chars]
    if not code:
        return Block(line=line, words=(), comments=tuple(comments))
    if code == "%":
        return Block(line=line, words=(), comments=tuple(comments), percent=True)
    if code.startswith("%"):
        raise InputError(f"{_where(source, line, cols[1])}: text after '%' on a tape-marker "
                         "line; put the program on the next line")

    block_delete = False
    pos = 0
    if code[0] == "/":
        block_delete = True
        pos = 1

    words: list[Word] = []
    upper = code.upper()
    while pos < len(code):
        c = upper[pos]
        col = cols[pos]
        if c == "#":
            raise InputError(f"{_where(source, line, col)}: parameters (#...) are not "
                             "supported; expand them in the CAM post-processor")
        if c == "[":
            raise InputError(f"{_where(source, line, col)}: expressions ([...]) are not "
                             "supported; write plain numbers")
        if c == "O" and pos + 1 < len(code) and code[pos + 1] == "<":
            raise InputError(f"{_where(source, line, col)}: o-word subroutines and loops "
                             "(o<name> ...) are not supported; expand them in the CAM "
                             "post-processor")
        if not ("A" <= c <= "Z"):
            if _NUMBER.match(code, pos):
                raise InputError(f"{_where(source, line, col)}: number without a letter "
                                 f"({code[pos:pos + 12]!r}); every number needs an address "
                                 "letter such as X or F")
            raise InputError(f"{_where(source, line, col)}: unexpected character {code[pos]!r}")
        m = _NUMBER.match(code, pos + 1)
        if m is None:
            nxt = code[pos + 1:pos + 2]
            if nxt in ("#", "["):
                what = "parameters (#...)" if nxt == "#" else "expressions ([...])"
                raise InputError(f"{_where(source, line, cols[pos + 1])}: {what} are not "
                                 "supported; write plain numbers")
            raise InputError(f"{_where(source, line, col)}: letter {c} without a number")
        number = m.group(0)
        if c == "O":
            rest = upper[m.end():].lower()
            for kw in _OWORD_KEYWORDS:
                if rest.startswith(kw):
                    raise InputError(f"{_where(source, line, col)}: o-word subroutines and "
                                     f"loops (O{number} {kw}) are not supported; expand them "
                                     "in the CAM post-processor")
        words.append(Word(letter=c, value=float(number), text=number.lstrip("+"), column=col))
        pos = m.end()
    return Block(line=line, words=tuple(words), comments=tuple(comments),
                 block_delete=block_delete)
