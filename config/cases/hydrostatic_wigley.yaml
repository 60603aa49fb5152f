# Hydrostatic tank with a Wigley hull held fixed at its design draft (boundary-integral walls).
# Hull: L = 1 m, B = 0.186 m, T = 0.063 m (the Alliance ratios of the seed's Table II at numerical scale),
# midship at (0.6, 0.2), design waterline z = 0.112 m = the still-water level; closed by a deck lid
# T/2 above the waterline.  Tank 1.2 x 0.4 m, depth H = 0.112 m (about 1.8 T), mirror walls; every tank
# size is a whole number of dx (75 x 25 x 7) so that the lattice meets the walls at dx/2.
# Exact: vertical force = rho0 g V, V = (4/9) L B T = 5.207e-3 m^3 -> 51.08 N; p = rho0 g (H - z) on the hull.
# dx = 0.016 m (T/4, 11.8k particles); run to t sqrt(g/H) = 30 (t = 3.2 s).

name: hydrostatic_wigley
description: "Hydrostatic tank, H = 0.112 m, with a Wigley hull (L = 1 m) fixed at its draft"

domain:
  min: [0.0, 0.0, 0.0]
  max: [1.2, 0.4, 0.3]

walls:
  - {axis: x, side: min}
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}

fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [1.2, 0.4, 0.112]}

bodies:
  - name: hull
    wigley: {length: 1.0, beam: 0.186, draft: 0.063, position: [0.6, 0.2, 0.112]}

numerics:
  dx: 0.016

run:
  t_end: 3.2
  snapshot_interval: 0.4
  diagnostics_interval: 0.02
