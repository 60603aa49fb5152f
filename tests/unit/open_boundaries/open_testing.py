"""Helpers for the open-boundary tests: a small quasi-2D channel scene built directly on the solver."""
import math

import numpy as np

from solver import hydrostatic_block
from solver.boundaries import MirrorWalls, WallPlane
from solver.kernels import get_kernel
from solver.open_boundaries import DampingZone, OpenChannel, OpenChannelScene, RampedStream
from solver.terms import (AntuonoDensityDiffusion, ArtificialViscosity, Continuity, Gravity, LinearEOS,
                          PressureGradient)

G = 9.81


def channel_scene(dx=0.01, depth_cells=10, length_cells=30, width_cells=4, froude=0.5, ramp_time=0.0,
                  diffusion=True, damping=True, fluid_at_stream=None, outflow_mode="hydrostatic"):
    """Open channel x in [0, L] between free-slip side walls y = 0, W over a free-slip bed z = 0."""
    H, L, W = depth_cells * dx, length_cells * dx, width_cells * dx
    U = froude * math.sqrt(G * H)
    c0 = 10.0 * max(U, math.sqrt(G * H))
    kernel = get_kernel("gaussian")
    h = 1.33 * dx
    skin = 0.05 * kernel.support * h
    out_len = kernel.support * h + skin + dx
    fluid = hydrostatic_block(np.array([0.0, 0.0, 0.0]), np.array([L + math.ceil(out_len / dx) * dx, W, H]), dx,
                              1000.0, c0, G)
    if fluid_at_stream if fluid_at_stream is not None else ramp_time == 0.0:
        fluid.v[:, 0] = U
    walls = MirrorWalls([WallPlane.of("y", "min", 0.0), WallPlane.of("y", "max", W), WallPlane.of("z", "min", 0.0)],
                        (0.0, 0.0, -G))
    damp = None
    if damping:
        lam = 2 * math.pi * U**2 / G
        damp = DampingZone(L - max(lam, 8 * dx), L, 3 * G / U, True, H, 1000.0, c0, G)
    ch = OpenChannel(0.0, L, 0.0, H, 0.0, W, RampedStream(U, ramp_time), out_len, damp, outflow_mode)
    pair = [Continuity()] + ([AntuonoDensityDiffusion(0.1)] if diffusion else []) + [PressureGradient(),
                                                                                      ArtificialViscosity(0.01)]
    return OpenChannelScene(name="channel", fluid=fluid, kernel=kernel, h=h, dx=dx, eos=LinearEOS(c0, 1000.0),
                            pair_terms=pair, body_terms=[Gravity((0.0, 0.0, -G))], walls=walls, gravity=(0.0, 0.0, -G),
                            domain_lo=np.array([-L, -1.0, -1.0]), domain_hi=np.array([3 * L, W + 1.0, 3 * H]),
                            skin=skin, channel=ch)
