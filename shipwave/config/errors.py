"""Scene-file error type and the helpers that format its one-paragraph message.

Every problem with a scene file is reported as a :class:`SceneError` whose
``str()`` is one paragraph naming the file, the key path (when there is one),
what is wrong and how to fix it, e.g.::

    Scene file config/cases/x.yaml, key 'numerics.dx' (line 12): must be > 0
    (got -0.01). Fix: give the particle spacing in metres, e.g. dx: 0.01.
"""
from __future__ import annotations

import math
import re
from typing import Any, Sequence

__all__ = ["SceneError", "SceneWarning", "Problem", "show", "join_path", "type_name",
           "a_type_name", "show_plain", "printable"]


class SceneWarning(UserWarning):
    """A scene that is valid but probably not what the user meant."""


class Problem:
    """One detected problem: key path (tuple of str/int), what is wrong, how to fix."""

    __slots__ = ("path", "problem", "fix", "label")

    def __init__(self, path: Sequence[str | int] | None, problem: str, fix: str,
                 label: str = "key") -> None:
        self.path = tuple(path) if path is not None else None
        self.problem = problem
        self.fix = fix
        self.label = label

    def __repr__(self) -> str:  # pragma: no cover - debugging aid
        return f"Problem({self.path!r}, {self.problem!r})"


class SceneError(Exception):
    """A scene file cannot be used.  ``str(err)`` is the full user-facing message.

    Attributes: ``file`` (str), ``key`` (dotted key path or None), ``line``
    (1-based or None), ``where`` (position text shown instead of the line, or
    None), ``problem``, ``fix``, ``more`` (number of further
    problems that were found but not reported) and ``others`` (their messages).
    """

    def __init__(self, file: str, problem: str, fix: str, key: str | None = None,
                 line: int | None = None, label: str = "key",
                 others: Sequence[str] = (), where: str | None = None,
                 subject: str = "Scene file") -> None:
        self.file = str(file)
        self.where = where
        self.key = key
        self.line = line
        self.problem = problem
        self.fix = fix
        self.others = tuple(others)
        self.more = len(self.others)
        head = f"{subject} {self.file}" if self.file else subject
        if key is not None:
            head += f", {label} '{key}'"
        if where is not None:
            head += f" ({where})"
        elif line is not None:
            head += f" (line {line})"
        msg = f"{head}: {_sentence(problem)} Fix: {_sentence(fix)}"
        if self.more:
            s = "" if self.more == 1 else "s"
            msg += (f" ({self.more} more problem{s} found in this scene; "
                    "they are reported once this one is fixed.)")
        super().__init__(printable(msg))


_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f\u2028\u2029]")


def printable(text: str) -> str:
    """``text`` with control characters (newlines, tabs, NUL, ...) written as escapes, so that a key or
    value taken from a hostile file cannot break the one-paragraph message."""
    return _CONTROL.sub(lambda m: m.group().encode("unicode_escape").decode("ascii"), text)


def _sentence(text: str) -> str:
    text = text.strip()
    return text if text.endswith((".", "?", "!")) else text + "."


def join_path(path: Sequence[str | int]) -> str:
    """('fluid', 0, 'box', 'max') -> 'fluid[0].box.max'."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out or "(top level)"


def show(value: Any, limit: int = 60) -> str:
    """Render a value the way it would be written in YAML (for 'got ...')."""
    if value is None:
        text = "null"
    elif isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, float):
        if math.isnan(value):
            text = ".nan"
        elif math.isinf(value):
            text = ".inf" if value > 0 else "-.inf"
        else:
            text = repr(value)
    elif isinstance(value, int):
        text = str(value)
    elif isinstance(value, str):
        text = "'" + value.replace("'", "''") + "'"
    elif isinstance(value, (list, tuple)):
        text = "[" + ", ".join(show(v, limit) for v in value) + "]"
    elif isinstance(value, dict):
        text = "{" + ", ".join(f"{k}: {show(v, limit)}" for k, v in value.items()) + "}"
    else:
        text = f"{value!s} ({type(value).__name__})"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def show_plain(value: Any) -> str:
    """Like show() but writes simple words unquoted (for 'e.g. kernel: gaussian')."""
    if isinstance(value, str) and re.fullmatch(r"[A-Za-z_][A-Za-z0-9_-]*", value) and \
            value.lower() not in ("null", "true", "false", "yes", "no", "on", "off"):
        return value
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(show_plain(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {show_plain(v)}" for k, v in value.items()) + "}"
    return show(value)


def a_type_name(value: Any) -> str:
    """type_name with an article: 'a string', 'a number', 'null'."""
    name = type_name(value)
    return name if name == "null" else ("an " if name[0] in "aeiou" else "a ") + name


def type_name(value: Any) -> str:
    """Human name of a YAML value's type."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "boolean"
    if isinstance(value, (int, float)):
        return "number"
    if isinstance(value, str):
        return "string"
    if isinstance(value, list):
        return "list"
    if isinstance(value, dict):
        return "mapping"
    return type(value).__name__
