"""Blow-up guard: stop a run whose state is no longer physical, saying why."""
import numpy as np


class BlowUpError(RuntimeError):
    """The state became non-finite, too compressed, or particles left the domain."""

    def __init__(self, step, time, cause, ids):
        self.step, self.time, self.cause = step, time, cause
        self.all_ids = ids
        self.ids = [int(i) for i in ids[:10]]
        more = "" if len(ids) <= 10 else f" (and {len(ids) - 10} more)"
        super().__init__(
            f"Run stopped at step {step}, t = {time:.6g} s: {cause}; particle ids {self.ids}{more}. "
            "The last good state was written as a snapshot. Typical fixes: a smaller CFL, a larger "
            "sound speed c0 (physics.c0 or physics.u_max), a finer dx, or checking the initial layout."
        )


def check_state(step, time, fluid, rho0, density_bound, walls, domain_lo, domain_hi, initial=False):
    """Raise :class:`BlowUpError` if the state is not finite, too compressed or outside the domain.

    With ``initial=True`` the message says that the *initial* layout is at fault (e.g. a sound speed
    so low that the hydrostatic start already exceeds the density bound)."""
    try:
        _check(step, time, fluid, rho0, density_bound, walls, domain_lo, domain_hi)
    except BlowUpError as exc:
        if initial:
            raise BlowUpError(step, time, "the initial state already fails the check: " + exc.cause, exc.all_ids)
        raise


def _check(step, time, fluid, rho0, density_bound, walls, domain_lo, domain_hi):
    finite = np.isfinite(fluid.x).all(axis=1) & np.isfinite(fluid.v).all(axis=1) & np.isfinite(fluid.rho)
    if not finite.all():
        raise BlowUpError(step, time, "non-finite position, velocity or density (NaN/inf)", fluid.id[~finite])
    dev = np.abs(fluid.rho - rho0) / rho0
    bad = dev > density_bound
    if bad.any():
        raise BlowUpError(
            step, time, f"|rho - rho0|/rho0 = {dev.max():.3g} exceeds the bound {density_bound:g}", fluid.id[bad]
        )
    out = (fluid.x < domain_lo).any(axis=1) | (fluid.x > domain_hi).any(axis=1)
    if walls is not None:
        out[walls.outside(fluid.x)] = True
    if out.any():
        raise BlowUpError(step, time, "particles left the domain (crossed a wall or the domain box)", fluid.id[out])
