"""A source file as the sequence of tokens that code similarity compares.

What a hurried copy changes is dropped or reduced to its kind, so that the copy still reads
the same: comments, docstrings and layout are dropped; every name the student chose is
``V`` (a renamed variable or function is the same token), every number ``N`` (new gains
are the same tokens), every string ``S``. Keywords, operators, punctuation and the
language's own functions (``norm``, ``cross``, ``len``) stay as they are: they are the
structure of the code. Python is lexed with pygments' Python lexer, Matlab with its Octave
lexer, which reads Matlab too and, unlike its Matlab lexer, never takes a matrix row such as
``1 0 0]'`` for a command with string arguments (it also knows Octave's ``#`` comments).
Matlab's ``...`` continues a line and makes the rest of it a comment: both are dropped.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

NAME, NUMBER, STRING = "V", "N", "S"
LANGUAGE_OF_SUFFIX = {".py": "python", ".m": "matlab"}
# the Octave lexer hands a function's argument lists over as one plain-text token ("qd, t, qn")
_PLAIN_PIECE = re.compile(r"[A-Za-z_]\w*|\S")


class SimilarityUnavailable(RuntimeError):
    """pygments is not installed (the 'similarity' extra)."""


@dataclass(frozen=True)
class Tokens:
    """The compared tokens of one file.

    kinds: the normalised text of each token (``V``, ``N``, ``S``, or the token itself);
    starts, ends: where each token is in the file's text, characters (end exclusive).
    """

    kinds: tuple
    starts: np.ndarray
    ends: np.ndarray

    def __len__(self) -> int:
        return len(self.kinds)


def _lexer(language: str):
    try:
        from pygments.lexers import OctaveLexer, PythonLexer
    except ImportError:
        raise SimilarityUnavailable("grader similarity needs the pygments package: "
                                    "python3 -m pip install -e '.[similarity]'") from None
    return {"python": PythonLexer, "matlab": OctaveLexer}[language]()


def _kind(token_type, text: str) -> str | None:
    """What one pygments token counts as: its normalised text, or None when it is dropped."""
    from pygments import token
    if token_type in token.Comment or token_type in token.String.Doc or not text.strip():
        return None
    if token_type in token.Name.Builtin or token_type in token.Name.Exception:
        return text
    if token_type in token.Name:
        return NAME
    if token_type in token.Number:
        return NUMBER
    if token_type in token.String:
        return STRING
    return text


def tokenise(text: str, language: str) -> Tokens:
    """The tokens of ``text`` (a file's content, line ends already \\n) in ``language``
    ("python" or "matlab"). Raises SimilarityUnavailable without pygments."""
    from pygments import token
    kinds, starts, ends = [], [], []

    def add(kind, start, end):
        if kind == STRING and kinds and kinds[-1] == STRING and ends[-1] == start:
            ends[-1] = end  # one string literal, however many pieces the lexer made of it
            return
        kinds.append(kind)
        starts.append(start)
        ends.append(end)

    continued = False  # inside the rest of a line after Matlab's "..."
    for start, token_type, value in _lexer(language).get_tokens_unprocessed(text):
        if continued:
            continued = "\n" not in value
            continue
        if language == "matlab" and value == "." and text.startswith("...", start):
            continued = True
            continue
        if token_type is token.Text and value.strip():
            for piece in _PLAIN_PIECE.finditer(value):
                word = piece.group()
                add(NAME if word[0].isalpha() or word[0] == "_" else word, start + piece.start(),
                    start + piece.end())
            continue
        kind = _kind(token_type, value)
        if kind is not None:
            add(kind, start, start + len(value))
    return Tokens(tuple(kinds), np.array(starts, dtype=np.int64), np.array(ends, dtype=np.int64))
