r"""Diagnostics of a two-band run (a fine band under the free surface, coarse particles below, one h).

A scene of two lattices (``multi_resolution:``; ``shipwave.scenes.two_band_fluid``) adds one
:class:`TwoBandDiagnostics` to its boundaries; it adds no rows and no work to the right-hand side, and a
single-resolution scene has none of its code or columns.

**A particle's band** is known by its mass, which never changes: coarse when :math:`m_i > m^*`, fine
otherwise.  The scene builder takes :math:`m^* = \sqrt{m_{\rm fine,\max}\, m_{\rm coarse,\min}}`, the
geometric mean of the heaviest fine and the lightest coarse particle of the initial layout (about
:math:`\rho_0\,\Delta x^3\,r^{3/2}` for the spacing ratio r; the hydrostatic density varies by
:math:`g H / c_0^2 \le 1\,\%`), and refuses a layout whose two masses do not separate.

**Diagnostics columns** (:meth:`TwoBandDiagnostics.measure`, on the current state): ``n_fine``,
``n_coarse`` and ``n_coarse_near_surface``, the coarse particles within ``2 h`` of the free surface
(:mod:`.free_surface`: surface particles by the renormalisation matrix's smallest eigenvalue,
:math:`\lambda_i < 0.75`) -- the band must keep the surface fine, so it should stay 0.  Neighbours that are
not fluid take part in that sum so that they do not look like a surface: an open channel's buffer rows,
and inside each closed body a lattice of the fine spacing within one support of its surface (a body is a
hole in the fluid, which λ alone cannot tell from a free surface; the lattice is built once, the
bodies being fixed).

**Pair evaluations per band** (:meth:`TwoBandDiagnostics.record`, run.json): after every evaluation of the
right-hand side each band's pairs -- the sum over the band's particles of the pairs within the support,
:math:`\sum_{i\in\text{band}} \#\{j: 0 < r_{ij} < R\}`, the row lengths pass 2 visits (``rhs.npairs``)
-- are added up; run.json gives the run's totals and their mean per evaluation.  With Antuono's
δ-term pass 1 visits the same pairs again (run.json's ``pair_interactions`` counts both passes).  The
counts are read at the stage clock (:meth:`at_time`), which the time loop calls after every evaluation
and before the next neighbour-table rebuild: a new evaluation shows as a change of the right-hand
side's cumulative ``pairs_evaluated``.
"""
import numpy as np

from ..boundaries.protocol import Boundary
from .free_surface import SurfaceIndicator

#: the free-surface distance the coarse band must keep, in smoothing lengths
NEAR_SURFACE_H = 2.0


class TwoBandDiagnostics(Boundary):
    """Per-band counts, coarse particles near the free surface and pair evaluations (module docstring).

    Parameters
    ----------
    coarse_mass : float
        m* [kg]: a particle heavier than this is in the coarse band.
    layout : dict
        The layout's record (particles per band, spacings, interface level) for run.json.
    """

    name = "multi_resolution"
    columns = ("n_fine", "n_coarse", "n_coarse_near_surface")
    #: pair evaluations per band summed over the run's right-hand-side evaluations (per rank in a
    #: distributed run: the run's are their sums)
    CHECKPOINT_STATE = ("band_pair_evaluations",)
    RANK_SUMS = (("band_pair_evaluations",),)

    def __init__(self, coarse_mass: float, layout: dict = None):
        self.coarse_mass = float(coarse_mass)
        self.layout = dict(layout or {})
        self.band_pair_evaluations = {"fine": 0, "coarse": 0}
        self._rhs = None
        self._seen = 0  # the right-hand side's pairs_evaluated when its last evaluation was counted
        self._body_fill = None  # (x, V) of the lattice inside the bodies, built at the first measure

    def coarse(self, m: np.ndarray) -> np.ndarray:
        """Which of the masses ``m`` [kg] are coarse particles."""
        return np.asarray(m) > self.coarse_mass

    # ------------------------------------------------------------------ time loop
    def start(self, sim) -> None:
        # a scene's boundaries are shared by the runs made from it (a relaxation before t = 0): each counts anew
        self._rhs = sim.rhs
        self._seen = sim.rhs.pairs_evaluated
        self.band_pair_evaluations = {"fine": 0, "coarse": 0}

    def at_time(self, t: float) -> None:
        rhs = self._rhs
        if rhs is None or rhs.pairs_evaluated == self._seen:
            return
        if rhs.table is not None:  # (none after a restart: the restored counters came with the state)
            n = rhs.n_own
            pairs = rhs.npairs[:n]
            coarse = int(pairs[self.coarse(rhs.m_rows[:n])].sum())
            self.band_pair_evaluations["fine"] += int(pairs.sum()) - coarse
            self.band_pair_evaluations["coarse"] += coarse
        self._seen = rhs.pairs_evaluated

    def measure(self, sim) -> dict:
        """The columns for the current state, computed where all particles are gathered (collective)."""
        s = sim.scene
        f = sim.layout.gather(sim.fluid)
        values = np.zeros(3)
        if f is not None:
            if self._body_fill is None:
                self._body_fill = body_interior(s.bodies, s.dx, s.kernel.support * s.h)
            values[:] = count_bands(f.x, f.m / f.rho, self.coarse(f.m), s.kernel, s.h, s.walls,
                                    join_sources(imposed_sources(sim), self._body_fill))
        values = sim.layout.sum(values)  # the gathering process's values on every process (the others add 0)
        return dict(zip(self.columns, (int(round(v)) for v in values)))

    def record(self, sim) -> dict:
        """The layout and the run's pair evaluations per band, for run.json (collective)."""
        totals = sim.layout.sum(np.array([self.band_pair_evaluations["fine"],
                                          self.band_pair_evaluations["coarse"]], dtype=np.int64))
        evaluations = sim.step * sim.integrator.stages
        run = {"fine": int(totals[0]), "coarse": int(totals[1])}
        mean = {k: (v / evaluations if evaluations else None) for k, v in run.items()}
        return {**self.layout, "coarse_mass_threshold_kg": self.coarse_mass,
                "pair_evaluations_run_total": run, "pair_evaluations_mean_per_rhs_evaluation": mean}


def imposed_sources(sim):
    """``(x, V)`` of the run's imposed rows that are the fluid's neighbours without being fluid (each
    boundary's :meth:`~solver.boundaries.protocol.Boundary.imposed_sources`), or None."""
    return join_sources(*(b.imposed_sources() for b in sim.boundaries))


def body_interior(bodies, spacing, reach):
    """``(x, V)`` of a lattice of ``spacing`` [m] (volume spacing³ each) filling the closed ``bodies``
    (:class:`~solver.boundaries.SurfaceElements`, or None) within ``reach`` [m] of their surface: what a
    particle next to a body sees in place of the fluid there, so that λ does not take the body for a
    free surface."""
    from ..particles import lattice_block

    xs = []
    if bodies is not None:
        for b, closed in enumerate(bodies.closed):
            c = bodies.centroid[bodies.body == b]
            if not closed or c.size == 0:
                continue
            grid = lattice_block(c.min(axis=0) - spacing, c.max(axis=0) + spacing, spacing)
            inside = bodies.winding_number(grid) > 0.5
            xs.append(grid[inside & bodies.distance_below(grid, reach)])
    x = np.concatenate(xs) if xs else np.zeros((0, 3))
    return x, np.full(x.shape[0], float(spacing) ** 3)


def join_sources(*sources):
    """The ``(x, V)`` pairs that are not None, joined (None if there are none or all are empty)."""
    given = [s for s in sources if s is not None and len(s[0])]
    if not given:
        return None
    return np.concatenate([s[0] for s in given]), np.concatenate([s[1] for s in given])


def count_bands(x, V, coarse, kernel, h, walls=None, sources=None):
    """``(n_fine, n_coarse, n_coarse_near_surface)`` of a state: positions ``x`` [m], volumes ``V`` [m³],
    the coarse particles' mask; the scene's kernel, smoothing length [m] and walls; ``sources``: ``(x, V)``
    of neighbours that are not fluid (:func:`imposed_sources`)."""
    coarse = np.asarray(coarse, dtype=bool)
    near = 0
    if coarse.any():
        d = NEAR_SURFACE_H * h
        # lambda_i is needed of the coarse particles and of those within d of one, all of them at most d
        # above the highest coarse particle: the fine band above that is skipped (half the work or more
        # while the band holds)
        where = x[:, 2] <= x[coarse, 2].max() + d
        indicator = SurfaceIndicator(x, V, kernel, h, walls, where=where, sources=sources)
        near = int(indicator.within(d, coarse).sum())
    return int((~coarse).sum()), int(coarse.sum()), near


__all__ = ["TwoBandDiagnostics", "count_bands", "body_interior", "imposed_sources", "NEAR_SURFACE_H"]
