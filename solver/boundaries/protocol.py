"""The boundary protocol: what one boundary adds to a run, as the right-hand side and the time loop see it.

A scene lists its boundaries (:meth:`solver.scene.Scene.build_boundaries`); the one
:class:`~solver.rhs.RightHandSide` and the one :class:`~solver.simulation.Simulation` loop over them in
that order, and a boundary that a scene does not name adds neither rows, nor compiled code, nor work.
A new boundary type is one class implementing the hooks it needs (the defaults add nothing) plus its
scene key.  The implementations: :class:`~.mirror_walls.MirrorWalls` (planar walls and the symmetry
plane, by mirror ghosts), :class:`~.boundary_integrals.BoundaryIntegralWalls` (bodies of surface
elements) and :class:`~solver.open_boundaries.boundary.OpenChannelBoundary` (inflow and outflow buffers,
damping zones).

**Rows** (right-hand side).  The particle rows are ``[fluid | rows of each boundary, in order]``; a
boundary's rows are sources of the fluid's sums and never destinations.  ``ADDS_ROWS`` boundaries choose
their rows at a neighbour-table build (:meth:`select_rows`), fill them at every stage
(:meth:`load_rows`, after the fluid rows' EOS; :meth:`load_gradient`, after pass 1) and say how far they
moved since the build (:meth:`displacement`); :meth:`imposed_sources` gives the rows it imposes to
diagnostics that look at the fluid's neighbourhood.

**Time loop.**  :meth:`start` (before the first step), :meth:`at_time` (the stage clock: each RK stage
is evaluated at its own time), :meth:`at_rebuild` (between steps, at a rebuild: particle-count changes),
:meth:`after_step` (safeguards, damping), :meth:`measure` with :attr:`columns` / :attr:`units`
(diagnostics), :meth:`fields` (snapshot rows of its own), :meth:`record` (run.json).

**State.**  ``CHECKPOINT_STATE`` names the attributes a checkpoint holds (:mod:`solver.checkpoint`;
they sit beside the time loop's own), ``RANK_SUMS`` the per-rank counters among them.
"""


class Boundary:
    """Base of the boundary types: every hook adds nothing (module docstring)."""

    #: the name the run knows it by (``Simulation.boundary(name)``)
    name = "boundary"
    #: whether it adds source rows to the right-hand side
    ADDS_ROWS = False
    CHECKPOINT_STATE = ()
    RANK_SUMS = ()
    #: after-step safeguard distance in particle spacings (None: no safeguard)
    SAFEGUARD_DX = None

    # ------------------------------------------------------------------ right-hand side rows
    def bind(self, rhs) -> None:
        """Once, when the right-hand side is assembled (e.g. to find a term's slot in its parameters)."""

    def select_rows(self, x_fluid, first: int, reach: float) -> int:
        """Choose this boundary's rows, which start at row ``first``, for a build over the fluid rows
        ``x_fluid`` with search radius ``reach``; returns their count."""
        return 0

    def load_rows(self, rhs) -> None:
        """Fill this boundary's rows for the stage state (the fluid rows before them are loaded)."""

    def load_gradient(self, rhs) -> None:
        """Fill this boundary's rows' density gradient (after pass 1 on the fluid rows)."""

    def displacement(self, rhs) -> float:
        """Largest distance a row of this boundary moved since the build [m]."""
        return 0.0

    def imposed_sources(self):
        """``(x, V)`` [m, m^3] of the rows this boundary imposes that are the fluid's neighbours without
        being fluid, the same on every process (an open channel's buffers), or None: what a diagnostic
        over the fluid's neighbourhood counts beside the fluid (the two-band surface count)."""
        return None

    # ------------------------------------------------------------------ time loop
    def start(self, sim) -> None:
        """Before the first step (``sim.fluid`` is this process's initial fluid)."""

    def at_time(self, t: float) -> None:
        """The time [s] at which the coming evaluation's imposed state holds."""

    def at_rebuild(self, sim) -> None:
        """At a rebuild at a step start, before the sort: particle-count changes (``sim.fluid`` may be
        replaced)."""

    def after_step(self, sim, dt: float) -> None:
        """After a step of ``dt`` [s] (``sim.time`` is its end): safeguards, damping, buffer upkeep."""
        if self.SAFEGUARD_DX is not None:  # no-penetration safeguard (docs/architecture.md, Walls)
            sim.wall_corrections += self.enforce_no_penetration(sim.fluid.x, sim.fluid.v,
                                                                self.SAFEGUARD_DX * sim.scene.dx)

    columns = ()
    units = {}

    def measure(self, sim) -> dict:
        """This boundary's diagnostics columns for the current state (collective in a distributed run)."""
        return {}

    def fields(self, sim, fields: dict) -> dict:
        """The snapshot ``fields`` with this boundary's own rows appended (on the writing process)."""
        return fields

    def record(self, sim) -> dict:
        """Entries for run.json, written there under :attr:`name` at the end of the run (collective in a
        distributed run; an empty dict adds no key)."""
        return {}


__all__ = ["Boundary"]
