"""``shipwave`` command line: one sub-command per stage.

    shipwave run SCENE.yaml --out DIR [--threads N] [--scale S] [--t-end T] [--set key=value ...]
                            [--checkpoint-interval DT]
    shipwave run --restart DIR [--t-end T] [--threads N]   (continue from DIR's last checkpoint)
    mpiexec -n R shipwave run SCENE.yaml --out DIR --threads T   (R slabs along x, T threads each)

Exit codes: 0 completed, 2 bad input (message names file and key), 3 the run
blew up (message names step, time, particles and cause; run.json says so),
130 interrupted.
"""
import argparse
import sys
from pathlib import Path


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


def _set_threads(n):
    if n is None:
        return
    import numba

    if n < 1 or n > numba.config.NUMBA_NUM_THREADS:
        print(f"shipwave: --threads {n} is not possible here: choose 1..{numba.config.NUMBA_NUM_THREADS} "
              "(set NUMBA_NUM_THREADS before starting to allow more).", file=sys.stderr)
        raise SystemExit(2)
    numba.set_num_threads(n)


def _load(scene, scale, t_end, sets):
    from .config import SceneError, load_scene, parse_override

    overrides = {}
    try:
        for s in sets:
            k, v = parse_override(s)
            overrides[k] = v
        if t_end is not None:
            overrides["run.t_end"] = t_end
        return load_scene(scene, scale=scale, overrides=overrides)
    except SceneError as exc:
        print(f"shipwave: {exc}", file=sys.stderr)
        raise SystemExit(2)


def run_scene(cfg, out, quiet=False, checkpoint_interval=None, resume=None):
    """Run a loaded scene configuration; returns the run record.

    ``checkpoint_interval`` [s]: write checkpoints at that simulated interval (:mod:`solver.checkpoint`);
    ``resume``: ``(checkpoint, extra_record)`` of :func:`shipwave.restart.load_restart` -- continue
    from the checkpoint (no packing or relaxation: its state is the packed, relaxed one)."""
    from solver.parallel import mpi_world_size
    from solver.parallel.launch import time_loop

    from .config import SceneError
    from .scenes import build_scene

    if (checkpoint_interval is not None or resume is not None) and mpi_world_size() > 1:
        print(f"shipwave: {cfg.source}: checkpoints and restarts run serially only (one process, numba "
              "threads); under mpiexec they are not written yet. Fix: run without --checkpoint-interval and "
              "--restart under mpiexec, or run the case in one process with --threads N.", file=sys.stderr)
        raise SystemExit(2)
    try:
        scene = build_scene(cfg)
    except SceneError as exc:  # problems only the translation can see (bodies, open boundaries)
        print(f"shipwave: {exc}", file=sys.stderr)
        raise SystemExit(2)
    Simulation = time_loop(scene)  # noqa: N806  (serial, open-channel or, under mpiexec, distributed)
    extra = {"scene_file": str(cfg.source), "scene_config": cfg.to_dict()}
    if resume is not None:
        extra = resume[1]
    elif cfg.packing is not None:  # particles moved to balance the bodies' wall term (under MPI: every rank alike)
        from .packing import pack_scene

        scene, extra["packing"] = pack_scene(scene, cfg, quiet)
    if cfg.relaxation is not None and resume is None:  # damped settling at rest before t = 0 (under MPI: on every rank alike)
        scene, extra["relaxation"] = _relax(scene, cfg, quiet)
    sim = Simulation(
        scene,
        t_end=cfg.run.t_end,
        out_dir=Path(out),
        snapshot_interval=cfg.run.snapshot_interval,
        diagnostics_interval=cfg.run.diagnostics_interval,
        progress_interval_s=0 if quiet else cfg.run.progress_interval_s,
        extra_record=extra,
    )
    if not quiet:
        print(f"shipwave: {cfg.name}: {scene.fluid.n} fluid particles, dx = {scene.dx:g} m, "
              f"h = {scene.h:g} m, c0 = {scene.eos.c0:.4g} m/s, t_end = {cfg.run.t_end:g} s -> {out}", flush=True)
    if scene.bodies is not None and getattr(sim, "root", True) and resume is None:  # the elements, for extract
        from .bodies import write_bodies

        Path(out).mkdir(parents=True, exist_ok=True)
        write_bodies(Path(out) / "bodies.h5", cfg)
    probes = None
    if cfg.probes:  # in-run wave gauges and pressure sensors -> probes.csv
        from .extract.images import walls_from_scene
        from .probes import ProbeRecorder

        probes = ProbeRecorder(cfg.probes, Path(out) / "probes.csv", walls_from_scene(cfg.to_dict()), scene.dx)
        sim.add_callback(probes, cfg.run.diagnostics_interval)
    if checkpoint_interval is not None:
        from .restart import run_info

        sim.enable_checkpoints(checkpoint_interval, run_info(cfg, extra))
    if resume is not None:
        sim.resume_from(resume[0])
        if not quiet:
            print(f"shipwave: {cfg.name}: continuing from the checkpoint at t = {sim.time:g} s (step {sim.step})",
                  flush=True)
    rec = sim.run()
    if probes is not None and getattr(sim, "root", True):  # under mpiexec only rank 0 holds the samples
        probes.finish()
    return rec


#: largest particle shift during relaxation [dx] above which the run warns that the start was not at rest
RELAX_SHIFT_WARN = 0.5


def _relax(scene, cfg, quiet):
    """The scene with its particles relaxed at rest (``relaxation:``; solver.relaxation)."""
    from solver import BlowUpError
    from solver.relaxation import default_damping_time, relax

    rx = cfg.relaxation
    tau = rx.damping_time if rx.damping_time is not None else default_damping_time(scene)
    if not quiet:
        print(f"shipwave: {cfg.name}: relaxing the initial particles at rest for {rx.duration:g} s "
              f"(velocity damping time {tau:.3g} s)", flush=True)
    try:
        scene, record = relax(scene, rx.duration, tau)
    except BlowUpError as exc:
        print(f"shipwave: {cfg.source}: the relaxation before t = 0 (key 'relaxation') failed: {exc} "
              "Nothing was written.", file=sys.stderr)
        raise SystemExit(3)
    if not quiet:
        print(f"shipwave: relaxed in {record['steps']} steps ({record['wall_time_s']:.1f} s): particles moved "
              f"up to {record['max_shift_over_dx']:.3f} dx, kinetic energy {record['kinetic_energy_peak_J']:.3g} J "
              f"(peak) -> {record['kinetic_energy_end_J']:.3g} J", flush=True)
    if record["max_shift_over_dx"] > RELAX_SHIFT_WARN:
        # settling moves particles by a few hundredths of dx; more means the start was not at rest
        print(f"shipwave: warning: {cfg.source}: the relaxation (key 'relaxation') moved particles by up to "
              f"{record['max_shift_over_dx']:.2f} dx: the initial state was not near a balance of forces (a fluid "
              "not at rest, or a body the layout does not fit), so the run starts from a changed state. Fix: "
              "relax only still water, check the layout next to the bodies, or remove relaxation:.",
              file=sys.stderr, flush=True)
    return scene, record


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
    _set_threads(args.threads)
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
        return _report(rec, args.restart)
    if args.scene is None or args.out is None:
        _usage_error("give a scene file and an output folder (shipwave run SCENE.yaml --out DIR), or "
                     "--restart DIR to continue a run.")
    _check_out(args.out)
    cfg = _load(args.scene, args.scale, args.t_end, args.set)
    enforce_budget(cfg, args.out, force=args.force)
    resume = None
    from solver.checkpoint import checkpoint_paths

    if args.resume:
        from .restart import resume_or_clear

        resume = resume_or_clear(cfg, args.out, warn=lambda m: print(m, file=sys.stderr, flush=True))
    rec = run_scene(cfg, args.out, quiet=args.quiet, checkpoint_interval=dt_ck, resume=resume)
    return _report(rec, args.out)


def _report(rec, out):
    if rec["status"] == "completed":
        print(f"shipwave: completed {rec['steps']} steps in {rec['wall_time_s']:.1f} s; results in {out} "
              f"(open {Path(out) / 'particles.xdmf'} in ParaView)")
        return 0
    print(f"shipwave: run {rec['status']}: {rec['error']} (details in {Path(out) / 'run.json'})", file=sys.stderr)
    return 3 if rec["status"] == "failed" else 130


def cmd_demo(args):
    from .demo import run_demo

    _set_threads(args.threads)
    return run_demo(Path(args.out), scale=args.scale)


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
