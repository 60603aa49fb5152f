# Uniform open-channel flow (acceptance case of the open boundaries): a stream U enters through an inflow buffer,
# runs over a flat free-slip bed between free-slip side walls (no body) and leaves through a
# damping zone and an outflow buffer.  The exact solution is the uniform stream at depth H with
# hydrostatic pressure; validation/open_channel/run.py measures how close the run stays to it.
#
# Depth H = 0.2 m = 20 dx, Froude number U / sqrt(g H) = 0.5 -> U = 0.7004 m/s; channel
# 0.8 m = 80 dx = 1.14 s flow-through; transverse wavelength 2 pi U^2 / g = 0.314 m (the default
# damping length).  y: 6 particle layers between the two free-slip walls (the flow is uniform in y).
# Start-up ramp: the default half flow-through, 0.571 s; t_end leaves > 2 flow-throughs after it.

name: open_channel
description: "Uniform open-channel flow, H = 0.2 m, Fn = 0.5, free-slip bed and side walls"

domain:
  min: [-0.1, 0.0, 0.0]            # x: room for the inflow buffer (6 dx) upstream of x = 0
  max: [0.92, 0.06, 0.4]           # and for the outflow buffer (5 dx) downstream of x = 0.8

walls:                             # no x walls: the channel is open there
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}           # the bed

fluid:                             # initial fill between the inlet and the outlet
  - box: {min: [0.0, 0.0, 0.0], max: [0.8, 0.06, 0.2]}

open_boundaries:
  inflow: {position: 0.0, velocity: 0.7004, depth: 0.2}   # ramp_time: null -> 0.571 s
  outflow: {position: 0.8}                                 # length: null -> 3h + skin + dx
  damping: {}                      # length null -> 2 pi U^2/g = 0.314 m, sigma_max null -> 3 g/U

physics:
  u_max: 0.7004                    # the stream; c0 = 10 sqrt(g H) = 14.0 m/s

numerics:
  dx: 0.01

run:
  t_end: 3.4
  snapshot_interval: 0.34
  diagnostics_interval: 0.01
