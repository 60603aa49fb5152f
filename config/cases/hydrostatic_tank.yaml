# Hydrostatic tank: still water of depth H = 0.2 m in a 0.2 m x 0.2 m tank.
# The pressure should settle to rho0 * g * (H - z); run to t * sqrt(g/H) = 50,
# i.e. t_end = 50 / sqrt(9.81 / 0.2) = 7.14 s.  Walls on every face except the
# top (z max).  Full key reference: config/cases/dam_break_quasi2d.yaml and
# shipwave/config/scene.schema.yaml.  SI units.

name: hydrostatic_tank
description: "3D hydrostatic tank, 0.2 x 0.2 m, depth 0.2 m, t sqrt(g/H) = 50"

domain:
  min: [0.0, 0.0, 0.0]
  max: [0.2, 0.2, 0.25]            # m; 5 cm of air above the free surface

walls:
  - {axis: x, side: min}
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}           # open top

fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [0.2, 0.2, 0.2]}

physics:
  u_max: 0.0                       # fluid at rest; c0 derived = 10 * sqrt(g H) = 14.0 m/s

numerics:
  dx: 0.01                         # m; 20 x 20 x 20 = 8000 particles

run:
  t_end: 7.14                      # s; 50 / sqrt(g / H)
  # snapshot_interval defaults to t_end / 20 = 0.357 s
