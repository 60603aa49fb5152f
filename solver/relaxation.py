"""Damped relaxation of the initial particles at rest, before t = 0 (docs/validation.md, submerged box).

A cubic-lattice start is not an equilibrium next to boundary-integral walls: the wall term uses
the continuous ∇γ, the fluid term the discrete Σ_j ∇W_ij V_j, and with the (p_i + p_j) form their
mismatch ε_i leaves a spurious acceleration 2 p_i ε_i / (ρ_i γ_i) (about 0.5 g next to the box of
``config/cases/hydrostatic_box.yaml``).  The first layers then move by a few hundredths of dx to
where the sums balance, and that sudden shift rings the water column's acoustic mode, which δ and
α damp only slowly.  Relaxation lets the particles find that equilibrium with every term of the
scene on, under a strong velocity damping applied after each RK4 step:

    u  <-  u · exp(−Δt / τ)

(operator splitting of du/dt = a − u/τ: unconditionally stable, and it leaves the positions the
forces chose).  An oscillation of angular frequency ω decays at the rate 1/(2τ) when ωτ > 1/2 and at
ω²τ below that; τ of a few h/c0 therefore kills the acoustic modes in a few τ while the particles
still creep to their balance (the stiffness of the lattice, ~c0²/dx², is far above 1/τ²).  The
relaxed particles become the scene's initial state; the time of the run starts at 0 from them.
"""
import dataclasses
import math
import time as wallclock

import numpy as np


#: default damping time in units of h/c0: about 7 steps at CFL 1.5, which overdamps the acoustic modes
#: of a column a few tens of h deep
DAMPING_TIME_H_OVER_C0 = 10.0


def default_damping_time(scene) -> float:
    """tau = 10 h/c0 [s] (:data:`DAMPING_TIME_H_OVER_C0`)."""
    return DAMPING_TIME_H_OVER_C0 * scene.h / scene.eos.c0


def damp_velocities(v: np.ndarray, dt: float, damping_time: float) -> None:
    """u <- u exp(-dt/τ) in place (dt, τ in s)."""
    v *= math.exp(-dt / damping_time)


def relax(scene, duration: float, damping_time: float = None, progress=None):
    """Advance ``scene`` at rest for ``duration`` [s] with the velocity damping of time ``damping_time`` [s]
    (None: :func:`default_damping_time`).

    Returns ``(relaxed_scene, record)``: the scene with the relaxed particles as its fluid (same ids,
    masses; positions, velocities and densities after relaxation) and a JSON-able record (duration,
    damping time, steps, wall time, kinetic energy at the start of relaxation's decay and at its end,
    the largest displacement, the safeguard count).  ``progress(step, t)`` is called after each step
    when given.  A blow-up during relaxation raises :class:`solver.guard.BlowUpError` like a run.
    """
    from .simulation import Simulation

    if damping_time is None:
        damping_time = default_damping_time(scene)
    if not (duration > 0.0 and damping_time > 0.0):
        raise ValueError(f"relaxation needs duration > 0 and damping_time > 0 (got {duration}, {damping_time})")
    sim = Simulation(scene, t_end=duration, out_dir=None, progress_interval_s=0)
    t_wall = wallclock.perf_counter()
    ke_peak = 0.0
    while sim.time < duration * (1.0 - 1e-12):
        dt = sim.advance(dt_max=duration - sim.time)
        ke_peak = max(ke_peak, _kinetic(sim.fluid))
        damp_velocities(sim.fluid.v, dt, damping_time)
        sim._check()
        if progress is not None:
            progress(sim.step, sim.time)
    relaxed = sim.fluid.copy()  # re-sorted by cell: compare with the start particle by particle through the ids
    before, after = np.argsort(scene.fluid.id), np.argsort(relaxed.id)
    shift = np.linalg.norm(relaxed.x[after] - scene.fluid.x[before], axis=1)
    record = {
        "duration_s": float(duration),
        "damping_time_s": float(damping_time),
        "steps": int(sim.step),
        "wall_time_s": wallclock.perf_counter() - t_wall,
        "kinetic_energy_peak_J": ke_peak,
        "kinetic_energy_end_J": _kinetic(relaxed),
        "max_speed_end": float(np.sqrt(np.einsum("ij,ij->i", relaxed.v, relaxed.v).max())),
        "max_shift_over_dx": float(shift.max() / scene.dx),
        "mean_shift_over_dx": float(shift.mean() / scene.dx),
        "wall_corrections": int(sim.wall_corrections),
    }
    return dataclasses.replace(scene, fluid=relaxed), record


def _kinetic(fluid) -> float:
    return 0.5 * float(np.dot(fluid.m, np.einsum("ij,ij->i", fluid.v, fluid.v)))
