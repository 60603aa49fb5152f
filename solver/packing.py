r"""Particle packing next to boundary-integral bodies, before t = 0 (Colagrossi et al. 2012).

A cubic lattice cut by a curved body is not a discrete equilibrium of the boundary-integral wall: the
fluid sum and the wall term of the renormalised gradient of a *constant* field do not cancel,

.. math:: \boldsymbol\varepsilon_i=\frac{1}{\gamma_i}\Big[\sum_j\nabla_iW_{ij}V_j+\sum_sW_{is}S_s\mathbf n_s\Big]\neq0,

and with the seed's (p_i + p_j) pressure form that mismatch is a force 2 p_i ε_i/ρ_i.  The run then moves
the first particle layers until it is balanced by a pressure defect; next to a surface-piercing hull that
defect lives in the first layer (within dx of the hull) and leaves its wall pressures about 2 % below
ρ0 g d at dx = T/6 long after the start (docs/validation.md, Wigley section, "Packing").

Packing moves the particles, at rest and without gravity, down the mismatch until it vanishes, in the
spirit of the particle packing algorithm of Colagrossi, Bouscasse, Antuono & Marrone, *Comput. Phys.
Commun.* 183 (2012) 1641: the scene's own right-hand side is evaluated with a uniform background pressure
:math:`p_b` (so it returns :math:`\mathbf a_i=-2p_b\boldsymbol\varepsilon_i/\rho_b`), and each iteration
moves the movable particles by

.. math:: \delta\mathbf x_i=-\kappa\,h^2\,\boldsymbol\varepsilon_i,\qquad |\delta\mathbf x_i|\le s_{\max}\,dx,

a damped gradient flow (no velocities, no ringing).  κ = 0.3 is well inside the stability limit of the
lattice stiffness (the mismatch of a particle displaced by δ is about δ/h²).  Only particles the caller
marks movable move; the others keep their places and act as neighbours.

A free surface has no neighbours above it, so the background pressure would push the water out
through it.  Given the still-water level, packing closes the surface by a mirror plane there: the top
particles see their images as a complete support (as next to a mirror wall), and the bodies are cut at
the level and mirrored with it (the images of their wet elements, not their dry parts), so a
surface-piercing hull is packed up to the waterline.  Without a level the caller must keep the
particles within a kernel support of any free surface fixed.
The no-penetration safeguard of the bodies runs after each iteration.  It tests each element's square
footprint, and the equal-area squares of a mesh do not tile its surface (between two rectangular
elements, around a triangle's corners), so a particle can pass into a body between two footprints.  After
the safeguard the moved particles are therefore tested by the winding number of the closed bodies, and a
particle found inside returns to where it was before the iteration: packing never puts a particle inside a
body.  A moved particle keeps the
hydrostatic relation of its density, ρ ← ρ + ρ0 g·δx / c0² (linear EOS), so the packed state starts as
still water.
"""
import dataclasses
import time as wallclock

import numpy as np

from .boundaries import MirrorWalls, SurfaceElements, WallPlane
from .terms.gravity import Gravity

STEP = 0.3          #: κ, iteration step in units of h² times the mismatch
MAX_STEP = 0.05     #: s_max, largest move per iteration [dx]
BACKGROUND = 1e-3   #: p_b / (ρ0 c0²): the background pressure (the mismatch does not depend on it)


def mismatch(scene, x, m, rhs=None, surface_level=None):
    r"""Gradient mismatch :math:`\boldsymbol\varepsilon_i` [1/m] of every fluid particle at positions ``x``
    (the scene's walls and bodies, a uniform density; the module docstring).  ``rhs``: a right-hand side
    of :func:`packing_scene` to reuse; else one is built, with the surface closed at ``surface_level``
    [m] when given."""
    rhs = packing_scene(scene, surface_level).build_rhs() if rhs is None else rhs
    n = x.shape[0]
    rho_b = scene.eos.rho0 * (1.0 + BACKGROUND)
    p_b = scene.eos.rho0 * scene.eos.c0 ** 2 * BACKGROUND
    v = np.zeros_like(x)
    rho = np.full(n, rho_b)
    drho, acc = np.zeros(n), np.zeros_like(x)
    rhs.rebuild(x, v, rho, m)
    rhs(x, v, rho, m, drho, acc)
    return -acc * (rho_b / (2.0 * p_b))


def packing_scene(scene, surface_level=None):
    """The scene without gravity (no gravity term, mirror walls that extrapolate nothing) and with the
    symmetric pressure form next to bodies (the difference form has no force for a uniform pressure).
    With ``surface_level`` [m] (gravity along -z): a mirror plane z = level closes the free surface and
    the bodies keep only their elements below it (module docstring)."""
    planes = [] if scene.walls is None else list(scene.walls.planes)
    bodies = scene.bodies
    if surface_level is not None:
        planes.append(WallPlane.of("z", "max", float(surface_level)))
        wet = bodies.centroid[:, 2] < surface_level
        bodies = SurfaceElements(bodies.centroid[wet], bodies.area[wet], bodies.normal[wet], bodies.body[wet],
                                 list(bodies.body_names), list(bodies.closed))
    walls = MirrorWalls(planes, (0.0, 0.0, 0.0)) if planes else None
    return dataclasses.replace(scene, body_terms=[t for t in scene.body_terms if not isinstance(t, Gravity)],
                               gravity=(0.0, 0.0, 0.0), walls=walls, bodies=bodies, body_pressure_form="symmetric")


def pack(scene, movable: np.ndarray, iterations: int = 60, step: float = STEP, max_step: float = MAX_STEP,
         surface_level: float = None, progress=None):
    """Pack the movable particles of ``scene`` for ``iterations`` iterations.

    ``movable``: boolean mask over ``scene.fluid`` (its order).  ``surface_level``: the still-water level
    [m], closed by a mirror plane while packing (module docstring); None keeps the surface open (then
    no movable particle may lie within a kernel support of it).  Returns ``(packed_scene, record)``: the
    scene with the packed particles (same ids, masses, velocities; positions moved, densities shifted
    hydrostatically) and a JSON-able record: iterations, the movable count, the mismatch |ε h| over the
    movable particles (mean, p95, max) before and after, the largest and mean move [dx], the safeguard
    count, the moves undone because they ended inside a body, wall time.  ``progress(iteration, eps_mean)``
    is called after each iteration when given.
    """
    if scene.bodies is None:
        raise ValueError("packing needs bodies (boundary-integral walls): a lattice is already packed "
                         "next to mirror walls")
    if surface_level is not None and not np.allclose(np.asarray(scene.gravity)[:2], 0.0):
        raise ValueError("packing with a surface level needs gravity along -z (the level is a plane z = const)")
    if not (iterations >= 1 and step > 0.0 and max_step > 0.0):
        raise ValueError(f"packing needs iterations >= 1, step > 0, max_step > 0 "
                         f"(got {iterations}, {step}, {max_step})")
    movable = np.asarray(movable, dtype=bool)
    if movable.shape != (scene.fluid.n,):
        raise ValueError(f"movable mask has shape {movable.shape}, expected ({scene.fluid.n},)")
    t_wall = wallclock.perf_counter()
    fluid = scene.fluid
    x0 = fluid.x.copy()
    x = fluid.x.copy()
    h, dx = scene.h, scene.dx
    rhs = packing_scene(scene, surface_level).build_rhs()
    zero_v = np.zeros_like(x)
    corrections = 0
    undone = 0
    eps = mismatch(scene, x, fluid.m, rhs)
    before = _stats(eps, movable, h)
    cap = max_step * dx
    moving = np.nonzero(movable)[0]
    for it in range(iterations):
        move = -step * h * h * eps
        length = np.sqrt(np.einsum("ij,ij->i", move, move))
        move *= np.minimum(1.0, cap / np.maximum(length, 1e-300))[:, None]
        move[~movable] = 0.0
        x_before = x[moving]
        x += move
        corrections += rhs.bodies.enforce_no_penetration(x, zero_v, rhs.bodies.SAFEGUARD_DX * dx)
        inside = scene.bodies.winding_number(x[moving]) > 0.5  # entered through a gap between footprints
        x[moving[inside]] = x_before[inside]
        undone += int(inside.sum())
        eps = mismatch(scene, x, fluid.m, rhs)
        if progress is not None:
            progress(it + 1, float(np.linalg.norm(eps[movable], axis=1).mean() * h) if movable.any() else 0.0)
    shift = x - x0
    g = np.asarray(scene.gravity, dtype=np.float64)
    rho = fluid.rho + scene.eos.rho0 * (shift @ g) / scene.eos.c0 ** 2
    packed = dataclasses.replace(fluid, x=x, rho=rho)
    dist = np.sqrt(np.einsum("ij,ij->i", shift, shift)) / dx
    record = {
        "iterations": int(iterations),
        "surface_level_m": None if surface_level is None else float(surface_level),
        "n_movable": int(movable.sum()),
        "mismatch_before": before,
        "mismatch_after": _stats(eps, movable, h),
        "max_shift_over_dx": float(dist.max()),
        "mean_shift_over_dx": float(dist[movable].mean()) if movable.any() else 0.0,
        "wall_corrections": int(corrections),
        "moves_into_bodies_undone": int(undone),
        "wall_time_s": wallclock.perf_counter() - t_wall,
    }
    return dataclasses.replace(scene, fluid=packed), record


def _stats(eps, movable, h):
    e = np.sqrt(np.einsum("ij,ij->i", eps, eps))[movable] * h
    if e.size == 0:
        return {"mean": 0.0, "p95": 0.0, "max": 0.0}
    return {"mean": float(e.mean()), "p95": float(np.percentile(e, 95)), "max": float(e.max())}
