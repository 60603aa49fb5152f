# Coarse uniform open-channel flow for CI (tests/verification/test_open_channel.py): depth
# H = 0.1 m = 10 dx, Fn = 0.8 -> U = 0.7924 m/s, channel 0.24 m = 24 dx (flow-through 0.303 s),
# 3 particle layers in y.  The default damping length (2 pi U^2/g = 0.40 m) is longer than this
# channel, so a 0.08 m zone is given.  Ramp: the default half flow-through, 0.151 s; t_end
# leaves 2 flow-throughs of measurement after a quarter flow-through of settling.

name: open_channel_ci
description: "Coarse uniform open channel, H = 10 dx, Fn = 0.8 (CI)"

domain:
  min: [-0.08, 0.0, 0.0]
  max: [0.32, 0.03, 0.25]

walls:
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}

fluid:
  - box: {min: [0.0, 0.0, 0.0], max: [0.24, 0.03, 0.1]}

open_boundaries:
  inflow: {position: 0.0, velocity: 0.7924, depth: 0.1}
  outflow: {position: 0.24}
  damping: {length: 0.08}

physics:
  u_max: 0.7924                    # c0 = 10 sqrt(g H) = 9.9 m/s

numerics:
  dx: 0.01

run:
  t_end: 0.84
  snapshot_interval: 0.21
  diagnostics_interval: 0.005
