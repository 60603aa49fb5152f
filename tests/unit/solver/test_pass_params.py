"""The passes take the terms' parameters as a tuple of floats (``RightHandSide.pass_params``: the values
stay in registers inside the neighbour loop) and give, bit for bit, the rates they give from the
parameter array itself: the change is one of speed, not of arithmetic."""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "benchmarks"))
from reference_gather import jittered_cube, seed_pass2  # noqa: E402

from solver.neighbours import build_table  # noqa: E402


def test_parameter_tuple_gives_the_parameter_array_rates_bit_for_bit():
    cs, rng = jittered_cube(10, seed=2)
    x, n, V, v, rho, p, h, R = (cs[k] for k in ("x", "n", "V", "v", "rho", "p", "h", "R"))
    grad = rng.normal(size=(n, 3))
    force_pass, par = seed_pass2(h, cs["c0"], cs["rho0"])
    assert isinstance(par, tuple) and all(isinstance(q, float) for q in par)
    tab = build_table(x, x, 1.05 * R)
    out = {}
    for name, params in (("tuple", par), ("array", np.array(par))):
        drho, acc, npairs = np.zeros(n), np.zeros((n, 3)), np.zeros(n, dtype=np.int64)
        force_pass(n, x, v, rho, p, V, grad, *tab.arrays(), 1 / h, R * R, params, drho, acc, npairs)
        out[name] = (drho, acc, npairs)
    for a, b in zip(out["tuple"], out["array"]):
        np.testing.assert_array_equal(a, b)
    assert np.abs(out["tuple"][1]).max() > 0.0 and out["tuple"][2].min() > 0
