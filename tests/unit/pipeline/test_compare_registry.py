"""The registry of comparison kinds is what ``shipwave compare`` offers, what the campaign config accepts
and what the workflow's compare jobs call (their command lines parse with the CLI's options)."""
import argparse
import shlex
from pathlib import Path

import pytest
import yaml

from shipwave.campaign import config_problem
from shipwave.cli import _parser
from shipwave.compare.registry import KINDS, ComparisonKind, comparison_kind, job_arguments

REPO = Path(__file__).resolve().parents[3]
SCHEMA = REPO / "config" / "config.schema.yaml"

#: one config entry of each kind, with every option the workflow can pass
ENTRIES = {
    "series": {"kind": "series", "sim": "eta_probes", "mapping": "m.yaml", "targets": {"nrms_height": 0.5}},
    "cut": {"kind": "cut", "y": 0.01, "reference": "cut.csv", "time": 0.5, "format": "whitespace"},
    "field": {"kind": "field", "reference": "map.nc", "time": 1.0, "format": "csv"},
    "front": {"kind": "front", "column_width": 0.1, "z_max": 4.0},
    "hydrostatic": {"kind": "hydrostatic", "depth": 0.2},
    "jet": {"kind": "jet", "window": [4, 5.75]},
    "hull-profile": {"kind": "hull-profile", "fn": 0.316, "body": "hull", "reference": "profile.csv"},
    "resistance": {"kind": "resistance", "fn": 0.316},
    "wave-pattern": {"kind": "wave-pattern", "fn": 0.316, "x_window": [0.0, 0.95], "y_window": [0.12, 0.5]},
}


def _compare_subcommands():
    sub = next(a for a in _parser()._actions if isinstance(a, argparse._SubParsersAction))
    kinds = next(a for a in sub.choices["compare"]._actions if isinstance(a, argparse._SubParsersAction))
    return list(kinds.choices)


def test_every_kind_is_a_complete_entry():
    assert list(ENTRIES) == list(KINDS)
    for name, kind in KINDS.items():
        assert isinstance(kind, ComparisonKind) and kind.name == name
        assert kind.summary and kind.reference
        assert list(kind.products(ENTRIES[name], "results/c/1", str))[0] == "record"


def test_the_command_line_offers_the_registry_kinds():
    assert _compare_subcommands() == list(KINDS)


@pytest.mark.parametrize("name", list(ENTRIES))
def test_a_campaign_job_command_parses_with_the_kind_options(name):
    entry = ENTRIES[name]
    files = comparison_kind(name).products(entry, "results/c/1", lambda p: f"/repo/{p}")
    argv = ["compare", *shlex.split(job_arguments(entry, files, lambda p: f"/repo/{p}")), "--out", "o", "--case", "c"]
    args = _parser().parse_args(argv)
    assert args.kind == name and args.out == "o" and args.case == "c"
    assert args.target == [f"{m}={v}" for m, v in sorted((entry.get("targets") or {}).items())]
    for key in ("x_window", "y_window", "window"):  # a window the entry gives reaches the command
        if key in entry:
            assert getattr(args, key) == entry[key]


def test_an_unknown_kind_names_the_kinds():
    with pytest.raises(ValueError, match="hydrostatics.*hull-profile"):
        comparison_kind("hydrostatics")


def test_the_campaign_config_accepts_exactly_the_registry_kinds():
    cfg = {"cases": {"c": {"scene": "s.yaml", "compare": {n: e for n, e in ENTRIES.items()}}}}
    assert config_problem(cfg, SCHEMA) is None
    cfg["cases"]["c"]["compare"]["x"] = {"kind": "hydrostatics"}
    problem = config_problem(cfg, SCHEMA)
    assert "key cases.c.compare.x.kind: 'hydrostatics' is not one of" in problem
    assert all(repr(k) in problem for k in KINDS)
    # the schema file keeps no list of its own (it would drift from the registry)
    kind = (yaml.safe_load(SCHEMA.read_text())["properties"]["cases"]["additionalProperties"]["properties"]
            ["compare"]["additionalProperties"]["properties"]["kind"])
    assert "enum" not in kind and "registry" in kind["description"]
