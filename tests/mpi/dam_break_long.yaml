# Contract-test scene: a dam break whose column is long in x (0.5 m), so that three
# slabs of >= 3 neighbour cells (3 x 0.042 m at dx = 0.01) all hold fluid from the start.
# 50 x 4 x 12 = 2400 particles; quasi-2D in y (two mirror walls 4 dx apart).
name: dam_break_long
description: "contract test: dam break, column 0.5 x 0.04 x 0.12 m in a 1.0 m tank"
domain:
  min: [0.0, 0.0, 0.0]
  max: [1.0, 0.04, 0.3]
walls:
  - {axis: x, side: min}
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}
fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [0.5, 0.04, 0.12]}
physics:
  u_max: 1.534                     # sqrt(2 g H), H = 0.12 m
numerics:
  dx: 0.01
run:
  t_end: 1.0
