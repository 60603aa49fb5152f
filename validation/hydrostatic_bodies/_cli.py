"""The arguments every diagnostic of a hydrostatic-body run takes (level.py, wall_profile.py,
near_wall_moment.py): the run folder and the scene's still-water level."""
import argparse
from pathlib import Path


def run_parser(doc: str) -> argparse.ArgumentParser:
    """A parser with ``run_dir`` and ``--design-level`` [m]; the description is ``doc``'s first paragraph."""
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    ap.add_argument("run_dir", type=Path, help="the run's --out folder")
    ap.add_argument("--design-level", type=float, required=True, help="still-water level of the scene [m]")
    return ap
