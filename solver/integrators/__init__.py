"""Time integrators (pure functions of the state and a right-hand side)."""
from .rk4 import RK4

__all__ = ["RK4"]
