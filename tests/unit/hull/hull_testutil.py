"""Shared helpers of the hull-stage tests (a uniquely named module, not a conftest)."""
from __future__ import annotations

import contextlib
import io

import numpy as np

from shipwave.cli import main as shipwave_main


def run_cli(*argv):
    """Run ``shipwave hull ARGV`` in-process; returns (exit code, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = shipwave_main(["hull", *map(str, argv)])
        except SystemExit as exc:  # argparse usage errors
            code = exc.code
    return code, out.getvalue(), err.getvalue()


def one_paragraph(text):
    """The message is a single line/paragraph (no traceback)."""
    body = text.strip()
    return body and "Traceback" not in body and "\n\n" not in body


def signed_volume(V, F):
    tri = V[F]
    return float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6.0)


def box_triangles(lo=(0.0, 0.0, -0.5), hi=(1.0, 0.6, 0.25)):
    """The 12-triangle box of trimesh, outward."""
    import trimesh

    m = trimesh.creation.box(bounds=np.array([lo, hi], dtype=float))
    return np.asarray(m.vertices, float), np.asarray(m.faces, np.int64)


def write_mesh(path, V, F):
    import trimesh

    trimesh.Trimesh(V, F, process=False).export(str(path))
    return path
