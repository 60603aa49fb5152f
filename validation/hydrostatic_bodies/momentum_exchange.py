"""The force the fluid exchanges with the bodies, from the momentum balance of the fluid, against the
pressure integral the diagnostics report, per snapshot of a run.

    python validation/hydrostatic_bodies/momentum_exchange.py RUN_DIR --design-level 0.126 --reference 25.54 [--depth 0.126]

At a snapshot the solver's right-hand side gives every fluid particle's acceleration a_i. Summed over
the fluid, the fluid-fluid pair forces of the plain operator cancel (they are antisymmetric), so

    sum_i m_i a_i = M g + F_ghosts + F_from_bodies,

where F_ghosts is the plain (not 1/gamma-renormalised) pressure force of the tank's mirror ghosts and
F_from_bodies everything the bodies add: the element terms and the 1/gamma_i renormalisation of the
particles near them (of their fluid and of their ghost neighbours). Minus F_from_bodies is the force the
fluid puts on the bodies in the discrete system; the diagnostics' F = -sum_s p_s S_s n_s is the
pressure integral of the interpolated wall pressure. The two agree in the continuum. The solver's
reaction force (solver/rhs/body_reaction.py, the diagnostics' reaction_ columns) is the per-body form of
the first, evaluated from the element terms instead of from sum m a: the two differ only where the
bodies have mirror images across a plane normal to a force component (the reaction reflects the images'
part back onto the body; an image across the centre plane y = 0 leaves F_z alone). Their time means
over the snapshots with t sqrt(g/depth) > --t-min are printed against --reference [N]
(e.g. rho0 g V/2 for the half-domain Wigley: 25.54 N). Viscous ghost forces are left out (the fluid is
at rest in these runs) and so are the no-penetration safeguard's corrections, which act after the
step (measured separately at 0.2-1 % of the reference on the Wigley, docs/validation.md).
"""
import sys

import numpy as np


def ghost_pressure_force(rhs):
    """Plain pressure force [N] of the mirror ghosts on the fluid: sum over fluid i, ghost j of
    -V_i (p_i + p_j) F_ij r_ij V_j (the pass's pressure pair without the 1/gamma_i factor)."""
    from shipwave.body_hydrostatics import support_row

    p, V = rhs.p, rhs.V
    total = np.zeros(3)
    for i in range(rhs.n_fluid):
        js, r, F = support_row(rhs, i, first_source=rhs.n_fluid)  # the ghost rows follow the fluid rows
        total -= V[i] * (((p[i] + p[js]) * F * V[js])[:, None] * r).sum(axis=0)
    return total


def force_on_bodies(rhs, m, acc, gravity):
    """Force [N] the fluid exerts on all bodies together: -(sum m a - M g - F_ghosts), for the state
    the right-hand side was last evaluated on (``acc`` its output, ``m`` the masses in its order)."""
    return -((m[:, None] * acc).sum(axis=0) - m.sum() * np.asarray(gravity, float) - ghost_pressure_force(rhs))


def main(argv=None):
    from _cli import run_parser, run_snapshots  # the sibling module (this folder is on sys.path when run as a script)

    ap = run_parser(__doc__)
    ap.add_argument("--reference", type=float, required=True, help="reference vertical force [N]")
    ap.add_argument("--depth", type=float, default=None, help="water depth for t sqrt(g/depth) [m] (default: the design level)")
    ap.add_argument("--t-min", type=float, default=5.0, help="first t sqrt(g/depth) averaged")
    args = ap.parse_args(argv)
    run = run_snapshots(args.run_dir, "momentum_exchange.py")
    if run is None:
        return 2
    files, cfg, scene = run
    from shipwave.body_hydrostatics import snapshot_rhs
    from solver.io import read_snapshot

    g = cfg.physics.g
    depth = args.depth or args.design_level
    rows = []
    for f in files:
        s = read_snapshot(f)
        t = float(s["time"])
        if t * np.sqrt(g / depth) <= args.t_min:
            continue
        rhs, x, v, rho, m = snapshot_rhs(scene, s)
        acc = np.zeros((x.shape[0], 3))
        rhs(x, v, rho, m, np.zeros(x.shape[0]), acc)
        exchanged = force_on_bodies(rhs, m, acc, (0.0, 0.0, -g))[2]
        reaction = rhs.body_reactions(x, v, rho, m)[:, 2].sum()  # also refreshes the wall pressures
        integral = sum(fm[0][2] for fm in rhs.bodies.forces().values())
        rows.append((t, exchanged / args.reference, integral / args.reference, reaction / args.reference))
        print(f"t = {t:.3f} s: exchanged F_z / reference {rows[-1][1]:.4f}, pressure integral {rows[-1][2]:.4f}, "
              f"the solver's reaction force {rows[-1][3]:.4f}")
    if not rows:
        print(f"momentum_exchange.py: no snapshot after t sqrt(g/depth) = {args.t_min}", file=sys.stderr)
        return 2
    a = np.array(rows)
    print(f"mean over {len(a)} snapshots: exchanged {a[:, 1].mean():.4f}, pressure integral {a[:, 2].mean():.4f}, "
          f"reaction force {a[:, 3].mean():.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
