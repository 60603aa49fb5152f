# Hydrostatic tank with a Wigley hull held fixed at its design draft (boundary-integral walls).
# Hull: L = 1 m, B = 0.186 m, T = 0.063 m (the Alliance ratios of the seed's Table II at numerical scale),
# closed by a deck lid T/2 above the waterline.  Half domain (method_notes §4.6): the centre plane y = 0
# is a mirror wall, the hull's elements behind it are dropped and the images of the y > 0 half complete it.
# Tank 1.2 x 0.21 (half width) m, depth H = 0.12 m (1.9 T, 0.057 m under the keel), midship at x = 0.6 m,
# design waterline z = 0.12 m = the still-water level; mirror walls on every side but the top.  Every tank
# size is a whole number of dx at scale 1 (dx = 0.01 = T/6.3: 120 x 21 x 12) and at scale 1.5
# (dx = 0.015 = T/4.2: 80 x 14 x 8), so the lattice meets the walls at dx/2.
# Exact: vertical force on the half hull = rho0 g V/2, V = (4/9) L B T = 5.207e-3 m^3 -> 25.54 N;
# p = rho0 g (H - z) on the hull.  Relaxed at rest for 0.4 s (t sqrt(g/H) = 3.6) before t = 0
# (method_notes §4.4 item 2); run to t sqrt(g/H) = 30 (t = 3.32 s).

name: hydrostatic_wigley
description: "Hydrostatic half tank, H = 0.12 m, with a Wigley hull (L = 1 m) fixed at its draft"

domain:
  min: [0.0, 0.0, 0.0]
  max: [1.2, 0.21, 0.3]

walls:
  - {axis: x, side: min}
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}

fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [1.2, 0.21, 0.12]}

bodies:
  - name: hull
    wigley: {length: 1.0, beam: 0.186, draft: 0.063, position: [0.6, 0.0, 0.12]}

relaxation:
  duration: 0.4

numerics:
  dx: 0.01

run:
  t_end: 3.32
  snapshot_interval: 0.415
  diagnostics_interval: 0.02
