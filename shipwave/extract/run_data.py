"""A finished run folder as the extraction sees it: run.json, snapshot list, particle volumes.

Particle volumes are :math:`V_j = m_j/\\rho_j`.  Snapshots hold no mass; the
solver's masses are constant and set at t = 0 as :math:`m = \\rho(t{=}0)\\,\\Delta x^3`
(``solver.particles.hydrostatic_block``), so they are recovered, by particle
id, from the t = 0 snapshot.  A snapshot with a ``mass`` field (e.g. from
inflow buffers that create particles) is used as it is; ids without a t = 0
record get :math:`\\rho_0\\Delta x^3`.
"""
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from solver.io import read_snapshot
from solver.io.snapshot import SnapshotError, snapshot_info

_SNAP = re.compile(r"^particles_(\d+)\.h5$")


class RunDataError(ValueError):
    """A run folder that cannot be extracted (message names the file and the fix)."""


@dataclass
class RunData:
    path: Path
    record: dict
    snapshots: list  # [(time, path)] sorted by time
    dx: float
    h: float
    rho0: float
    kernel: str
    scene_config: dict
    _mass_by_id: dict = None
    _bodies: tuple = None

    def bodies(self):
        """``(SurfaceElements, {name: hydrostatics})`` of the run's bodies (``bodies.h5``), or None for a
        scene without bodies; raises :class:`RunDataError` when the scene has bodies but the file is missing
        or unreadable (the surface next to them would be biased without their images)."""
        if not self.scene_config.get("bodies"):
            return None
        if self._bodies is not None:  # read once: load_run checks it, extract and the resistance use it
            return self._bodies
        from shipwave.bodies import read_bodies

        path = self.path / "bodies.h5"
        if not path.is_file():
            raise RunDataError(f"{path}: missing, but the scene has bodies; the extraction needs their surface "
                               "elements. Fix: re-run the case with the current 'shipwave run' (it writes bodies.h5).")
        try:
            self._bodies = read_bodies(path)
            return self._bodies
        except ValueError as exc:
            raise RunDataError(f"{exc}. Fix: re-run the case with the current 'shipwave run'.") from None

    @property
    def name(self) -> str:
        return self.record.get("scene", {}).get("name", self.path.name)

    def volumes(self, snap: dict) -> np.ndarray:
        """V = m / rho of the particles of one snapshot (dict from ``read_snapshot``)."""
        if "mass" in snap:
            return snap["mass"] / snap["density"]
        if self._mass_by_id is None:
            first = read_snapshot(self.snapshots[0][1])
            if abs(first["time"]) > 1e-12:
                m = {}
            else:
                m = dict(zip(first["id"].tolist(), (first["density"] * self.dx**3).tolist()))
            self._mass_by_id = m
        default = self.rho0 * self.dx**3
        mass = np.array([self._mass_by_id.get(i, default) for i in snap["id"].tolist()])
        return mass / snap["density"]


def load_run(run_dir) -> RunData:
    """Read ``run_dir/run.json`` and list its snapshots; raises :class:`RunDataError` with the fix."""
    run_dir = Path(run_dir)
    rj = run_dir / "run.json"
    if not rj.is_file():
        raise RunDataError(f"{rj}: no run record. Fix: give the folder that 'shipwave run --out DIR' wrote.")
    try:
        record = json.loads(rj.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise RunDataError(f"{rj}: not valid JSON ({exc}). Fix: re-run the solver for this folder.") from None
    except OSError as exc:
        raise RunDataError(f"{rj}: cannot be read ({exc.strerror or exc}). Fix: check the folder's permissions.") from None
    if not isinstance(record, dict):
        raise RunDataError(f"{rj}: not a run record (a JSON {type(record).__name__}, not an object). "
                           "Fix: give the folder that 'shipwave run --out DIR' wrote.")
    status = record.get("status")
    if status != "completed":
        raise RunDataError(f"{rj}: status is {status!r}, not 'completed' (error: {record.get('error')}). "
                           "Fix: re-run the case; only completed runs are extracted.")
    scene = record.get("scene") or {}
    if not isinstance(scene, dict):
        scene = {}
    missing = [k for k in ("dx", "h", "rho0", "kernel") if k not in scene]
    if missing or not isinstance(record.get("scene_config"), dict):
        raise RunDataError(f"{rj}: key(s) {', '.join(missing or ['scene_config'])} missing from the record. "
                           "Fix: re-run with the current 'shipwave run'.")
    for k in ("dx", "h", "rho0"):
        v = scene[k]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            raise RunDataError(f"{rj}: scene.{k} is {v!r}, not a positive number. Fix: re-run the case with the "
                               "current 'shipwave run' (the record is damaged).")
    snaps = []
    for p in sorted((run_dir / "snapshots").glob("particles_*.h5")):
        if _SNAP.match(p.name):
            try:  # metadata only: a truncated, foreign or incomplete file stops here, naming it
                snaps.append((snapshot_info(p)[0], p))
            except SnapshotError as exc:
                raise RunDataError(str(exc)) from None
    if not snaps:
        raise RunDataError(f"{run_dir / 'snapshots'}: no particle snapshots. Fix: re-run the case "
                           "(run.snapshot_interval sets how many are written).")
    snaps.sort()
    run = RunData(run_dir, record, snaps, float(scene["dx"]), float(scene["h"]), float(scene["rho0"]),
                  str(scene["kernel"]), record["scene_config"])
    run.bodies()  # a scene with bodies needs its bodies.h5: refuse the run now, before any product is made
    return run
