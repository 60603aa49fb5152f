"""The only module of the solver that imports mpi4py: reductions and the two-neighbour exchange.

Everything here works on numpy buffers (mpi4py's upper-case, buffer-based
calls: no pickling on the per-stage path).  Each call records its wall time
and message count, so the driver can report the share of the step spent in
communication -- which includes the time a rank waits for a slower neighbour
(load imbalance shows up here).
"""
import time

import numpy as np
from mpi4py import MPI

LEFT, RIGHT = 0, 1


def world():
    """``MPI.COMM_WORLD`` (mpi4py initialises MPI when this module is imported)."""
    return MPI.COMM_WORLD


def allreduce_max(comm, value: float) -> float:
    return comm.allreduce(float(value), op=MPI.MAX)


def allreduce_sum(comm, values: np.ndarray) -> np.ndarray:
    """Element-wise sum over ranks of a float64 vector."""
    values = np.ascontiguousarray(values, dtype=np.float64)
    out = np.empty_like(values)
    comm.Allreduce(values, out, op=MPI.SUM)
    return out


def allreduce_max_vec(comm, values: np.ndarray) -> np.ndarray:
    values = np.ascontiguousarray(values, dtype=np.float64)
    out = np.empty_like(values)
    comm.Allreduce(values, out, op=MPI.MAX)
    return out


class NeighbourExchange:
    """Point-to-point traffic with the two adjacent ranks of a slab decomposition.

    ``exchange(send, recv)`` posts the receives from and the sends to the left
    (rank - 1) and right (rank + 1) neighbours at once and waits for all four,
    so both directions overlap; the first and last rank simply have no
    partner on one side.  Buffers are contiguous numpy arrays whose sizes both
    sides know (counts are exchanged first with :meth:`exchange_counts`).
    """

    def __init__(self, comm):
        self.comm = comm
        self.rank = comm.Get_rank()
        self.size = comm.Get_size()
        self.partner = (self.rank - 1 if self.rank > 0 else None,
                        self.rank + 1 if self.rank < self.size - 1 else None)
        self.seconds = 0.0
        self.messages = 0  # messages sent by this rank
        self.bytes = 0  # bytes sent by this rank

    def exchange(self, send, recv, tag=0) -> None:
        """Send ``send[side]`` to and receive ``recv[side]`` from each existing neighbour."""
        t0 = time.perf_counter()
        reqs = []
        for side in (LEFT, RIGHT):
            p = self.partner[side]
            if p is None:
                continue
            reqs.append(self.comm.Irecv(recv[side], source=p, tag=tag))
        for side in (LEFT, RIGHT):
            p = self.partner[side]
            if p is None:
                continue
            reqs.append(self.comm.Isend(send[side], dest=p, tag=tag))
            self.messages += 1
            self.bytes += send[side].nbytes
        MPI.Request.Waitall(reqs)
        self.seconds += time.perf_counter() - t0

    def exchange_counts(self, counts, tag=1):
        """Exchange small int64 vectors (one per side); returns what each neighbour sent (zeros if none)."""
        send = [np.ascontiguousarray(c, dtype=np.int64) for c in counts]
        recv = [np.zeros_like(c) for c in send]
        self.exchange(send, recv, tag=tag)
        return recv

    def exchange_float(self, values, tag=2):
        """Exchange small float64 vectors (one per side); returns the neighbours' (NaN if none)."""
        send = [np.ascontiguousarray(v, dtype=np.float64) for v in values]
        recv = [np.full_like(v, np.nan) for v in send]
        self.exchange(send, recv, tag=tag)
        return recv


def alltoallv_rows(comm, rows: np.ndarray, dest: np.ndarray) -> np.ndarray:
    """Send each row of a 2D float64 array to the rank ``dest[i]``; returns the rows received.

    Used by rebalancing, where a particle may move to any rank; rows arrive
    grouped by source rank, in their original order within a source.
    """
    size = comm.Get_size()
    width = rows.shape[1]
    order = np.argsort(dest, kind="stable")
    send = np.ascontiguousarray(rows[order])
    scount = np.bincount(dest, minlength=size).astype(np.int64)
    rcount = np.empty(size, dtype=np.int64)
    comm.Alltoall(scount, rcount)
    recv = np.empty((int(rcount.sum()), width), dtype=np.float64)
    sdisp = np.concatenate(([0], np.cumsum(scount)[:-1])) * width
    rdisp = np.concatenate(([0], np.cumsum(rcount)[:-1])) * width
    comm.Alltoallv([send, (scount * width, sdisp), MPI.DOUBLE], [recv, (rcount * width, rdisp), MPI.DOUBLE])
    return recv


def allgather_rows(comm, rows: np.ndarray) -> np.ndarray:
    """Every rank's rows of a 2D float64 array, concatenated in rank order, on every rank."""
    rows = np.ascontiguousarray(rows, dtype=np.float64)
    width = rows.shape[1]
    counts = np.array(comm.allgather(rows.shape[0]), dtype=np.int64)
    out = np.empty((int(counts.sum()), width), dtype=np.float64)
    disp = np.concatenate(([0], np.cumsum(counts)[:-1])) * width
    comm.Allgatherv(rows, [out, (counts * width, disp), MPI.DOUBLE])
    return out
