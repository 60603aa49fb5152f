"""Shared helpers for term classes: scene constants and the factory cache."""
from dataclasses import dataclass
from functools import lru_cache


@dataclass(frozen=True)
class Constants:
    """Scene-wide constants a term may need to form its coefficients (SI units)."""

    h: float  # smoothing length [m]
    c0: float  # artificial sound speed [m/s]
    rho0: float  # reference density [kg/m^3]


def cached_factory(fn):
    """Cache a ``make_pair(offset)`` factory so equal scenes share compiled code."""
    return staticmethod(lru_cache(maxsize=None)(fn))


class PairTerm:
    """Defaults of a pair term: no parameters, no need for the renormalised gradient (pass 1)."""

    n_params = 0
    needs_gradient = False
    #: divided by the wall Shepard factor gamma_i next to boundary-integral walls (Ferrand et al. 2013)
    shepard_renormalised = False

    def param_values(self, c: Constants):
        return []
