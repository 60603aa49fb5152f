"""Output layer of the solver: snapshots, XDMF index, diagnostics, run record.

All files are written atomically (temporary file in the same directory,
fsync, ``os.replace``), so an interrupted run never leaves a partial file.
"""

from .atomic import atomic_path, to_jsonable, write_json_atomic, write_text_atomic
from .diagnostics import DiagnosticsWriter, read_diagnostics
from .run_record import RunRecord, git_revision, provenance, utc_now
from .snapshot import REQUIRED_FIELDS, SnapshotEntry, SnapshotWriter, read_snapshot
from .xdmf import GridSpec, write_xdmf, xdmf_number_type

__all__ = [
    "atomic_path", "write_text_atomic", "write_json_atomic", "to_jsonable",
    "SnapshotWriter", "SnapshotEntry", "read_snapshot", "REQUIRED_FIELDS",
    "write_xdmf", "GridSpec", "xdmf_number_type",
    "DiagnosticsWriter", "read_diagnostics",
    "provenance", "git_revision", "RunRecord", "utc_now",
]
