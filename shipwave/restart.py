"""Restarting a run from its last checkpoint (``shipwave run --restart DIR``).

A checkpoint (:mod:`solver.checkpoint`) holds the solver's state; this module adds what the
scene layer needs: the scene file, scale and overrides the run was loaded with (stored in every
checkpoint as ``scene``), a digest of the effective configuration so a scene file edited since
the run started is refused rather than continued with other physics, and the run record's
entries that only the start wrote (packing, relaxation).
"""
from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

from .config import SceneError, load_scene


def config_digest(cfg) -> str:
    """SHA-256 of the effective scene (dx scaled, defaults filled) without ``run.t_end``, which a
    restart may change."""
    d = cfg.to_dict(provenance=False)
    d["run"] = {k: v for k, v in d["run"].items() if k != "t_end"}
    return hashlib.sha256(json.dumps(d, sort_keys=True, default=str).encode()).hexdigest()


#: run-record entries only the start of a run writes; a checkpoint carries them to the restarted record
START_RECORD = ("scene_file", "packing", "relaxation", "restarts")


def run_info(cfg, record: dict) -> dict:
    """What a checkpoint stores for :func:`load_restart` (JSON-able): the scene as loaded and the
    start-only entries of the run record ``record`` (they survive a deleted run.json)."""
    return {"scene": {"source": str(Path(cfg.source).resolve()), "scale": cfg.scale,
                      "overrides": {k: v for k, v in cfg.overrides}},
            "config_digest": config_digest(cfg),
            "start_record": {k: record[k] for k in START_RECORD if k in record}}


def load_restart(out_dir, t_end=None, warn=print, cfg=None):
    """``(cfg, checkpoint, extra_record)`` to continue the run in ``out_dir``: the newest usable
    checkpoint, the scene reloaded as the run loaded it (``t_end`` overrides ``run.t_end``), and the
    run record's start-only entries plus the list of restarts.  With ``cfg`` (``shipwave run SCENE
    --resume``) that scene is used and must be the checkpoint's.  Raises :class:`SceneError` naming
    the file and the fix for every reason a restart cannot go on."""
    from solver.checkpoint import CheckpointError, latest_checkpoint

    out = Path(out_dir)
    if not out.is_dir():
        raise SceneError(str(out), "is not a run folder", "give the --out folder of a run started with "
                         "--checkpoint-interval DT", subject="--restart")
    try:
        path, time, step, state, run = latest_checkpoint(out, warn=lambda m: warn(f"shipwave: warning: {m}"))
    except CheckpointError as exc:
        raise SceneError(str(exc.path), exc.problem, exc.fix, subject="Checkpoint") from None
    if cfg is not None:
        if config_digest(cfg) != run.get("config_digest"):
            raise SceneError(str(path), f"is a checkpoint of another scene than {cfg.source} with these options "
                             "(scale, --set)", f"give a new --out folder, or delete {out / 'checkpoints'} to start "
                             "this run afresh there", subject="Checkpoint")
        return _continue(cfg, out, path, time, step, state, run)
    scene = run.get("scene") or {}
    source = scene.get("source")
    if not source or not Path(source).is_file():
        raise SceneError(str(path), f"names the scene file {source!r}, which is not there any more",
                         "put the scene file back where the run read it, or re-run the case", subject="Checkpoint")
    overrides = dict(scene.get("overrides") or {})
    if t_end is not None:
        overrides["run.t_end"] = t_end
    cfg = load_scene(source, scale=scene.get("scale", 1.0), overrides=overrides)
    if config_digest(cfg) != run.get("config_digest"):
        raise SceneError(source, "differs from the scene this run was started with (the file was edited "
                         "since, or the shipwave version fills other defaults)",
                         f"restore the scene file as it was, or re-run the case without --restart "
                         f"(the run folder {out} keeps its checkpoints)")
    return _continue(cfg, out, path, time, step, state, run)


def _continue(cfg, out, path, time, step, state, run):
    if not cfg.run.t_end > time * (1 + 1e-12) and not math.isclose(cfg.run.t_end, time):
        raise SceneError(str(path), f"was taken at t = {time:g} s, after the end time t_end = {cfg.run.t_end:g} s",
                         "give a later --t-end to continue the run", subject="Checkpoint")
    extra = {"scene_file": str(cfg.source), "scene_config": cfg.to_dict(), **run.get("start_record", {})}
    extra["restarts"] = list(extra.get("restarts", [])) + [{"checkpoint": path.name, "time": time, "step": step}]
    return cfg, (time, step, state, run), extra


def resume_or_clear(cfg, out_dir, warn=print):
    """``shipwave run SCENE --out DIR --resume``: ``(checkpoint, extra_record)`` to continue from DIR's
    newest usable checkpoint of this scene, or None after removing what an earlier run left in DIR
    (its snapshots and checkpoints; the new run's snapshot index must list only its own) when DIR
    holds none -- no checkpoint, only damaged ones, or those of another scene or options."""
    import shutil

    from solver.checkpoint import checkpoint_paths

    out = Path(out_dir)
    if checkpoint_paths(out):
        try:
            _, checkpoint, extra = load_restart(out, warn=warn, cfg=cfg)
            return checkpoint, extra
        except SceneError as exc:
            warn(f"shipwave: starting afresh in {out}: its checkpoints cannot be continued ({exc})")
    for sub in ("snapshots", "checkpoints"):
        shutil.rmtree(out / sub, ignore_errors=True)
    return None
