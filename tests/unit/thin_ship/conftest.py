"""Shared hulls of the thin-ship tests (L = 1, g = 1)."""
import pytest

from shipwave.thin_ship.hulls import ElementHull, WigleyHull


@pytest.fixture(scope="session")
def standard():
    """ITTC standard Wigley, B/L = 0.1, T/L = 0.0625."""
    return WigleyHull(1.0, 0.1, 0.0625)


@pytest.fixture(scope="session")
def alliance():
    """Wigley with the seed's Alliance ratios, B/L = 0.186, T/L = 0.063."""
    return WigleyHull(1.0, 0.186, 0.063)


@pytest.fixture(scope="session")
def wigley_file(tmp_path_factory):
    """A standard-Wigley hull file of the hull stage (midship at x = 0 in the file), element size L/50."""
    from shipwave.hull.build import make_body
    from shipwave.hull.io import write_elements

    path = tmp_path_factory.mktemp("hull") / "wigley.h5"
    write_elements(path, make_body("wigley", element_size=0.02, L=1.0, B=0.1, T=0.0625))
    return path


@pytest.fixture(scope="session")
def mesh_hull(wigley_file):
    from shipwave.hull.io import read_elements

    return ElementHull(read_elements(wigley_file))
