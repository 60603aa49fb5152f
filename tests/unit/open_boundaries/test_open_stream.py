"""The ramped stream: U(t), its derivative and its integral against quadrature and finite differences."""
import math

import pytest
from scipy.integrate import quad

from solver.open_boundaries import RampedStream


@pytest.mark.parametrize("T", [0.0, 0.7])
def test_displacement_is_the_integral_of_the_velocity(T):
    s = RampedStream(1.3, T)
    for t in (0.0, 0.1, 0.35, 0.69, 0.7, 1.0, 2.5):
        ref, _ = quad(s.velocity, 0.0, t, points=[T] if 0 < T < t else None, epsabs=1e-13)
        assert s.displacement(t) == pytest.approx(ref, abs=1e-12)


def test_acceleration_is_the_derivative_and_vanishes_at_both_ends():
    s = RampedStream(2.0, 0.5)
    eps = 1e-6
    for t in (0.05, 0.2, 0.25, 0.45):
        fd = (s.velocity(t + eps) - s.velocity(t - eps)) / (2 * eps)
        assert s.acceleration(t) == pytest.approx(fd, rel=1e-6)
    assert s.acceleration(0.0) == 0.0 and s.acceleration(0.5) == 0.0
    assert s.velocity(0.0) == 0.0 and s.velocity(0.5) == 2.0 and s.velocity(3.0) == 2.0
    # the peak frame acceleration of the sin^2 ramp is pi U / (2 T) at mid-ramp
    assert s.acceleration(0.25) == pytest.approx(math.pi * 2.0 / (2 * 0.5), rel=1e-12)
    assert s.displacement(2.0) == pytest.approx(2.0 * (2.0 - 0.25), rel=1e-12)


@pytest.mark.parametrize("U, T", [(0.0, 0.1), (-1.0, 0.1), (1.0, -0.1), (math.nan, 0.0)])
def test_bad_stream_is_refused(U, T):
    with pytest.raises(ValueError):
        RampedStream(U, T)
