"""shipwave: the campaign toolkit around the delta-SPH solver (config -> scenes, stage CLIs, products).

``shipwave.run`` does from Python what ``shipwave run`` does on the command line::

    import shipwave
    rec = shipwave.run("config/cases/dam_break_quasi2d.yaml", out="results/db", scale=2, t_end=0.3)
"""
__version__ = "0.1.0"


def run(scene, out, scale=1.0, t_end=None, threads=None, overrides=None, checkpoint_interval=None,
        quiet=True, force=False):
    """Run a scene file as ``shipwave run SCENE --out OUT`` does -- budget check, packing, relaxation,
    probes, checkpoints and every output file -- and return the run record (run.json's content).

    ``overrides`` maps dotted keys to values (``{"numerics.cfl": 1.0}``, as ``--set``); ``threads`` sets
    numba's thread count; ``checkpoint_interval`` [s] as ``--checkpoint-interval``.  Bad input raises
    ``SystemExit(2)`` after printing the one-paragraph message, as the command line does."""
    from pathlib import Path

    from .config.budget import enforce_budget
    from .runner import load_case, run_scene, set_threads

    set_threads(threads)
    cfg = load_case(scene, scale, t_end, overrides=overrides)
    enforce_budget(cfg, out, force=force)
    return run_scene(cfg, Path(out), quiet=quiet, checkpoint_interval=checkpoint_interval)
