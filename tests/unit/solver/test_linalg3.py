"""Closed-form symmetric 3x3 inverse and smallest eigenvalue against numpy."""
import numpy as np

from solver.rhs.linalg3 import sym3_inverse, sym3_min_eigenvalue


def test_against_numpy():
    rng = np.random.default_rng(4)
    for _ in range(200):
        a = rng.normal(size=(3, 3))
        s = a @ a.T + rng.uniform(0, 0.5) * np.eye(3)
        e = (s[0, 0], s[0, 1], s[0, 2], s[1, 1], s[1, 2], s[2, 2])
        det, i00, i01, i02, i11, i12, i22 = sym3_inverse(*e)
        inv = np.array([[i00, i01, i02], [i01, i11, i12], [i02, i12, i22]])
        assert np.allclose(inv @ s, np.eye(3), atol=1e-8)
        assert abs(det - np.linalg.det(s)) < 1e-9 * max(1, abs(det))
        assert abs(sym3_min_eigenvalue(*e) - np.linalg.eigvalsh(s)[0]) < 1e-9 * np.abs(s).max()


def test_diagonal_and_degenerate():
    assert sym3_min_eigenvalue(3.0, 0.0, 0.0, 1.0, 0.0, 2.0) == 1.0
    assert abs(sym3_min_eigenvalue(1.0, 1.0, 1.0, 1.0, 1.0, 1.0)) < 1e-12  # rank one: two zero eigenvalues
    assert sym3_inverse(1.0, 1.0, 1.0, 1.0, 1.0, 1.0)[0] == 0.0
