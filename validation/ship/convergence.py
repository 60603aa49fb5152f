"""Error against run time for a ship case at several resolutions: the hull-profile error and Cw of each
``validation/ship/run.py`` result, the observed order of the profile error and the resolution a target
error would need.

Usage (from the repository root), with the metrics.json of each resolution:

    python validation/ship/convergence.py results/validation/ship/wigley_fn0316_s2/metrics.json ... \
        [--target 0.15] --out validation/ship/metrics.json

The profile error is the RMS of the SPH profile minus the U. Tokyo profile over the experiment's bow peak
(``shipwave compare hull-profile``, metric ``nrms_profile_ut``).  With e = C (dx)^p fitted by least squares
in log-log over the resolutions, the observed order is p and the spacing for ``--target`` is
dx_t = dx_finest (target / e_finest)^(1/p) (reported only for p > 0: an error that does not fall with dx
extrapolates to nothing).  Fewer than two resolutions: the table only.
"""
import argparse
import json
import math
import sys
from pathlib import Path


def _summary(doc, kind, metric):
    comp = doc.get("comparisons", {}).get(kind)
    if comp is None:
        return None
    return next((r["value"] for r in comp["summary"] if r["metric"] == metric), None)


def table(docs):
    rows = []
    for d in docs:
        rows.append({"case": d["case"], "scale": d["scale"], "dx": d["dx"], "D_over_dx": d["D_over_dx"],
                     "n_particles": d["n_particles"], "steps": d["steps"], "wall_time_s": d["wall_time_s"],
                     "core_hours": d["core_hours"], "cpu": d.get("cpu"),
                     "profile_nrms": _summary(d, "hull-profile", "nrms_profile_ut"),
                     "cw_pressure": _cw(d, "pressure"), "cw_reaction": _cw(d, "reaction")})
    return sorted(rows, key=lambda r: -r["dx"])


def _cw(d, src):
    return d.get("comparisons", {}).get("resistance", {}).get(f"cw_{src}")


def observed_order(rows, key="profile_nrms"):
    pts = [(math.log(r["dx"]), math.log(r[key])) for r in rows if r.get(key)]
    if len(pts) < 2:
        return None
    n = len(pts)
    mx, my = sum(p[0] for p in pts) / n, sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def _monotone(rows, key="profile_nrms"):
    """Whether the error is lower at every finer resolution (rows coarse to fine); None below two."""
    e = [r[key] for r in rows if r.get(key) is not None]
    return None if len(e) < 2 else all(b < a for a, b in zip(e, e[1:]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("metrics", nargs="+", help="metrics.json of validation/ship/run.py, one per resolution")
    ap.add_argument("--target", type=float, default=0.15, help="profile error to extrapolate to (default 0.15)")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    docs = [json.loads(Path(p).read_text()) for p in args.metrics]
    rows = table(docs)
    p = observed_order(rows)
    finest = rows[-1]
    dx_t = None
    if p is not None and p > 0 and finest.get("profile_nrms"):
        dx_t = finest["dx"] * (args.target / finest["profile_nrms"]) ** (1.0 / p)
    out = {"rows": rows, "observed_order_profile": p, "target_profile_nrms": args.target,
           "dx_for_target": dx_t, "falls_with_dx": None if p is None else p > 0,
           "falls_at_every_refinement": _monotone(rows),
           "note": None if len(rows) >= 3 else f"{len(rows)} resolution(s): the order needs at least two, "
                                                 "the acceptance three"}
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
