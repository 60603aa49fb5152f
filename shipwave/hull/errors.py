"""Error type of the hull stage: one paragraph naming the input, the problem and the fix.

Every bad input of ``shipwave hull`` (a file that is missing, unreadable, in an
unsupported format, empty, degenerate, open, in the wrong units, not crossing
the waterline, or a bad option) raises :class:`HullError`; the command line
prints ``str(err)`` and exits with code 2, never a traceback::

    Hull file hull.stl: the mesh is not closed: 12 boundary edges in 1 open
    loop (perimeter 0.84 m, z in [0, 0.03] m). Fix: close the hole in your mesh
    tool, or pass --open-sheet if the body is meant to be an open wall.
"""
from __future__ import annotations

__all__ = ["HullError", "require_trimesh", "HULL_EXTRA_FIX"]

HULL_EXTRA_FIX = "install the hull extra: pip install -e '.[hull]'"


class HullError(Exception):
    """A hull input cannot be used; ``str(err)`` is the full user-facing paragraph.

    Parameters
    ----------
    subject : str
        What is wrong, e.g. ``"Hull file hull.stl"`` or ``"option --element-size"``.
    problem : str
        What was found (with numbers).
    fix : str
        How to fix it.
    """

    def __init__(self, subject: str, problem: str, fix: str) -> None:
        self.subject = subject
        self.problem = problem
        self.fix = fix
        super().__init__(f"{subject}: {problem.rstrip('.')}. Fix: {fix.rstrip('.')}.")


def require_trimesh():
    """Import trimesh lazily (about 1 s) with the install hint if it is missing.

    Returns
    -------
    module
        The ``trimesh`` module.

    Raises
    ------
    HullError
        If trimesh (or networkx, which its repair functions need) is not installed.
    """
    try:
        import networkx  # noqa: F401  (trimesh.repair.fix_winding needs it; fail here, clearly)
        import trimesh
    except ImportError as exc:
        raise HullError("shipwave hull", f"a package of the hull stage is missing ({exc})",
                        HULL_EXTRA_FIX) from None
    return trimesh
