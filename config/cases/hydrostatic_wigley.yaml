# Hydrostatic tank with a Wigley hull held fixed at its design draft (boundary-integral walls).
# Hull: L = 1 m, B = 0.186 m, T = 0.063 m (the Alliance ratios of the seed's Table II at numerical scale),
# closed by a deck lid T/2 above the waterline.  Half domain (method_notes §4.6): the centre plane y = 0
# is a mirror wall, the hull's elements behind it are dropped and the images of the y > 0 half complete it.
# Tank 1.26 x 0.189 (half width) m, depth H = 0.126 m = 2 T, midship at x = 0.63 m, design waterline
# z = 0.126 m = the still-water level; mirror walls on every side but the top.  dx = 0.0105 m = T/6 at
# scale 1 (120 x 18 x 12 lattice cells) and 0.01575 m = T/4 at scale 1.5 (80 x 12 x 8): every tank size
# AND the keel height H - T are whole numbers of dx, so the lattice meets the walls and the keel at dx/2
# (a keel between two lattice planes leaves a gap that the fill cannot close: 2 g on the layer below it).
# Exact: vertical force on the half hull = rho0 g V/2, V = (4/9) L B T = 5.207e-3 m^3 -> 25.54 N;
# p = rho0 g (H - z) on the hull.  Run to t sqrt(g/H) = 30 (t = 3.4 s) from the lattice.  No relaxation:
# the lattice start puts up to 1.7 g on the layer under the keel and at the thin ends (symmetric form);
# relaxing against that force packs the particles onto the hull (up to 1.0 dx of shift) and the run then
# starts with 1.31-1.35 rho0 g V on the hull (measured, docs/validation.md).

name: hydrostatic_wigley
description: "Hydrostatic half tank, H = 0.126 m = 2 T, with a Wigley hull (L = 1 m) fixed at its draft"

domain:
  min: [0.0, 0.0, 0.0]
  max: [1.26, 0.189, 0.3]

walls:
  - {axis: x, side: min}
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}

fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [1.26, 0.189, 0.126]}

bodies:
  - name: hull
    wigley: {length: 1.0, beam: 0.186, draft: 0.063, position: [0.63, 0.0, 0.126]}

numerics:
  dx: 0.0105

run:
  t_end: 3.4
  snapshot_interval: 0.425
  diagnostics_interval: 0.02
