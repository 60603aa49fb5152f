"""O(N^2) neighbour pairs: the slow, obvious reference for the tests."""
import numpy as np


def brute_force_pairs(x_dest: np.ndarray, x_src: np.ndarray, radius: float):
    """Sorted list of (i, j) with ``|x_dest[i] - x_src[j]| < radius`` (self pairs included)."""
    pairs = []
    r2 = radius * radius
    for i in range(x_dest.shape[0]):
        d2 = ((x_src - x_dest[i]) ** 2).sum(axis=1)
        for j in np.nonzero(d2 < r2)[0]:
            pairs.append((i, int(j)))
    return sorted(pairs)
