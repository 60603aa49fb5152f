r"""Open channels: the ``open_boundaries:`` key of a scene file -> :class:`solver.open_boundaries.OpenChannelScene`.

Translation rules (the defaults are documented in the schema):

* the bed is the domain's z min, the channel's width its y extent; walls on the x
  faces are refused (the channel is open there);
* the fluid blocks give the initial fill between the inlet and the outlet, on the
  lattice of the inflow buffer (block corners a whole number of dx from
  ``(inflow.position, y min, z min)``); the outflow buffer is filled here with the
  still-water lattice;
* ``ramp_time: 0`` starts the fluid at U (impulsive start), otherwise at rest;
* ``outflow.mode`` picks the outflow buffer (:mod:`solver.open_boundaries.outflow`); a free
  outflow needs the channel to hold its mirrored nodes and their support;
* the domain must hold both buffers in x (the blow-up guard stops particles that leave it).

The acceptance measurements of the uniform flow are :mod:`shipwave.analysis.open_channel`.
"""
import math

import numpy as np

from solver import FluidParticles, concatenate, hydrostatic_block
from solver.open_boundaries import DampingZone, LateralDampingZone, OpenChannel, OpenChannelScene, RampedStream
from solver.terms import Gravity

from .config import SceneError, derived


def _error(cfg, key, problem, fix):
    return SceneError(str(cfg.source), problem, fix, key=key)


def open_channel_scene(cfg, scene) -> OpenChannelScene:
    """The closed ``scene`` of ``cfg`` (from :func:`shipwave.scenes.build_scene`) made an open channel."""
    ob = cfg.open_boundaries
    dx, U = scene.dx, ob.velocity
    dom = cfg.domain
    x_in, x_out = ob.inflow_position, ob.outflow_position
    z_bed, y_lo, y_hi = dom.min[2], dom.min[1], dom.max[1]
    g_abs = cfg.physics.g
    R = scene.support_radius
    if any(w.axis == "x" for w in cfg.walls):
        raise _error(cfg, "walls", "has a wall on an x face, but open_boundaries makes the channel open along x",
                     "remove the walls with axis: x (keep the y side walls and the z min bed)")
    if not x_out > x_in + 2 * R:
        raise _error(cfg, "open_boundaries.outflow.position",
                     f"must be downstream of inflow.position = {x_in:g} m by more than two kernel supports "
                     f"(2 x 3h = {2 * R:g} m); got {x_out:g} m", "move the outlet downstream or refine dx")
    if not z_bed + ob.depth < dom.max[2]:
        raise _error(cfg, "open_boundaries.inflow.depth",
                     f"puts the still-water level bed + depth = {z_bed + ob.depth:g} m at or above the domain top "
                     f"{dom.max[2]:g} m", "raise domain.max z above the free surface or reduce the depth")
    layers = ob.depth / dx
    # (two bands: the fine band is whole layers of dx by construction and the coarse lattice is fitted below it)
    if cfg.multi_resolution is None and abs(layers - round(layers)) > 1e-6 * max(1.0, layers):
        raise _error(cfg, "open_boundaries.inflow.depth",
                     f"{ob.depth:g} m is not a whole number of dx = {dx:g} m, so the inflow lattice would carry "
                     f"only {math.floor(layers + 1e-9)} layers = {math.floor(layers + 1e-9) * dx:g} m of depth",
                     "choose dx (or --scale) so that depth / dx is an integer")
    if cfg.physics.u_max < U:
        raise _error(cfg, "physics.u_max",
                     f"is {cfg.physics.u_max:g} m/s, below the stream velocity {U:g} m/s, so c0 "
                     f"({cfg.physics.c0:g} m/s) may be too low for the weakly-compressible limit",
                     f"set physics.u_max to at least open_boundaries.inflow.velocity ({U:g})")
    out_len = derived.outflow_length(scene.reach, dx) if ob.outflow_length is None else float(ob.outflow_length)
    if out_len < R:
        raise _error(cfg, "open_boundaries.outflow.length", f"is {out_len:g} m, shorter than the kernel support "
                     f"3h = {R:g} m: the fluid at the outlet would miss part of its support",
                     "give at least 3h, or null for the default")
    if ob.outflow_mode == "free" and x_out - x_in < out_len + R:
        raise _error(cfg, "open_boundaries.outflow.mode",
                     f"is free, whose outflow particles take the state of nodes mirrored across the outlet into "
                     f"the fluid, up to the buffer length {out_len:g} m upstream plus the kernel support "
                     f"3h = {R:g} m; the channel is only {x_out - x_in:g} m long",
                     "lengthen the channel (or shorten outflow.length), or use mode: hydrostatic")
    origin = np.array([x_in, y_lo, z_bed])
    for k, b in enumerate(cfg.fluid):
        lo, hi = np.array(b.min), np.array(b.max)
        if lo[0] < x_in - 1e-9 * dx or hi[0] > x_out + 1e-9 * dx:
            raise _error(cfg, f"fluid[{k}].box", f"spans x = [{lo[0]:g}, {hi[0]:g}] m, outside the channel "
                         f"between the inlet {x_in:g} m and the outlet {x_out:g} m",
                         "fill only between inflow.position and outflow.position; the buffers are filled "
                         "automatically")
        off = (lo - origin) / dx
        if np.abs(off - np.round(off)).max() > 1e-6:
            raise _error(cfg, f"fluid[{k}].box.min", "is not a whole number of dx from (inflow.position, domain y "
                         "min, domain z min), so the fluid lattice would not continue the inflow lattice",
                         "align the block's lower corner on that lattice")
    coarse_band = None
    if cfg.multi_resolution is not None:  # two lattices: the buffers hold both (solver.open_boundaries.CoarseBand)
        from .scenes import channel_coarse_band

        coarse_band = channel_coarse_band(cfg)
    ramp = derived.ramp_time(x_in, x_out, U) if ob.ramp_time is None else float(ob.ramp_time)
    damping = None
    L_d = derived.damping_length(U, g_abs, x_out - x_in) if ob.damping_length is None else float(ob.damping_length)
    if L_d > x_out - x_in:
        raise _error(cfg, "open_boundaries.damping.length", f"is {L_d:g} m, longer than the channel "
                     f"({x_out - x_in:g} m)", "give a shorter zone, or null for the default")
    sigma = derived.sigma_max(U, g_abs) if ob.sigma_max is None else float(ob.sigma_max)  # outlet zone and lateral strips
    if L_d > 0.0:
        damping = DampingZone(x_out - L_d, x_out, sigma, ob.relax_density, z_bed + ob.depth, cfg.physics.rho0,
                              cfg.physics.c0, g_abs)
    lateral = ()
    if ob.lateral_width > 0.0:
        n_sides = len(ob.lateral_sides)
        if ob.lateral_width * n_sides >= y_hi - y_lo:
            raise _error(cfg, "open_boundaries.damping.lateral_width",
                         f"is {ob.lateral_width:g} m on {n_sides} side{'s' if n_sides > 1 else ''}, which covers the "
                         f"channel's whole width {y_hi - y_lo:g} m: no undamped flow would remain",
                         f"give less than {(y_hi - y_lo) / n_sides:g} m (or 0 for none)")
        lateral = tuple(LateralDampingZone(y_lo if side == "min" else y_hi, side, ob.lateral_width, sigma,
                                           ob.relax_density, z_bed + ob.depth, cfg.physics.rho0, cfg.physics.c0,
                                           g_abs) for side in ob.lateral_sides)
    channel = OpenChannel(x_in, x_out, z_bed, ob.depth, y_lo, y_hi, RampedStream(U, ramp), out_len, damping,
                          ob.outflow_mode, lateral, coarse_band)
    # the inflow buffer length: the longest of its lattices' (solver.open_boundaries.InflowBuffer.length)
    lb = max(lat.length for lat in channel.inlet_lattices(dx, R, scene.skin))
    if dom.min[0] > x_in - lb - dx or dom.max[0] < x_out + out_len + dx:
        raise _error(cfg, "domain", f"must hold the inflow buffer from x = {x_in - lb - dx:g} m and the outflow "
                     f"buffer to x = {x_out + out_len + dx:g} m (got x = [{dom.min[0]:g}, {dom.max[0]:g}] m)",
                     "widen the domain in x around the two planes")
    first = int(scene.fluid.id.max()) + 1 if scene.fluid.n else 0
    outflow = outflow_fill(channel, dx, out_len, cfg.physics.rho0, cfg.physics.c0, g_abs, first)
    fluid = remove_behind_open_sheets(concatenate([scene.fluid, outflow]), scene.bodies)
    if scene.bodies is not None:  # the outflow fill, like the fluid blocks, keeps dx/2 from every element
        near = scene.bodies.distance_below(fluid.x, 0.5 * dx * (1.0 - 1e-6))
        fluid = FluidParticles(fluid.x[~near], fluid.v[~near], fluid.rho[~near], fluid.m[~near], fluid.id[~near])
    if ramp == 0.0:
        fluid.v[:, 0] = U
    body_terms = list(scene.body_terms)
    if ramp > 0.0 and not any(isinstance(t, Gravity) for t in body_terms):
        body_terms.append(Gravity((0.0, 0.0, 0.0)))  # carries the frame acceleration of the ramp
    fields = {k: getattr(scene, k) for k in scene.__dataclass_fields__}
    fields.update(fluid=fluid, body_terms=body_terms, channel=channel)
    return OpenChannelScene(**fields)


def outflow_fill(channel, dx, length, rho0, c0, g_abs, first_id) -> FluidParticles:
    """The outflow buffer's initial still-water lattice over ``length`` [m] past the outlet (the open channel
    boundary moves it into the buffer): the channel's lattice continued, in a two-band channel the fine band
    at dx over the coarse lattice (each a whole number of its own spacings long)."""
    ch, cb = channel, channel.coarse_band
    lo = np.array([ch.x_out, ch.y_lo, ch.z_bed])
    layers = []  # (lower corner, upper z, spacing) per lattice, bottom up
    if cb is not None:
        layers.append((lo, cb.z_interface, np.array(cb.spacing)))
        lo = np.array([ch.x_out, ch.y_lo, cb.z_interface])
    layers.append((lo, ch.z_surface, float(dx)))  # (a scalar spacing: the one-lattice fill exactly as before)
    blocks = []
    for corner, top, spacing in layers:
        sx = float(np.atleast_1d(spacing)[0])
        # the lattice of the channel (planes x_in + (k + 1/2) s_x) continued from the first plane at or past
        # the outlet: the fill joins the fluid's last plane without a gap even where the channel is not a
        # whole number of s_x long (a two-band channel's fine band)
        planes = (ch.x_out - ch.x_in) / sx
        k0 = math.ceil(planes - 0.5 - 1e-9)
        x0 = ch.x_out if abs(planes - k0) < 1e-6 else ch.x_in + k0 * sx  # (a whole channel: exactly the outlet)
        n = int(math.ceil((ch.x_out + length - x0) / sx - 1e-9))
        blk = hydrostatic_block(np.array([x0, corner[1], corner[2]]), np.array([x0 + n * sx, ch.y_hi, top]), spacing,
                                rho0, c0, g_abs, first_id=first_id, z_surface=ch.z_surface)
        first_id += blk.n
        blocks.append(blk)
    return concatenate(blocks)


def remove_behind_open_sheets(fluid: FluidParticles, elements) -> FluidParticles:
    """The fluid without the particles behind an open sheet (a wall such as the seed's ruled surface).

    A closed body's inside is found by its winding number (:func:`shipwave.bodies.remove_inside`); an
    open sheet has no inside, only a side: a particle within the sheet's x range whose nearest element
    centroid has the particle behind its normal, ``(r - r_s) . n_s < 0``, is removed (the normal points
    into the fluid)."""
    if elements is None or all(elements.closed):
        return fluid
    from scipy.spatial import cKDTree

    behind = np.zeros(fluid.n, dtype=bool)
    for b, closed in enumerate(elements.closed):
        sel = elements.body == b
        if closed or not sel.any():
            continue
        c, nrm = elements.centroid[sel], elements.normal[sel]
        _, k = cKDTree(c).query(fluid.x)
        side = np.einsum("ij,ij->i", fluid.x - c[k], nrm[k])
        inside_x = (fluid.x[:, 0] >= c[:, 0].min()) & (fluid.x[:, 0] <= c[:, 0].max())
        behind |= inside_x & (side < 0.0)
    keep = ~behind
    return FluidParticles(fluid.x[keep], fluid.v[keep], fluid.rho[keep], fluid.m[keep], fluid.id[keep])
