"""Diagnostics columns of an open channel: particle counts and mass fluxes through the inlet and outlet.

Counters are cumulative since t = 0 (no information is lost when rows are
written less often than every step); the fluxes are the mass that crossed
each plane since the previous row divided by the elapsed time.
"""
COLUMNS = [
    "n_inflow_buffer", "n_outflow_buffer", "created", "deleted", "entered", "left", "backflow",
    "mass_in", "mass_out", "mass_flux_in", "mass_flux_out", "stream_velocity", "n_damped",
]
UNITS = {"mass_in": "kg", "mass_out": "kg", "mass_flux_in": "kg/s", "mass_flux_out": "kg/s",
         "stream_velocity": "m/s"}


class FluxMeter:
    """Turns the cumulative masses of :class:`~.channel.OpenBoundaries` into per-row rates."""

    CHECKPOINT_STATE = ("last",)  # solver.checkpoint

    def __init__(self):
        self.last = None  # (time, mass_in, mass_out)

    def row(self, open_state, time, n_damped) -> dict:
        t, mi, mo = time, open_state.mass_in, open_state.mass_out
        if self.last is None or t <= self.last[0]:
            fin = fout = 0.0
        else:
            dt = t - self.last[0]
            fin, fout = (mi - self.last[1]) / dt, (mo - self.last[2]) / dt
        self.last = (t, mi, mo)
        tot = open_state.totals
        return {
            "n_inflow_buffer": open_state.inflow.n, "n_outflow_buffer": open_state.outflow.n,
            "created": tot["created"], "deleted": tot["deleted"], "entered": tot["entered"],
            "left": tot["left"], "backflow": tot["backflow"],
            "mass_in": mi, "mass_out": mo, "mass_flux_in": fin, "mass_flux_out": fout,
            "stream_velocity": open_state.velocity(time), "n_damped": int(n_damped),
        }
