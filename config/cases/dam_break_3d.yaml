# Full 3D dam break: a 0.1 x 0.1 x 0.2 m water column (width a = 0.1 m in x,
# full tank width 0.1 m in y, height 2a = 0.2 m) at the x-min end of a
# 0.6 x 0.1 x 0.3 m tank with walls on every face except the top.
# Full key reference: config/cases/dam_break_quasi2d.yaml and
# shipwave/config/scene.schema.yaml.  SI units.

name: dam_break_3d
description: "3D dam break, column 0.1 x 0.1 x 0.2 m in a 0.6 x 0.1 x 0.3 m tank"

domain:
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.1, 0.3]

walls:
  - {axis: x, side: min}
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}           # open top

fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [0.1, 0.1, 0.2]}

physics:
  u_max: 1.981                     # sqrt(2 g H) = sqrt(2 * 9.81 * 0.2), m/s

numerics:
  dx: 0.01                         # m; 10 x 10 x 20 = 2000 particles

run:
  t_end: 0.3                       # s
