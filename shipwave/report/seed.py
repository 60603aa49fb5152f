"""The seed paper's Table I and Table III (values in ``seed_tables.yaml``, transcribed from the paper)."""
from importlib import resources


def seed_tables() -> dict:
    import yaml

    return yaml.safe_load((resources.files("shipwave.report") / "seed_tables.yaml").read_text())
