"""One numba thread for these small runs: on a loaded 2-core machine each parallel region of a
few thousand rows costs more in thread wake-ups than its work (measured: 18 ms per RHS load with
the default threads under load 8, 0.4 ms with one), and these tests check bookkeeping, not speed."""
import numba
import pytest


@pytest.fixture(autouse=True, scope="module")
def _one_thread():
    n = numba.get_num_threads()
    numba.set_num_threads(1)
    yield
    numba.set_num_threads(n)
