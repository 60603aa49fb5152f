"""Reference data files and the column-mapping files (``config/reference/*.yaml``).

Formats: ``whitespace`` (numbers separated by blanks), ``csv`` (commas,
optional quotes) and ``csv_decimal_comma`` (quoted fields with decimal
commas, as the SPHERIC distribution); empty fields are ignored.  The last
header line holds the column labels: each mapped column's
``label_in_file`` is checked against it, so a file with another column
layout stops with an error instead of being scored against the wrong gauge.
"""
import csv
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np


class ReferenceError(ValueError):
    """A reference or mapping file that cannot be used (the message names the file, key and fix)."""


_LABEL = re.compile(r"#?\s*([^\s(,]+(?:\s*\([^)]*\))?)")


def header_labels(line, fmt):
    """Column labels of a header line: ``Time (s) P1 (Pa)`` -> ['Time (s)', 'P1 (Pa)']."""
    line = line.strip().lstrip("#").strip()
    if fmt == "whitespace":
        return [m.group(1).strip() for m in _LABEL.finditer(line)]
    return [c.strip().strip('"').strip() for c in next(csv.reader([line]))]


def read_table(path, fmt="whitespace", header_lines=1):
    """(labels, data) of a reference table; ``data`` is (rows, columns) float with NaN for empty fields."""
    path = Path(path)
    if not path.is_file():
        raise ReferenceError(f"{path}: reference data file not found. Fix: check reference.file in the mapping "
                             "(paths are relative to the mapping file).")
    with open(path, encoding="utf-8", errors="replace") as fh:
        lines = fh.read().splitlines()
    labels = header_labels(lines[header_lines - 1], fmt) if header_lines > 0 else []
    rows = []
    for n, line in enumerate(lines[header_lines:], start=header_lines + 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        if fmt == "whitespace":
            fields = line.split()
        else:
            fields = next(csv.reader([line]))
            if fmt == "csv_decimal_comma":
                fields = [f.replace(",", ".") for f in fields]
        try:
            rows.append([float(f) if f.strip() else np.nan for f in fields])
        except ValueError:
            raise ReferenceError(f"{path}, line {n}: not numeric ({line[:60]!r}). Fix: set reference.format "
                                 "(whitespace | csv | csv_decimal_comma) and reference.header_lines.") from None
    width = max(len(r) for r in rows)
    data = np.full((len(rows), width), np.nan)
    for i, r in enumerate(rows):
        data[i, :len(r)] = r
    if fmt != "whitespace" and labels and len(labels) == width:
        keep = [i for i, lab in enumerate(labels) if lab]  # the empty spacer column of the SPHERIC csv
        labels, data = [labels[i] for i in keep], data[:, keep]
    return labels, data


@dataclass
class Gauge:
    column: int
    label: str
    quantity: str
    unit: str
    position: tuple


@dataclass
class Mapping:
    path: Path
    name: str
    file: Path
    fmt: str
    header_lines: int
    time_column: int
    gauges: list
    tolerance: float
    arrival_threshold: dict
    simulated_probes: dict
    citation: str = ""
    dry_value: dict = None  # quantity -> value standing for a simulated NaN (no water at a wave gauge)

    def load(self):
        """(time, {gauge index: values}) of the reference file, after checking the labels."""
        labels, data = read_table(self.file, self.fmt, self.header_lines)
        for g in self.gauges:
            if g.column >= data.shape[1]:
                raise ReferenceError(f"{self.path}: gauges column {g.column} ({g.label!r}) is beyond the "
                                     f"{data.shape[1]} columns of {self.file}. Fix: correct the column index.")
            if labels and g.label and (g.column >= len(labels) or labels[g.column] != g.label):
                found = labels[g.column] if g.column < len(labels) else None
                raise ReferenceError(f"{self.path}: column {g.column} of {self.file} is labelled {found!r}, the "
                                     f"mapping says {g.label!r}. Fix: the file layout differs from the mapping; "
                                     "identify the gauge by its position and correct column/label_in_file.")
        return data[:, self.time_column], {i: data[:, g.column] for i, g in enumerate(self.gauges)}


def _need(d, key, where, path, kind=None):
    if key not in d:
        raise ReferenceError(f"{path}: key {where}{key} is missing. Fix: add it (see the comment block of "
                             "config/reference/spheric_test2.yaml).")
    v = d[key]
    if kind is not None and not isinstance(v, kind):
        raise ReferenceError(f"{path}: key {where}{key} = {v!r} has the wrong type (expected "
                             f"{getattr(kind, '__name__', kind)}). Fix: correct the value.")
    return v


def load_mapping(path) -> Mapping:
    """Read and check a mapping file (one clear error per problem)."""
    import yaml

    path = Path(path)
    try:
        doc = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise ReferenceError(f"{path}: mapping file not found. Fix: give a file under config/reference/.") from None
    except yaml.YAMLError as exc:
        raise ReferenceError(f"{path}: not valid YAML ({str(exc).splitlines()[0]}). Fix the syntax.") from None
    if not isinstance(doc, dict):
        raise ReferenceError(f"{path}: expected a mapping with keys reference, gauges. Fix: see "
                             "config/reference/spheric_test2.yaml.")
    ref = _need(doc, "reference", "", path, dict)
    fmt = ref.get("format", "whitespace")
    if fmt not in ("whitespace", "csv", "csv_decimal_comma"):
        raise ReferenceError(f"{path}: key reference.format = {fmt!r}. Fix: use whitespace, csv or csv_decimal_comma.")
    gauges = []
    for k, g in enumerate(_need(doc, "gauges", "", path, list)):
        where = f"gauges[{k}]."
        pos = _need(g, "position_m", where, path, list)
        if len(pos) not in (2, 3) or not all(isinstance(p, (int, float)) for p in pos):
            raise ReferenceError(f"{path}: key {where}position_m = {pos!r}. Fix: give [x, y] or [x, y, z] in metres.")
        gauges.append(Gauge(int(_need(g, "column", where, path, int)), str(g.get("label_in_file", "")),
                            str(_need(g, "quantity", where, path, str)), str(_need(g, "unit", where, path, str)),
                            tuple(float(p) for p in pos)))
    sim = doc.get("simulated_probes") or {}
    return Mapping(path, str(doc.get("name", path.stem)), (path.parent / _need(ref, "file", "reference.", path, str)),
                   fmt, int(ref.get("header_lines", 1)), int(ref.get("time_column", 0)), gauges,
                   float(doc.get("position_tolerance_m", 0.01)), dict(doc.get("arrival_threshold") or {}),
                   {str(k): tuple(float(c) for c in v) for k, v in sim.items()}, str(ref.get("citation", "")),
                   {str(k): float(v) for k, v in (doc.get("dry_value") or {}).items()})
