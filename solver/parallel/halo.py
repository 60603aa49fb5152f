r"""Halo (buffer) particles: which owned particles a neighbour needs, and the per-stage exchange.

Rank ``r`` owns the particles of its slab; ``[lo_r, hi_r]`` is the x extent of
those particles at the last neighbour-table rebuild.  A destination ``i`` of
rank ``r`` interacts with sources within :math:`R` of it, and the table lists
those within :math:`R+s` at build time, so rank ``r`` needs every particle of
its neighbours with

.. math::
    lo_r - w < x_j < hi_r + w,\qquad w = R + s \ \ \text{(narrow halo)}

The halo set is frozen until the next rebuild, like the table: a particle
moves less than :math:`s/2` in that time.

Pass 2 also needs :math:`\langle\nabla\rho\rangle^L_j` of those halo
particles.  Two ways, a parameter of the distributed right-hand side:

* **narrow** (``halo_cells = 1``): exchange ``x, v, rho`` before pass 1 and
  ``<grad rho>`` after it -- two messages per neighbour and stage;
* **wide** (``halo_cells = 2``): the halo is :math:`w = 2(R+s)` wide and pass 1
  also runs on the *inner* halo (within :math:`R+s`), whose sources all lie
  in the wide halo -- one message per neighbour and stage, twice the halo
  volume, and pass 1 repeated on the inner halo rows.

Rows of the local particle arrays: ``[owned | inner L | inner R | outer L |
outer R | mirror ghosts]``; the sender orders each message inner-first.
"""
import numpy as np

from .._jit import JIT_PARALLEL, njit, prange
from .comm import LEFT, RIGHT

STATE = 7  # x(3) v(3) rho per halo particle and stage


def select(x_owned: np.ndarray, receiver_lo: float, receiver_hi: float, side: int, w_inner: float, w_outer: float):
    """Owned particles a neighbour needs: ``(indices, n_inner)``, inner ones first.

    ``x_owned`` are x coordinates; ``side`` is where the receiver lies (LEFT:
    it needs ``x < hi + w``; RIGHT: ``x > lo - w``).  An empty receiver
    (``lo = +inf, hi = -inf``) needs nothing.
    """
    if side == LEFT:
        d = x_owned - receiver_hi  # distance beyond the receiver's extent
    else:
        d = receiver_lo - x_owned
    inner = np.nonzero(d < w_inner)[0]
    outer = np.nonzero((d >= w_inner) & (d < w_outer))[0]
    return np.concatenate((inner, outer)), len(inner)


@njit(**JIT_PARALLEL)
def _pack(idx, a, b, c, buf):
    """Rows ``idx`` of the (n,3), (n,3), (n,) arrays a, b, c into ``buf`` (len(idx), 7)."""
    for k in prange(idx.shape[0]):
        i = idx[k]
        for d in range(3):
            buf[k, d] = a[i, d]
            buf[k, 3 + d] = b[i, d]
        buf[k, 6] = c[i]


@njit(**JIT_PARALLEL)
def _unpack(rows, buf, a, b, c):
    for k in prange(rows.shape[0]):
        i = rows[k]
        for d in range(3):
            a[i, d] = buf[k, d]
            b[i, d] = buf[k, 3 + d]
        c[i] = buf[k, 6]


@njit(**JIT_PARALLEL)
def _gather3(idx, a, buf):
    for k in prange(idx.shape[0]):
        i = idx[k]
        for d in range(3):
            buf[k, d] = a[i, d]


@njit(**JIT_PARALLEL)
def _scatter3(rows, buf, a):
    for k in prange(rows.shape[0]):
        i = rows[k]
        for d in range(3):
            a[i, d] = buf[k, d]


class Halo:
    """Send lists and receive layout of one rank, fixed between two table rebuilds.

    Parameters
    ----------
    send : [indices to LEFT, indices to RIGHT] into the owned rows (inner first)
    recv_inner, recv_total : per side, counts of inner / all halo particles received
    n_owned : number of owned rows
    """

    def __init__(self, send, send_inner, recv_inner, recv_total, n_owned):
        self.send = send
        self.send_inner = send_inner
        self.n_owned = n_owned
        self.n_inner = int(recv_inner[LEFT] + recv_inner[RIGHT])
        self.n_halo = int(recv_total[LEFT] + recv_total[RIGHT])
        # destination rows of each received message: inner part, then outer part
        rows = []
        inner_at = n_owned
        outer_at = n_owned + self.n_inner
        for s in (LEFT, RIGHT):
            ni, nt = int(recv_inner[s]), int(recv_total[s])
            rows.append(np.concatenate((np.arange(inner_at, inner_at + ni), np.arange(outer_at, outer_at + nt - ni))))
            inner_at += ni
            outer_at += nt - ni
        self.rows = rows
        self.recv_total = [int(recv_total[s]) for s in (LEFT, RIGHT)]
        self._send_buf = [np.empty((len(send[s]), STATE)) for s in (LEFT, RIGHT)]
        self._recv_buf = [np.empty((self.recv_total[s], STATE)) for s in (LEFT, RIGHT)]
        self._send_g = [np.empty((len(send[s]), 3)) for s in (LEFT, RIGHT)]
        self._recv_g = [np.empty((self.recv_total[s], 3)) for s in (LEFT, RIGHT)]

    def exchange_state(self, ex, x, v, rho) -> None:
        """Refresh ``x, v, rho`` of the halo rows from the neighbours' owned rows (in place)."""
        # packing with compiled parallel loops: numpy fancy indexing cost ~180 ns per particle here,
        # which at 16 ranks would be ~10 % of a step (docs/performance.md, scaling model)
        for s in (LEFT, RIGHT):
            _pack(self.send[s], x, v, rho, self._send_buf[s])
        ex.exchange(self._send_buf, self._recv_buf, tag=10)
        for s in (LEFT, RIGHT):
            _unpack(self.rows[s], self._recv_buf[s], x, v, rho)

    def exchange_gradient(self, ex, grad) -> None:
        """Narrow halo: copy the neighbours' ``<grad rho>`` of the halo particles into their rows."""
        for s in (LEFT, RIGHT):
            _gather3(self.send[s], grad, self._send_g[s])
        ex.exchange(self._send_g, self._recv_g, tag=11)
        for s in (LEFT, RIGHT):
            _scatter3(self.rows[s], self._recv_g[s], grad)

    def exchange_rows(self, ex, values: np.ndarray) -> list:
        """Send any per-particle float64 rows (e.g. masses, shape (n, k)) once; returns per-side arrays."""
        k = values.shape[1]
        send = [np.ascontiguousarray(values[self.send[s]]) for s in (LEFT, RIGHT)]
        recv = [np.empty((self.recv_total[s], k)) for s in (LEFT, RIGHT)]
        ex.exchange(send, recv, tag=12)
        return recv
