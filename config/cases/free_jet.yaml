# A free water jet fired across a closed box, quasi-2D: it flies, falls, strikes the far wall and
# breaks into sheets and spray (stability envelope: the renormalisation's ill-conditioned fallback).
#
# The jet is a block 0.24 m long and 0.06 m thick (6 particle layers) in the air, 0.4 m above the
# floor of a 1 m x 0.6 m box with mirror walls on every face (the spray cannot leave the domain); y
# is a slab of 4 particle layers between mirror walls, so the flow is two-dimensional.  It moves at
# u_max along +x: with u_max = 4 m/s it reaches the far wall 0.75 m away after 0.19 s, having fallen
# 0.17 m, and splashes up and down the wall.
#
# The scene schema has no initial velocity field, so this file gives the geometry and the numerics
# only: `shipwave run` of it is a block falling from rest.  The jet's velocity (u = u_max along +x,
# and the stretching jet's u = u_max (x - x_c) / (l / 2)) and a pressure-free start (rho = rho0: a
# body in free fall carries no pressure) are set through the Python API by
#
#     python validation/stability/free_jet.py --out results/validation/stability/free_jet
#
# which builds this scene, sets fluid.v and fluid.rho and runs it with solver.Simulation.

name: free_jet
description: "Free jet 0.24 x 0.06 m at u_max across a closed 1 x 0.6 m box, quasi-2D (4 layers in y)"

domain:
  min: [0.0, 0.0, 0.0]
  max: [1.0, 0.04, 0.6]             # y extent = 4 dx

walls:
  - {axis: x, side: min}
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}
  - {axis: z, side: max}

fluid:
  - box: {min: [0.01, 0.0, 0.38], max: [0.25, 0.04, 0.44]}

physics:
  rho0: 1000.0
  gravity: [0.0, 0.0, -9.81]
  c0: null                          # -> 10 x u_max = 40 m/s
  u_max: 4.0                        # the jet's speed (the script sets it as the initial velocity)

numerics:
  dx: 0.01
  h_over_dx: 1.33
  kernel: gaussian
  cfl: 1.5
  density_diffusion: antuono
  delta: 0.1
  alpha: 0.01

run:
  t_end: 0.4
  snapshot_interval: 0.05
  diagnostics_interval: 0.005
