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


#: per body: the pressure integral -sum p_s S n [N], its moment [N m], and the reaction force [N] (the force
#: the body's terms put on the fluid, reversed: solver.rhs.body_reaction)
BODY_QUANTITIES = ("force", "moment", "reaction")


def body_columns(names):
    """Diagnostics columns of the pressure force [N], its moment [N m] and the reaction force [N] on each body."""
    return [f"{q}_{name}_{a}" for name in names for q in BODY_QUANTITIES for a in "xyz"]


def body_units(names):
    return {c: ("N m" if c.startswith("moment") else "N") for c in body_columns(names)}


def body_values(forces) -> dict:
    """Columns of :func:`body_columns` from ``{name: (force, moment, reaction)}``."""
    row = {}
    for name, values in forces.items():
        for q, vec in zip(BODY_QUANTITIES, values):
            for a, k in enumerate("xyz"):
                row[f"{q}_{name}_{k}"] = float(vec[a])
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
