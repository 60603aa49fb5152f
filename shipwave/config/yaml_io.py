"""Read a scene file into plain Python data plus a key-path -> line index.

Differences from ``yaml.safe_load`` (all in the direction of "fail loudly"):

* duplicate keys in a mapping are an error (YAML would silently keep the last);
* mapping keys must be strings (``1: x`` or ``null: x`` is an error);
* ``5e-3`` is a float (PyYAML's YAML 1.1 resolver would make it a string);
* syntax errors name the file, line and column.
"""
from __future__ import annotations

import os
import re
from typing import Any

import yaml

from .errors import SceneError, join_path

__all__ = ["read_scene_yaml", "LineIndex"]

LineIndex = dict  # tuple(path) -> 1-based line number

_STR_TAG = "tag:yaml.org,2002:str"
_MERGE_TAG = "tag:yaml.org,2002:merge"


class _SceneLoader(yaml.SafeLoader):
    """SafeLoader that also resolves exponent-only floats such as 5e-3 or 1E6."""


_SceneLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?[0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def read_scene_yaml(path: str | os.PathLike) -> tuple[Any, LineIndex]:
    """Return (data, line_index) for the scene file; raise SceneError on any problem."""
    fname = os.fspath(path)
    try:
        with open(fname, "r", encoding="utf-8") as fh:
            text = fh.read()
    except FileNotFoundError:
        raise SceneError(fname, "the file does not exist",
                         f"check the path (relative paths are taken from the current "
                         f"directory {os.getcwd()}); example scenes are in config/cases/") from None
    except IsADirectoryError:
        raise SceneError(fname, "is a directory, not a scene file",
                         "give the path of a .yaml file, e.g. "
                         "config/cases/dam_break_quasi2d.yaml") from None
    except UnicodeDecodeError as exc:
        raise SceneError(fname, f"is not UTF-8 text (byte {exc.start} cannot be decoded)",
                         "save the scene as a UTF-8 text file") from None
    except OSError as exc:
        raise SceneError(fname, f"cannot be read ({exc.strerror or exc})",
                         "check that the file exists and is readable by you") from None

    try:
        loader = _SceneLoader(text)  # the reader checks the characters here
    except yaml.reader.ReaderError as exc:
        raise _reader_error(fname, text, exc) from None
    try:
        node = loader.get_single_node()
        if node is None:
            data, index = None, {(): 1}
        else:
            index: LineIndex = {}
            _index_node(fname, node, (), index, set())
            data = loader.construct_document(node)
    except yaml.reader.ReaderError as exc:
        raise _reader_error(fname, text, exc) from None
    except yaml.MarkedYAMLError as exc:
        raise _syntax_error(fname, exc) from None
    except yaml.YAMLError as exc:
        raise SceneError(fname, f"is not valid YAML ({_one_line(str(exc))})",
                         "correct the YAML syntax (see the position given above)") from None
    except RecursionError:
        raise SceneError(fname, "is nested too deeply (or uses a recursive alias)",
                         "write the scene as plain nested mappings and lists") from None
    finally:
        loader.dispose()
    return data, index


def _reader_error(fname: str, text: str, exc: yaml.reader.ReaderError) -> SceneError:
    """A control character (NUL, ...) that YAML does not allow: name its line and column."""
    pos = max(0, int(exc.position or 0))
    line = text.count("\n", 0, pos) + 1
    column = pos - (text.rfind("\n", 0, pos) + 1) + 1
    char = exc.character if isinstance(exc.character, str) else chr(exc.character or 0)
    err = SceneError(fname, f"contains the control character U+{ord(char):04X}, which YAML does not "
                     "allow (a binary file, or text pasted with invisible characters)",
                     "give a YAML text file; delete the character in an editor that shows it",
                     where=f"line {line}, column {column}")
    err.line = line
    return err


def _one_line(text: str) -> str:
    return " ".join(text.split())


def _syntax_error(fname: str, exc: yaml.MarkedYAMLError) -> SceneError:
    mark = exc.problem_mark or exc.context_mark
    what = exc.problem or "invalid YAML"
    if exc.context:
        ctx, cm = exc.context, exc.context_mark
        if cm is not None and mark is not None and cm.line != mark.line:
            ctx += f" (started at line {cm.line + 1}, column {cm.column + 1})"
        what = f"{ctx}, {what}"
    what = _one_line(what)
    if "'\\t'" in what or "tab" in what:
        fix = "indent with spaces, not tabs"
    elif "expected a single document" in what:
        fix = "keep one document per scene file (remove the extra '---')"
    elif "could not determine a constructor" in what:
        fix = "remove the '!tag'; scene files contain only plain values, lists and mappings"
    else:
        fix = ("correct the YAML syntax at that position; common causes are inconsistent "
               "indentation, a missing space after ':', or an unclosed bracket or quote")
    where = None if mark is None else f"line {mark.line + 1}, column {mark.column + 1}"
    err = SceneError(fname, f"YAML syntax error: {what}", fix, where=where)
    err.line = None if mark is None else mark.line + 1
    return err


def _index_node(fname: str, node: yaml.Node, path: tuple, index: LineIndex,
                stack: set) -> None:
    """Record the line of every key/item; reject duplicate and non-string keys."""
    index.setdefault(path, node.start_mark.line + 1)
    if id(node) in stack:
        raise SceneError(fname, "uses a recursive alias",
                         "write the scene as plain nested mappings and lists", where=_pos(node),
                         line=node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        stack.add(id(node))
        seen: dict[str, int] = {}
        for key_node, value_node in node.value:
            if key_node.tag == _MERGE_TAG:
                _index_node(fname, value_node, path, index, stack)
                continue
            if not (isinstance(key_node, yaml.ScalarNode) and key_node.tag == _STR_TAG):
                raise SceneError(
                    fname, f"a key ({_one_line(str(getattr(key_node, 'value', '?')))}) "
                    "is not a name",
                    "use plain words as keys, e.g. dx: 0.01 (quote it if it looks like a number)",
                    key=join_path(path) if path else None, where=_pos(key_node),
                    line=key_node.start_mark.line + 1)
            key = key_node.value
            line = key_node.start_mark.line + 1
            if key in seen:
                raise SceneError(
                    fname, f"appears twice (lines {seen[key]} and {line}); YAML would silently "
                    "keep only the last value", "delete one of the two entries",
                    key=join_path(path + (key,)), line=line)
            seen[key] = line
            index[path + (key,)] = line
            _index_node(fname, value_node, path + (key,), index, stack)
        stack.discard(id(node))
    elif isinstance(node, yaml.SequenceNode):
        stack.add(id(node))
        for i, item in enumerate(node.value):
            index[path + (i,)] = item.start_mark.line + 1
            _index_node(fname, item, path + (i,), index, stack)
        stack.discard(id(node))


def _pos(node: yaml.Node) -> str:
    return f"line {node.start_mark.line + 1}, column {node.start_mark.column + 1}"


