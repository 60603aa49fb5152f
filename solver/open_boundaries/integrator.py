"""RK4 for a fluid whose particle count changes: stage times for the imposed rows, buffers with spare capacity."""
from ..integrators import RK4
from .counts import GrowingArrays


class OpenRK4(RK4):
    """:class:`~solver.integrators.RK4` that sets ``clock.time`` to each stage's time
    (t, t + dt/2, t + dt/2, t + dt; the imposed buffer rows are evaluated there) and keeps its
    stage buffers with spare capacity, so the count changes at rebuilds reallocate nothing.

    ``t0`` [s] must be set to the step's start time before ``first_stage``.
    """

    def __init__(self, clock):
        self.clock = clock
        self.t0 = 0.0
        self._store = GrowingArrays({"acc": ((3,), float), "drho": ((), float), "sx": ((3,), float),
                                     "sv": ((3,), float), "sr": ((), float), "x": ((3,), float),
                                     "v": ((3,), float), "r": ((), float)})

    def allocate(self, n: int) -> None:
        for k, a in self._store.resize(n).items():
            setattr(self, k, a)
        self.n = n

    def first_stage(self, fluid, rhs) -> None:
        self.clock.time = self.t0
        super().first_stage(fluid, rhs)

    def finish_step(self, fluid, rhs, dt: float, before_stage=None) -> None:
        times = iter((self.t0 + 0.5 * dt, self.t0 + 0.5 * dt, self.t0 + dt))

        def stage(x_stage):
            self.clock.time = next(times)
            if before_stage is not None:
                before_stage(x_stage)

        super().finish_step(fluid, rhs, dt, before_stage=stage)
        self.clock.time = self.t0 + dt
