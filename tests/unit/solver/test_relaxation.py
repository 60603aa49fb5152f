"""Damped relaxation at rest before t = 0 (solver/relaxation.py: the remedy for the lattice-start mismatch
next to a body, measured in docs/validation.md).

Reference: u <- u exp(-dt/tau) after each step, every term on.  The lattice start next to a body
is not an equilibrium (0.51 g on the first layer with the symmetric form, test_body_rhs.py);
relaxation must move the particles towards the balance of forces and leave them nearly at rest,
with ids, masses and the scene's terms unchanged.
"""
import math

import numpy as np
import pytest

from solver.relaxation import damp_velocities, relax

from test_body_rhs import G, evaluate, tank_scene


def test_damping_is_the_exact_exponential():
    v = np.array([[1.0, -2.0, 0.5]])
    damp_velocities(v, 0.01, 0.02)
    assert np.allclose(v, np.array([[1.0, -2.0, 0.5]]) * math.exp(-0.5), rtol=1e-15)


@pytest.fixture(scope="module")
def relaxed():
    scene = tank_scene("symmetric")
    tau = 10 * scene.h / scene.eos.c0
    return scene, tau, relax(scene, 0.15, tau)


def test_relaxation_keeps_particles_and_scene(relaxed):
    scene, _, (out, rec) = relaxed
    assert out.fluid.n == scene.fluid.n
    order = np.argsort(out.fluid.id)
    assert np.array_equal(out.fluid.id[order], scene.fluid.id)
    assert np.array_equal(out.fluid.m[order], scene.fluid.m)
    assert out.pair_terms == scene.pair_terms and out.bodies is scene.bodies and out.walls is scene.walls
    assert rec["duration_s"] == 0.15 and rec["steps"] > 10


def test_relaxation_leaves_the_particles_nearly_at_rest_closer_to_balance(relaxed):
    scene, tau, (out, rec) = relaxed
    # the kinetic energy the lattice start releases is damped away (peak -> end)
    assert rec["kinetic_energy_end_J"] < 0.2 * rec["kinetic_energy_peak_J"]
    assert 0.01 < rec["max_shift_over_dx"] < 0.5  # the first layers moved, by a fraction of dx
    rhs0, _, acc0 = evaluate(scene)
    rhs1, _, acc1 = evaluate(out)
    near0 = np.diff(rhs0.bodies.to_elements.start) > 0
    near1 = np.diff(rhs1.bodies.to_elements.start) > 0
    a0 = np.linalg.norm(acc0[near0], axis=1).max() / G
    a1 = np.linalg.norm(acc1[near1], axis=1).max() / G
    assert a1 < 0.5 * a0, (a0, a1)


def test_relaxation_refuses_nonpositive_times():
    with pytest.raises(ValueError, match="duration > 0"):
        relax(tank_scene("symmetric"), 0.0, 0.01)
