"""Cost of the initial fill's inside and near tests around a body: box-filtered against every point.

    python benchmarks/bench_fill.py [--scene config/cases/hydrostatic_wigley.yaml] [--scale 1] [--repeats 3]

Takes the scene's body elements and the lattice of its fluid blocks (before any particle is removed),
then times ``SurfaceElements.winding_number`` and ``distance_below`` (which visit only the points in a
body's bounding box) against the same sums over every point (the loops they call, run on all points:
what the fill did before).  Reports the median times, the fraction of points in the box and the counts
of points found inside / near, which must be equal.  Writes benchmarks/results/fill.json.
"""
import argparse
import json
import os
import statistics
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _median_time(fn, repeats):
    fn()  # compile
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", default=str(ROOT / "config" / "cases" / "hydrostatic_wigley.yaml"))
    ap.add_argument("--scale", type=float, default=1.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "fill.json"))
    args = ap.parse_args(argv)
    from shipwave.bodies import body_elements
    from shipwave.config import load_scene
    from solver.boundaries.surface_elements import _near, _winding
    from solver.particles import lattice_block

    cfg = load_scene(args.scene, scale=args.scale)
    el = body_elements(cfg)
    if el is None:
        raise SystemExit(f"bench_fill.py: {args.scene} has no bodies")
    dx = cfg.numerics.dx
    x = np.concatenate([lattice_block(np.asarray(b.min, float), np.asarray(b.max, float), dx) for b in cfg.fluid])
    closed = np.nonzero([el.closed[b] for b in el.body])[0]
    gap = 0.5 * dx

    def winding_all():
        w = np.zeros(x.shape[0])
        _winding(x, el.centroid[closed], el.normal[closed], el.t1[closed], el.t2[closed], el.half[closed],
                 el.area[closed], w)
        return w

    def near_all():
        out = np.zeros(x.shape[0], dtype=np.bool_)
        _near(x, el.centroid, el.normal, el.t1, el.t2, el.half, gap, out)
        return out

    t_w_all, w_all = _median_time(winding_all, args.repeats)
    t_w, w = _median_time(lambda: el.winding_number(x), args.repeats)
    t_n_all, n_all = _median_time(near_all, args.repeats)
    t_n, n = _median_time(lambda: el.distance_below(x, gap), args.repeats)
    in_box = sum(el.in_box(x, np.nonzero(el.body == b)[0], 0.0).size for b in range(len(el.body_names)))
    res = {
        "scene": Path(args.scene).name, "scale": args.scale, "dx_m": dx, "n_points": int(x.shape[0]),
        "n_elements": int(el.n), "points_in_body_boxes": int(in_box),
        "threads": int(os.environ.get("NUMBA_NUM_THREADS", os.cpu_count())),
        "winding_all_points_s": t_w_all, "winding_box_filtered_s": t_w,
        "near_all_points_s": t_n_all, "near_box_filtered_s": t_n,
        "inside_all_points": int((w_all > 0.5).sum()), "inside_box_filtered": int((w > 0.5).sum()),
        "near_all_points": int(n_all.sum()), "near_box_filtered": int(n.sum()),
        "load_average": list(os.getloadavg()),
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(res, indent=1))
    print(f"{res['n_points']} points ({in_box / x.shape[0]:.1%} in the body boxes), {el.n} elements: "
          f"winding number {t_w_all:.3f} -> {t_w:.3f} s, near test {t_n_all:.3f} -> {t_n:.3f} s; "
          f"inside {res['inside_all_points']} / {res['inside_box_filtered']}, "
          f"near {res['near_all_points']} / {res['near_box_filtered']}")
    ok = res["inside_all_points"] == res["inside_box_filtered"] and res["near_all_points"] == res["near_box_filtered"]
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
