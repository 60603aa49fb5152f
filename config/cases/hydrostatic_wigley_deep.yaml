# The Wigley hull of hydrostatic_wigley.yaml held at its draft in a deep tank, H = 0.252 m = 4 T: no floor
# within the kernel support of the keel (3h = 0.042 m at dx = T/6), the cleanest hydrostatic case of a
# surface-piercing hull (docs/validation.md, Wigley section).  Half domain, centre plane y = 0 a mirror wall.
# dx = 0.0105 m = T/6 at scale 1 (120 x 18 x 24 cells), 0.01575 m = T/4 at scale 1.5 (80 x 12 x 16): the
# tank sizes and the keel height H - T = 0.189 m are whole numbers of dx at both scales.
# body_fill_gap 0: the lattice particles are removed only inside the hull, so the particle volume equals
# the geometric fluid volume and the level stays within 1 mm (the default gap of dx/2 leaves the level
# 4.7 mm = 0.3 dx low at T/4, 11 % of the displacement).  Exact: vertical force on the half hull
# rho0 g V/2 = 25.54 N.  Run to t sqrt(g/H) = 30 (t = 4.81 s).  Measured (2 threads): T/4 714 s, T/6 ~3200 s.

name: hydrostatic_wigley_deep
description: "Hydrostatic half tank, H = 0.252 m = 4 T, with a Wigley hull (L = 1 m) fixed at its draft"

domain:
  min: [0.0, 0.0, 0.0]
  max: [1.26, 0.189, 0.4]

walls:
  - {axis: x, side: min}
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}

fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [1.26, 0.189, 0.252]}

bodies:
  - name: hull
    wigley: {length: 1.0, beam: 0.186, draft: 0.063, position: [0.63, 0.0, 0.252]}

numerics:
  dx: 0.0105
  body_fill_gap: 0.0

run:
  t_end: 4.81
  snapshot_interval: 0.425
  diagnostics_interval: 0.02
