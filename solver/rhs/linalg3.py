"""Closed-form linear algebra for symmetric 3x3 matrices (no LAPACK in the pair loop).

A symmetric matrix is passed as its six unique entries
``(a00, a01, a02, a11, a12, a22)``.
"""
import math

from .._jit import JIT_INLINE, njit


@njit(**JIT_INLINE)
def sym3_inverse(a00, a01, a02, a11, a12, a22):
    """Inverse by the adjugate; returns ``(det, i00, i01, i02, i11, i12, i22)``."""
    c00 = a11 * a22 - a12 * a12
    c01 = a02 * a12 - a01 * a22
    c02 = a01 * a12 - a02 * a11
    det = a00 * c00 + a01 * c01 + a02 * c02
    if det == 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    inv = 1.0 / det
    c11 = a00 * a22 - a02 * a02
    c12 = a01 * a02 - a00 * a12
    c22 = a00 * a11 - a01 * a01
    return det, c00 * inv, c01 * inv, c02 * inv, c11 * inv, c12 * inv, c22 * inv


@njit(**JIT_INLINE)
def sym3_min_eigenvalue(a00, a01, a02, a11, a12, a22):
    """Smallest eigenvalue by the trigonometric method (Smith 1961, CACM 4:168)."""
    p1 = a01 * a01 + a02 * a02 + a12 * a12
    q = (a00 + a11 + a22) / 3.0
    if p1 <= 1e-30 * (q * q + 1e-300):
        return min(a00, min(a11, a22))
    b00 = a00 - q
    b11 = a11 - q
    b22 = a22 - q
    p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * p1
    p = math.sqrt(p2 / 6.0)
    # det(B / p) / 2, clipped to [-1, 1] against round-off
    detb = b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02) + a02 * (a01 * a12 - b11 * a02)
    r = detb / (2.0 * p * p * p)
    r = max(-1.0, min(1.0, r))
    phi = math.acos(r) / 3.0
    # eigenvalues q + 2p cos(phi + 2k pi/3); the smallest is k = 1
    return q + 2.0 * p * math.cos(phi + 2.0 * math.pi / 3.0)
