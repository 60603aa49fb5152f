"""Running a scene as ``shipwave run`` does, from Python: load, pack, relax, probes, checkpoints, run.

The command line (:mod:`shipwave.cli`) is a thin wrapper around these functions; the demo and the
extract stage use them too::

    from shipwave.runner import load_case, run_scene
    rec = run_scene(load_case("config/cases/dam_break_quasi2d.yaml", 2.0, None, []), "results/db")

Bad input ends with :class:`SystemExit` (code 2; the message is printed first), as on the command line.
"""
import sys
from pathlib import Path


def set_threads(n):
    """numba threads of this process (None: leave numba's default, all cores); exit 2 if impossible."""
    if n is None:
        return
    import numba

    if n < 1 or n > numba.config.NUMBA_NUM_THREADS:
        print(f"shipwave: --threads {n} is not possible here: choose 1..{numba.config.NUMBA_NUM_THREADS} "
              "(set NUMBA_NUM_THREADS before starting to allow more).", file=sys.stderr)
        raise SystemExit(2)
    numba.set_num_threads(n)


def load_case(scene, scale, t_end, sets=(), overrides=None):
    """The scene file with ``--scale``, ``--t-end``, ``--set KEY=VALUE`` items and an ``overrides`` dict
    (dotted key -> value) applied; exit 2 on bad input."""
    from .config import SceneError, load_scene, parse_override

    overrides = dict(overrides or {})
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


    try:
        scene = build_scene(cfg)
    except SceneError as exc:  # problems only the translation can see (bodies, open boundaries)
        print(f"shipwave: {exc}", file=sys.stderr)
        raise SystemExit(2)
    Simulation = time_loop(scene)  # noqa: N806  (serial, open-channel or, under mpiexec, distributed)
    if cfg.particle_shifting is not None and mpi_world_size() > 1:  # its sums have no halo (solver.shifting)
        print(f"shipwave: {cfg.source}: particle_shifting: runs in one process only (its sums hold no other "
              "rank's particles). Fix: run this scene without mpiexec, or remove particle_shifting:. "
              "Nothing was written.", file=sys.stderr)
        raise SystemExit(2)
    extra = {"scene_file": str(cfg.source), "scene_config": cfg.to_dict()}
    if "multi_resolution_layout" in scene.description:  # the two lattices' particle counts and spacings
        # (at the end the bands' boundary writes this entry again with the pair evaluations per band added)
        extra["multi_resolution"] = scene.description["multi_resolution_layout"]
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
    from .restart import run_info

    # every DT simulated seconds, and always a last one when SIGINT or SIGTERM stops the run early
    sim.enable_checkpoints(checkpoint_interval, run_info(cfg, extra))
    if resume is not None:
        sim.resume_from(resume[0])
        if not quiet:
            print(f"shipwave: {cfg.name}: continuing from the checkpoint at t = {sim.time:g} s (step {sim.step})",
                  flush=True)
    try:
        rec = sim.run()
    except OSError as exc:  # the outputs could not even be opened (the loop itself reports later failures)
        print(f"shipwave: {out}: the run's output files could not be written: {exc.strerror or exc}"
              f"{f' ({exc.filename})' if getattr(exc, 'filename', None) else ''}. Fix: free disk space, "
              "or give --out on another disk or a folder you can write.", file=sys.stderr)
        raise SystemExit(3)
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


def report(rec, out):
    """Print a run's outcome; returns the exit code (0 completed, 3 blew up, 130 interrupted)."""
    if rec["status"] == "completed":
        print(f"shipwave: completed {rec['steps']} steps in {rec['wall_time_s']:.1f} s; results in {out} "
              f"(open {Path(out) / 'particles.xdmf'} in ParaView)")
        return 0
    print(f"shipwave: run {rec['status']}: {rec['error']} (details in {Path(out) / 'run.json'})", file=sys.stderr)
    return 3 if rec["status"] == "failed" else 130
