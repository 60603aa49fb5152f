"""Right-hand side with imposed buffer rows: rows are [fluid | fluid ghosts | buffer | buffer ghosts].

The buffer rows (inflow and outflow particles) are sources for the fluid's
sums and never destinations, exactly like the mirror ghosts: the neighbour table
has one row per fluid particle only, so the passes of
:class:`~solver.rhs.RightHandSide` run unchanged on the first ``n_fluid`` rows.
At every stage the buffer rows get their imposed state at the stage time
(:class:`~.channel.OpenBoundaries`), their own mirror ghosts (bed and side walls)
follow, and the Gravity term's x slot carries the frame acceleration
:math:`\\dot U_\\infty(t)` of the start-up ramp (a uniform body
force, so it is the effective gravity of the accelerating frame).

The base class's fluid ghosts keep the offset ``n_fluid`` so its pass-1 ghost
gradient update is untouched; the buffer block follows them.
"""
import numpy as np

from ..boundaries import MirrorWalls
from ..rhs import RightHandSide
from ..terms import Gravity
from .counts import GrowingArrays


def _gravity_slot(pair_terms, body_terms, constants):
    """Index of the Gravity term's x component in the parameter vector (as RightHandSide lays it out)."""
    off = sum(len(t.param_values(constants)) for t in pair_terms)
    for t in body_terms:
        if isinstance(t, Gravity):
            return off
        off += len(t.param_values(constants))
    return None


class OpenRightHandSide(RightHandSide):
    """:class:`~solver.rhs.RightHandSide` plus the imposed rows of ``open_boundaries``."""

    def __init__(self, kernel, h, pair_terms, body_terms, eos, constants, open_boundaries, walls=None, skin=0.0,
                 dx=None, bodies=None):
        super().__init__(kernel, h, pair_terms, body_terms, eos, constants, walls=walls, skin=skin, dx=dx,
                         bodies=bodies)
        self.open = open_boundaries
        self.buffer_walls = MirrorWalls(walls.planes, walls.g) if walls is not None else None
        self._g_slot = _gravity_slot(pair_terms, body_terms, constants)
        if self._g_slot is None and open_boundaries.stream.ramp_time > 0.0:
            raise ValueError("an open channel with a start-up ramp needs a Gravity body term: the frame "
                             "acceleration is applied through its x component")
        self._g_x = self.params[self._g_slot] if self._g_slot is not None else 0.0
        self.gravity = np.asarray(walls.g if walls is not None else (0.0, 0.0, -9.81), float)
        if self._g_slot is not None:
            self.gravity = self.params[self._g_slot:self._g_slot + 3].copy()
        self.n_buffer = 0
        self.n_buffer_ghost = 0
        self._buf_build = np.zeros((0, 3))
        self._rows = GrowingArrays({"x": ((3,), float), "v": ((3,), float), "rho": ((), float),
                                    "p": ((), float), "V": ((), float), "grad": ((3,), float)})
        self._fluid_rows = GrowingArrays({"fallback": ((), np.int8),
                                          "npairs": ((), np.int64), "gamma": ((), float)})

    # ------------------------------------------------------------------ neighbours
    def _imposed_rows(self, n_rows, reach) -> int:
        """Choose the buffer rows and their mirror ghosts at ``open.time`` for a build over ``n_rows``
        fluid rows (whose ghosts, ``n_ghost``, are already chosen); returns the rows they take."""
        xb, _, _, _ = self.open.imposed_state()
        self._buf_build = xb  # buffer positions at the build (max_displacement)
        self.n_buffer = xb.shape[0]
        if self.buffer_walls is not None:
            self.n_buffer_ghost = self.buffer_walls.select(xb, reach)
            self.buffer_walls.parent += n_rows + self.n_ghost  # parents are rows of the buffer block
        return self.n_buffer + self.n_buffer_ghost

    def max_displacement(self, x_fluid) -> float:
        """Largest displacement since the rebuild of a fluid row or of a buffer row (at ``open.time``)."""
        d = super().max_displacement(x_fluid)
        if self.n_buffer:
            xb, _, _, _ = self.open.imposed_state()
            d = max(d, float(np.sqrt(((xb - self._buf_build) ** 2).sum(axis=1).max())))
        return d

    def _allocate(self, n, n_other):
        """Rows with spare capacity (views of :class:`GrowingArrays`): counts change at every rebuild."""
        nt = n + n_other
        self.n_fluid = n
        r = self._rows.resize(nt)
        self.x, self.v, self.rho, self.p, self.V, self.grad = (r[k] for k in ("x", "v", "rho", "p", "V", "grad"))
        f = self._fluid_rows.resize(n)
        self.fallback, self.npairs, self.gamma = f["fallback"], f["npairs"], f["gamma"]
        self.gamma[:] = 1.0
        self.grad[:] = 0.0

    # ------------------------------------------------------------------ stage state
    def _load(self, x, v, rho, m):
        super()._load(x, v, rho, m)  # fluid rows and their ghosts
        self._load_imposed()

    def _load_imposed(self) -> None:
        """The buffer rows' imposed state at ``open.time`` and their ghosts (after the fluid rows'), and
        the ramp's frame acceleration in the Gravity term."""
        op = self.open
        t = op.time
        if self._g_slot is not None:  # frame acceleration of the ramp as effective gravity
            self.params[self._g_slot] = self._g_x + op.stream.acceleration(t)
        b0 = self.n_fluid + self.n_ghost
        b1 = b0 + self.n_buffer
        if self.n_buffer == 0:
            return
        xb, vb, rb, mb = op.imposed_state(t)
        self.x[b0:b1] = xb
        self.v[b0:b1] = vb
        self.rho[b0:b1] = rb
        self.eos.pressure(rb, self.p[b0:b1])
        np.divide(mb, rb, out=self.V[b0:b1])
        self.grad[b0:b1] = op.imposed_gradient(self.gravity)
        if self.buffer_walls is not None and self.n_buffer_ghost:
            self.buffer_walls.update(b1, self.eos.c0, self.eos.rho0, self.x, self.v, self.rho, self.p, self.V)
            if self.needs_gradient:
                self.buffer_walls.update_gradient(b1, self.eos.c0, self.rho, self.grad)
