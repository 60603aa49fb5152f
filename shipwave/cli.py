"""``shipwave`` command line: one sub-command per stage.

    shipwave run SCENE.yaml --out DIR [--threads N] [--scale S] [--t-end T] [--set key=value ...]
                            [--checkpoint-interval DT]
    shipwave run --restart DIR [--t-end T] [--threads N]   (continue from DIR's last checkpoint)
    mpiexec -n R shipwave run SCENE.yaml --out DIR --threads T   (R slabs along x, T threads each)

Exit codes: 0 completed, 2 bad input (message names file and key), 3 the run
blew up (message names step, time, particles and cause; run.json says so),
130 interrupted (SIGINT/SIGTERM: stopped at a step with a last checkpoint).
"""
import argparse
import sys
from pathlib import Path

from .runner import load_case, report, run_scene, set_threads  # the library this command line wraps


def _parser():
    p = argparse.ArgumentParser(prog="shipwave", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run one scene with the delta-SPH solver")
    r.add_argument("scene", nargs="?", help="scene file (YAML), e.g. config/cases/dam_break_quasi2d.yaml")
    r.add_argument("--out", help="output folder (snapshots, diagnostics.csv, run.json)")
    r.add_argument("--threads", type=int, default=None, help="numba threads (default: all cores)")
    r.add_argument("--scale", type=float, default=1.0, help="multiply dx by S for quick runs (default 1)")
    r.add_argument("--t-end", type=float, default=None, help="override run.t_end [s]")
    r.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override any scene key, e.g. --set numerics.cfl=1.0 (repeatable)")
    r.add_argument("--quiet", action="store_true", help="no progress lines")
    r.add_argument("--checkpoint-interval", type=float, default=None, metavar="DT",
                   help="write a checkpoint every DT simulated seconds into OUT/checkpoints (the last two kept)")
    r.add_argument("--restart", default=None, metavar="DIR",
                   help="continue the run in DIR from its last checkpoint (with --t-end: to a new end time)")
    r.add_argument("--resume", action="store_true",
                   help="with SCENE --out DIR (a workflow's job): continue from DIR's last checkpoint if it is "
                        "one of this scene; otherwise start afresh, removing the snapshots and checkpoints an "
                        "earlier run left in DIR")
    r.add_argument("--force", action="store_true",
                   help="start even if the estimated memory or disk need exceeds this machine's")
    r.set_defaults(func=cmd_run)
    d = sub.add_parser("demo", help="the default demo: a quasi-2D dam break against Martin & Moyce (1952)")
    d.add_argument("--out", default="results/demo", help="output folder (default results/demo)")
    d.add_argument("--scale", type=float, default=1.0, help="multiply dx by S (default 1)")
    d.add_argument("--threads", type=int, default=None)
    d.set_defaults(func=cmd_demo)
    from .hull.cli import add_arguments as _hull_arguments, cmd_hull  # no trimesh import until it runs

    hl = sub.add_parser("hull", help="hull stage: mesh file or built-in body -> surface elements (HDF5) + preview")
    _hull_arguments(hl)
    hl.set_defaults(func=cmd_hull)
    from .campaign import add_stage_parsers  # extract, compare, tables, report, campaign (the pipeline stages)

    add_stage_parsers(sub)
    return p


def _check_out(out):
    p = Path(out)
    for q in (p, *p.parents):
        if q.exists() and not q.is_dir():
            print(f"shipwave: --out {out}: {q} exists and is not a folder. Fix: give a new or existing folder "
                  "for the results, e.g. --out results/myrun.", file=sys.stderr)
            raise SystemExit(2)


def cmd_run(args):
    from solver.parallel import mpi_world_size

    if mpi_world_size() > 1:  # only rank 0 prints; a failure on any rank ends all ranks (MPI_Abort)
        from solver.parallel.launch import mpi_main

        return mpi_main(lambda: _cmd_run(args))
    return _cmd_run(args)


def _usage_error(text):
    print(f"shipwave run: {text}", file=sys.stderr)
    raise SystemExit(2)


def _cmd_run(args):
    set_threads(args.threads)
    dt_ck = args.checkpoint_interval
    if dt_ck is not None and not (dt_ck > 0 and dt_ck < float("inf")):
        _usage_error(f"--checkpoint-interval {dt_ck:g} is not a time: give simulated seconds > 0, e.g. "
                     "--checkpoint-interval 0.5.")
    from .config.budget import enforce_budget  # --out writable; memory and disk (exit 2 unless --force)

    if args.restart is not None:
        if args.resume or args.scene is not None or args.set or args.scale != 1.0 or args.out not in (None, args.restart):
            _usage_error("--restart DIR continues the run in DIR with its own scene, scale and overrides: "
                         "give no SCENE, --scale, --set or other --out (only --t-end, --threads, "
                         "--checkpoint-interval, --quiet).")
        from .config import SceneError
        from .restart import load_restart

        try:
            cfg, checkpoint, extra = load_restart(args.restart, args.t_end,
                                                  warn=lambda m: print(m, file=sys.stderr, flush=True))
        except SceneError as exc:
            print(f"shipwave: {exc}", file=sys.stderr)
            raise SystemExit(2)
        if dt_ck is None:
            dt_ck = checkpoint[3]["checkpoint_interval"]
        enforce_budget(cfg, args.restart, force=args.force)
        rec = run_scene(cfg, args.restart, quiet=args.quiet, checkpoint_interval=dt_ck, resume=(checkpoint, extra))
        return report(rec, args.restart)
    if args.scene is None or args.out is None:
        _usage_error("give a scene file and an output folder (shipwave run SCENE.yaml --out DIR), or "
                     "--restart DIR to continue a run.")
    _check_out(args.out)
    cfg = load_case(args.scene, args.scale, args.t_end, args.set)
    enforce_budget(cfg, args.out, force=args.force)
    resume = None
    from solver.checkpoint import checkpoint_paths

    if args.resume:
        from .restart import resume_or_clear

        resume = resume_or_clear(cfg, args.out, warn=lambda m: print(m, file=sys.stderr, flush=True))
    rec = run_scene(cfg, args.out, quiet=args.quiet, checkpoint_interval=dt_ck, resume=resume)
    return report(rec, args.out)


def cmd_demo(args):
    from .demo import run_demo

    set_threads(args.threads)
    return run_demo(Path(args.out), scale=args.scale)


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
