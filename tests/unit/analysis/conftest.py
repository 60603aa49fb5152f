"""Synthetic wave fields with known answers for the ship-wave analyses (L = 1, g = 1)."""
import numpy as np
import pytest

FN = 0.316
K0 = 1.0 / FN**2  # g/U^2 with L = g = 1
SPACING = 0.02


def kelvin_source(x, y, k0=K0, depth=0.5 / K0, t_max=5.0, dt=0.02):
    r"""Far field of a submerged Kelvin source at the origin by direct summation over the wave directions:
    zeta = sum_theta sec^3 theta exp(-k0 h sec^2 theta) cos(k0 sec^2 theta (x cos theta + y sin theta)),
    with t = tan theta (sec^3 dtheta = sqrt(1+t^2) dt, phase k0 sqrt(1+t^2) (x + y t)); Havelock 1932.
    Without the Heaviside factor the field is point-symmetric (a mirror wedge upstream); only x > 0 is used."""
    t = np.arange(-t_max, t_max + dt / 2, dt)
    s = np.sqrt(1 + t * t)
    w = np.exp(-k0 * depth * s * s) * s * dt
    X, Y = np.meshgrid(x, y)
    out = np.zeros(X.shape)
    for i in range(0, t.size, 64):
        ph = k0 * s[i:i + 64, None, None] * (X[None] + Y[None] * t[i:i + 64, None, None])
        out += np.tensordot(w[i:i + 64], np.cos(ph), axes=1)
    return out


def straight_crests(x, y, angle_deg, x0=1.0, wavelength=0.25, width=0.4):
    """A wave group whose leading crest is the straight line x = x0 + |y| cot(angle) (both sides):
    eta = exp(-(xi/width)^2) cos(2 pi xi / wavelength), xi = x - x0 - |y| cot(angle)."""
    X, Y = np.meshgrid(x, y)
    xi = X - x0 - np.abs(Y) / np.tan(np.radians(angle_deg))
    return np.exp(-(xi / width) ** 2) * np.cos(2 * np.pi * xi / wavelength)


@pytest.fixture(scope="session")
def kelvin_field():
    """(x, y, eta) of the Kelvin source on x in [-0.2, 3], y in [-0.9, 0.9], spacing 0.02 (about 0.2 s)."""
    x = np.arange(-0.2, 3.0 + SPACING / 2, SPACING)
    y = np.arange(-0.9, 0.9 + SPACING / 2, SPACING)
    return x, y, kelvin_source(x, y)
