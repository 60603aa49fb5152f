r"""Global diagnostics of the fluid state.

Energies [J]: kinetic :math:`\tfrac12\sum m|\mathbf u|^2`, potential
:math:`-\sum m\,\mathbf g\cdot\mathbf r`, elastic :math:`\sum m\,e(\rho)` with the
linear-EOS specific energy of :mod:`solver.terms.eos`.  Their sum is the
mechanical energy that the delta-SPH dissipative terms may only decrease
(Antuono et al. 2015).
"""
import numpy as np

COLUMNS = [
    "step", "time", "dt", "kinetic_energy", "potential_energy", "elastic_energy", "total_energy",
    "mass", "momentum_x", "momentum_y", "momentum_z", "max_speed", "max_density_deviation",
    "gradient_fallbacks", "wall_corrections", "n_fluid", "n_ghost",
]
UNITS = {
    "time": "s", "dt": "s", "kinetic_energy": "J", "potential_energy": "J", "elastic_energy": "J",
    "total_energy": "J", "mass": "kg", "momentum_x": "kg m/s", "momentum_y": "kg m/s",
    "momentum_z": "kg m/s", "max_speed": "m/s", "max_density_deviation": "1",
}


def body_columns(names):
    """Diagnostics columns of the pressure force [N] and moment [N m] on each body."""
    return [f"{q}_{name}_{a}" for name in names for q in ("force", "moment") for a in "xyz"]


def body_units(names):
    return {c: ("N" if c.startswith("force") else "N m") for c in body_columns(names)}


def body_values(forces) -> dict:
    """Columns of :func:`body_columns` from ``{name: (force, moment)}``."""
    row = {}
    for name, (f, m) in forces.items():
        for a, k in enumerate("xyz"):
            row[f"force_{name}_{k}"] = float(f[a])
            row[f"moment_{name}_{k}"] = float(m[a])
    return row


def measure(step, time, dt, fluid, gravity, eos, fallbacks, n_ghost, wall_corrections=0) -> dict:
    """One row of the diagnostics table for the current state."""
    m = fluid.m
    speed2 = np.einsum("ij,ij->i", fluid.v, fluid.v)
    ek = 0.5 * float(np.dot(m, speed2))
    ep = -float(np.dot(m, fluid.x @ np.asarray(gravity, dtype=float)))
    ee = eos.elastic_energy(fluid.rho, m)
    mom = m @ fluid.v
    return {
        "step": step, "time": time, "dt": dt,
        "kinetic_energy": ek, "potential_energy": ep, "elastic_energy": ee, "total_energy": ek + ep + ee,
        "mass": float(m.sum()), "momentum_x": float(mom[0]), "momentum_y": float(mom[1]),
        "momentum_z": float(mom[2]), "max_speed": float(np.sqrt(speed2.max())),
        "max_density_deviation": float(np.abs(fluid.rho / eos.rho0 - 1.0).max()),
        "gradient_fallbacks": int(fallbacks), "wall_corrections": int(wall_corrections), "n_fluid": fluid.n, "n_ghost": int(n_ghost),
    }
