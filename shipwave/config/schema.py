"""The scene JSON Schema: loading, validation with readable messages, defaults.

The schema lives in ``shipwave/config/scene.schema.yaml`` (package data, so it
works for non-editable installs too) and is read with importlib.resources.
"""
from __future__ import annotations

import copy
import difflib
import functools
import math
from importlib import resources
from typing import Any, Iterator

import jsonschema
import yaml

from .errors import Problem, a_type_name, show, show_plain

__all__ = ["load_schema", "schema_problems", "schema_at", "fill_defaults", "SCHEMA_RESOURCE"]

SCHEMA_RESOURCE = "scene.schema.yaml"

_FLOAT_MAX = 1.7976931348623157e308
_OPS = {"minimum": ">=", "maximum": "<=", "exclusiveMinimum": ">", "exclusiveMaximum": "<"}


@functools.lru_cache(maxsize=1)
def load_schema() -> dict:
    """The parsed scene schema (checked against the draft 2020-12 meta-schema)."""
    text = resources.files("shipwave.config").joinpath(SCHEMA_RESOURCE).read_text("utf-8")
    schema = yaml.safe_load(text)
    jsonschema.Draft202012Validator.check_schema(schema)
    return schema


@functools.lru_cache(maxsize=1)
def _validator() -> jsonschema.Draft202012Validator:
    return jsonschema.Draft202012Validator(load_schema())


def schema_at(path: tuple) -> dict:
    """The (merged, $ref-resolved) sub-schema describing instance ``path``; {} if none."""
    root = load_schema()
    node = _resolve(root, root)
    for part in path:
        if isinstance(part, int):
            node = node.get("items", {})
        else:
            node = node.get("properties", {}).get(part, {})
        node = _resolve(root, node)
    return node


def _resolve(root: dict, node: dict) -> dict:
    while isinstance(node, dict) and "$ref" in node:
        ref = node["$ref"]
        target: Any = root
        for part in ref.lstrip("#/").split("/"):
            target = target[part]
        node = {**target, **{k: v for k, v in node.items() if k != "$ref"}}
    return node if isinstance(node, dict) else {}


def non_finite_problems(data: Any, path: tuple = ()) -> Iterator[Problem]:
    """NaN/inf pass JSON Schema range checks silently, so reject them first."""
    if isinstance(data, float) and not math.isfinite(data):
        yield Problem(path, f"must be a finite number (got {show(data)})", _fix(path))
    elif isinstance(data, int) and not isinstance(data, bool) and abs(data) > _FLOAT_MAX:
        # a whole number beyond 1.8e308 cannot become a float (OverflowError when the scene is built)
        yield Problem(path, f"must be a finite number (got a whole number with {len(str(abs(data)))} digits, "
                      "beyond the largest float 1.8e308)", _fix(path))
    elif isinstance(data, dict):
        for k, v in data.items():
            yield from non_finite_problems(v, path + (k,))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from non_finite_problems(v, path + (i,))


def schema_problems(data: Any) -> list[Problem]:
    """All schema violations (and non-finite numbers) as Problems, unsorted."""
    problems = list(non_finite_problems(data))
    seen: set = set()
    for err in _validator().iter_errors(data):
        key = (tuple(err.absolute_path), err.validator)
        if err.validator in ("required", "additionalProperties"):
            if key in seen:  # one error per missing key, but we already listed them all
                continue
            seen.add(key)
        problems.extend(_translate(err))
    return problems


def _example(path: tuple, sub: dict) -> str:
    if "examples" not in sub or not path:
        return ""
    leaf = path[-1]
    if isinstance(leaf, int):
        return f", e.g. {show_plain(sub['examples'][0])}"
    return f", e.g. {leaf}: {show_plain(sub['examples'][0])}"


def _fix(path: tuple, sub: dict | None = None) -> str:
    sub = schema_at(path) if sub is None else sub
    fix = sub.get("x-fix") or "correct the value (see config/schema/README.md)"
    return fix + _example(path, sub)


def _translate(err: jsonschema.ValidationError) -> list[Problem]:
    path = tuple(err.absolute_path)
    kw, want, got = err.validator, err.validator_value, err.instance
    if kw == "additionalProperties":
        allowed = list(err.schema.get("properties", {}))
        extra = [k for k in got if k not in allowed]
        where = "here" if path else "at the top level"
        out = []
        for bad in extra:
            guess = difflib.get_close_matches(str(bad), allowed, n=1)
            hint = f" (did you mean '{guess[0]}'?)" if guess else ""
            out.append(Problem(path + (bad,), f"unknown key{hint}",
                               f"correct the spelling or remove it; the keys allowed "
                               f"{where} are: {', '.join(allowed)}"))
        return out
    if kw == "required":
        return [Problem(path + (k,), "is required but missing", "add it: " + _fix(path + (k,)))
                for k in want if k not in got]
    return [_translate_value(err, path, kw, want, got)]


def _translate_value(err, path, kw, want, got) -> Problem:
    if kw == "type":
        return _type_problem(path, want, got)
    if kw in _OPS:
        return Problem(path, f"must be {_OPS[kw]} {show(want)} (got {show(got)})", _fix(path))
    if kw == "enum":
        guess = difflib.get_close_matches(str(got), [str(w) for w in want], n=1)
        hint = f" (did you mean '{guess[0]}'?)" if guess else ""
        return Problem(path, f"must be one of {', '.join(map(str, want))} (got {show(got)}){hint}",
                       _fix(path))
    if kw == "pattern":
        return Problem(path, f"contains characters that are not allowed (got {show(got)})",
                       _fix(path))
    if kw in ("minItems", "maxItems"):
        sub = schema_at(path)
        lo, hi = sub.get("minItems"), sub.get("maxItems")
        if lo == hi:
            need = f"exactly {lo} items"
        elif kw == "minItems":
            need = f"at least {want} item{'s' if want != 1 else ''}"
        else:
            need = f"at most {want} items"
        return Problem(path, f"must have {need} (got {len(got)})", _fix(path))
    return Problem(path, err.message, _fix(path))  # pragma: no cover - unused keywords


def _type_problem(path: tuple, want: Any, got: Any) -> Problem:
    wants = [want] if isinstance(want, str) else list(want)
    words = {"number": "a number", "string": "a string", "object": "a mapping",
             "array": "a list", "null": "null", "integer": "an integer", "boolean": "true/false"}
    need = " or ".join(words.get(w, w) for w in wants)
    problem = f"must be {need}, not {a_type_name(got)}"
    if got is not None:
        problem += f" (got {show(got)})"
    fix = _fix(path)
    leaf = path[-1] if path else None
    if "number" in wants and isinstance(got, str) and _parses_as_number(got):
        fix = "remove the quotes so the value is a number" + (
            f", e.g. {leaf}: {got.strip()}" if isinstance(leaf, str) else "")
    elif "number" in wants and isinstance(got, bool):
        fix = "true/false is not accepted as a number here; " + fix
    elif "object" in wants and got is None:
        fix = "give its keys indented below it, or delete the empty key; " + fix
    return Problem(path, problem, fix)


def _parses_as_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def fill_defaults(data: dict) -> dict:
    """A deep copy of (schema-valid) ``data`` with every schema ``default`` filled in."""
    out = copy.deepcopy(data)
    _fill(out, load_schema(), load_schema())
    return out


def _fill(inst: Any, node: dict, root: dict) -> None:
    node = _resolve(root, node)
    if isinstance(inst, dict):
        for key, sub in node.get("properties", {}).items():
            sub = _resolve(root, sub)
            if key not in inst and "default" in sub:
                inst[key] = copy.deepcopy(sub["default"])
            if key in inst:
                _fill(inst[key], sub, root)
    elif isinstance(inst, list) and "items" in node:
        for item in inst:
            _fill(item, node["items"], root)
