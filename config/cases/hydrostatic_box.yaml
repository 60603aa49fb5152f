# Hydrostatic tank with a fully submerged box (the first acceptance test of boundary-integral walls):
# water depth H = 0.3 m in a 0.3 x 0.3 m tank with mirror walls, a 0.1 m cube whose faces lie half a
# particle spacing from the lattice planes, centred at (0.15, 0.15, 0.11).
# Exact solution: p = rho0 g (H - z), vertical force on the box = rho0 g V_box = 9.81 N.
# Relaxed at rest for 0.5 s (t sqrt(g/H) = 2.9) before t = 0 (the lattice start
# is not an equilibrium next to the box: docs/validation.md); run to t sqrt(g/H) = 30 (t = 5.25 s).

name: hydrostatic_box
description: "Hydrostatic tank, H = 0.3 m, with a submerged 0.1 m cube"

domain:
  min: [0.0, 0.0, 0.0]
  max: [0.3, 0.3, 0.5]

walls:
  - {axis: x, side: min}
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}

fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [0.3, 0.3, 0.3]}

bodies:
  - name: box
    box: {min: [0.1, 0.1, 0.06], max: [0.2, 0.2, 0.16]}

relaxation:
  duration: 0.5

numerics:
  dx: 0.02

run:
  t_end: 5.25
  snapshot_interval: 0.75
  diagnostics_interval: 0.025
