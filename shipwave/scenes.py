"""Translate a validated scene file (:class:`shipwave.config.SceneConfig`) into a solver Scene.

This is the only place where configuration meets the solver: it picks the
terms the file names (absent physics is not assembled) and lays out the
initial particles.
"""
import math

import numpy as np

from solver import Scene, concatenate, hydrostatic_block
from solver.boundaries import MirrorWalls, WallPlane
from solver.kernels import get_kernel
from solver.multi_resolution import TwoBandDiagnostics
from solver.shifting import ParticleShifting
from solver.terms import (AntuonoDensityDiffusion, ArtificialViscosity, Continuity, Gravity, LinearEOS,
                          MolteniColagrossiDensityDiffusion, PressureGradient)

from .bodies import body_elements, remove_inside
from .config.derived import reference_speed

_DIFFUSION = {
    "antuono": AntuonoDensityDiffusion,
    "molteni_colagrossi": MolteniColagrossiDensityDiffusion,
}


def terms_for(cfg):
    """Pair and body terms named by the scene's numerics and physics."""
    num, phys = cfg.numerics, cfg.physics
    pair = [Continuity()]
    if num.density_diffusion != "none" and num.delta > 0:
        pair.append(_DIFFUSION[num.density_diffusion](num.delta))
    pair.append(PressureGradient())
    if num.alpha > 0:
        pair.append(ArtificialViscosity(num.alpha))
    body = [Gravity(tuple(phys.gravity))] if any(g != 0.0 for g in phys.gravity) else []
    return pair, body


def build_scene(cfg) -> Scene:
    """Solver scene for a scene configuration (SI units throughout)."""
    num, phys = cfg.numerics, cfg.physics
    kernel = get_kernel(num.kernel)
    h = num.h
    g_abs = math.sqrt(sum(g * g for g in phys.gravity))
    eos = LinearEOS(phys.c0, phys.rho0)
    layout = None
    further = ()  # boundaries of the run beyond the walls and bodies
    if cfg.multi_resolution is not None:  # two lattices (no bodies: the scene check refuses them)
        fluid, layout = two_band_fluid(cfg, g_abs)
        further = (TwoBandDiagnostics(coarse_mass_threshold(cfg, fluid, layout), layout),)
    else:
        blocks, first = [], 0
        for b in cfg.fluid:
            blk = hydrostatic_block(np.array(b.min), np.array(b.max), num.dx, phys.rho0, phys.c0, g_abs,
                                    first_id=first)
            first += blk.n
            blocks.append(blk)
        fluid = concatenate(blocks)
    bodies = body_elements(cfg)
    fluid = remove_inside(fluid, bodies, num.body_fill_gap * num.dx)
    walls = None
    if cfg.walls:
        walls = MirrorWalls([WallPlane.of(w.axis, w.side, w.position) for w in cfg.walls], phys.gravity)
    if cfg.particle_shifting is not None:  # after each step (solver.shifting; closed scenes: the check)
        further = further + (ParticleShifting(reference_speed(cfg.to_dict(provenance=False)),
                                              cfg.particle_shifting.coefficient),)
    pair, body = terms_for(cfg)
    scene = Scene(
        name=cfg.name,
        fluid=fluid,
        kernel=kernel,
        h=h,
        dx=num.dx,
        eos=eos,
        pair_terms=pair,
        body_terms=body,
        walls=walls,
        bodies=bodies,
        body_pressure_form=num.body_pressure_form,
        gravity=tuple(phys.gravity),
        domain_lo=np.array(cfg.domain.min, dtype=float),
        domain_hi=np.array(cfg.domain.max, dtype=float),
        cfl=num.cfl,
        skin=num.skin,
        density_bound=num.density_bound,
        description={**cfg.to_dict(), **({"multi_resolution_layout": layout} if layout else {})},
        boundaries=further,
    )
    if cfg.open_boundaries is not None:  # open channel: buffers and damping (solver.open_boundaries)
        from .open_channel import open_channel_scene

        return open_channel_scene(cfg, scene)
    return scene


def coarse_spacing(extent, ratio, dx):
    """The coarse lattice's spacing per axis [m] over ``extent`` [m]: a whole number of layers of about
    ``ratio`` x ``dx`` (at least one), so the lattice fills the extent with no gap at either end."""
    extent = np.asarray(extent, dtype=float)
    return extent / np.maximum(1, np.round(extent / (ratio * dx)))


def channel_coarse_band(cfg):
    """The coarse band of a two-band open channel (:class:`solver.open_boundaries.CoarseBand`): below the
    interface the lattice from (inflow.position, domain y min, bed) of :func:`coarse_spacing` over the
    channel's length, width and the depth under the interface, which the fluid blocks, the inflow buffer
    and the outflow buffer's fill share."""
    from solver.open_boundaries import CoarseBand

    ob, dom, num, mr = cfg.open_boundaries, cfg.domain, cfg.numerics, cfg.multi_resolution
    z_i = interface_level(cfg)
    extent = (ob.outflow_position - ob.inflow_position, dom.max[1] - dom.min[1], z_i - dom.min[2])
    return CoarseBand(z_i, tuple(float(s) for s in coarse_spacing(extent, mr.ratio, num.dx)))


def interface_level(cfg) -> float:
    """z [m] of the band interface: the still-water level minus ``band_depth`` rounded to whole fine layers."""
    return cfg.still_water_level - int(round(cfg.multi_resolution.band_depth / cfg.numerics.dx)) * cfg.numerics.dx


def two_band_fluid(cfg, g_abs, first_id=0):
    """The fluid blocks of a ``multi_resolution:`` scene as two lattices (the seed's section V.B): fine
    particles at dx from the interface ``z_i`` = still-water level minus a whole number of fine layers
    (``band_depth`` rounded) up to the level, coarse particles below at about ``ratio`` x dx -- per axis
    a whole number of layers across the block (:func:`coarse_spacing`; in an open channel across the
    channel, :func:`channel_coarse_band`, so the blocks continue the inflow buffer's lattice), so the lattice
    fills it with no gap at the walls or the interface (the interface gap is (dx + dz_coarse)/2, each
    lattice's half spacing).  Hydrostatic state below the level, each particle's mass rho x its own cell
    volume.  Returns ``(FluidParticles, record)`` with the particles per band and the spacings for run.json."""
    from .config import SceneError

    num, phys, mr = cfg.numerics, cfg.physics, cfg.multi_resolution
    dx = num.dx
    level = cfg.still_water_level
    z_i = interface_level(cfg)
    channel = channel_coarse_band(cfg) if cfg.open_boundaries is not None else None
    blocks, first, n_f, n_c, spacings = [], first_id, 0, 0, []
    for k, b in enumerate(cfg.fluid):
        lo, hi = np.array(b.min, dtype=float), np.array(b.max, dtype=float)
        if hi[2] > z_i:  # the fine band
            flo = lo.copy()
            flo[2] = max(lo[2], z_i)
            blk = hydrostatic_block(flo, hi, dx, phys.rho0, phys.c0, g_abs, first_id=first, z_surface=level)
            blocks.append(blk)
            first += blk.n
            n_f += blk.n
        if lo[2] < z_i:  # the coarse lattice below
            chi = hi.copy()
            chi[2] = min(hi[2], z_i)
            size = chi - lo
            if channel is None:
                spacing = coarse_spacing(size, mr.ratio, dx)
            else:
                spacing = np.array(channel.spacing)
                origin = np.array([cfg.open_boundaries.inflow_position, cfg.domain.min[1], cfg.domain.min[2]])
                layers = np.concatenate(((lo - origin) / spacing, size / spacing))
                if np.abs(layers - np.round(layers)).max() > 1e-6:
                    raise SceneError(str(cfg.source), f"the coarse part of the block (below the band interface "
                                     f"z = {z_i:g} m) is not a whole number of the channel's coarse spacings "
                                     f"{np.round(spacing, 12).tolist()} m from (inflow.position, domain y min, bed), so "
                                     "it would not continue the inflow buffer's coarse lattice",
                                     "fill the channel with one block from the inlet to the outlet across its "
                                     "whole width (the coarse spacing is fitted to it)", key=f"fluid[{k}].box")
            blk = hydrostatic_block(lo, chi, spacing, phys.rho0, phys.c0, g_abs, first_id=first, z_surface=level)
            blocks.append(blk)
            first += blk.n
            n_c += blk.n
            spacings.append(spacing.tolist())
    record = {"particles_per_band": {"fine": n_f, "coarse": n_c}, "interface_z": z_i,
              "band_depth": level - z_i, "fine_spacing": dx, "coarse_spacing": spacings, "ratio": mr.ratio}
    return concatenate(blocks), record


def coarse_mass_threshold(cfg, fluid, layout) -> float:
    """m* [kg] of :class:`solver.multi_resolution.TwoBandDiagnostics`: a particle heavier is coarse.  The
    geometric mean of the heaviest fine particle (above the interface) and the lightest coarse one of the
    initial layout; SceneError where the masses do not separate (a ratio so close to 1 that a coarse
    cell is no larger than a fine one)."""
    from .config import SceneError

    fine = fluid.x[:, 2] > layout["interface_z"]
    m_fine, m_coarse = float(fluid.m[fine].max()), float(fluid.m[~fine].min())
    if m_coarse <= m_fine:
        raise SceneError(str(cfg.source), f"ratio {cfg.multi_resolution.ratio:g} gives coarse particles no heavier "
                         f"than the fine ones ({m_coarse:.4g} kg against {m_fine:.4g} kg: the coarse spacings "
                         f"{layout['coarse_spacing']} m, the fine {layout['fine_spacing']:g} m), so the two bands "
                         "cannot be told apart", "give a larger ratio (the seed: 1.5), or remove multi_resolution:",
                         key="multi_resolution.ratio")
    return float(np.sqrt(m_fine * m_coarse))
