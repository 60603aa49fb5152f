# SPHERIC Test 2 (Kleefsman et al. 2005, J. Comput. Phys. 206:363): a 3D dam break hitting a box.
# Tank 3.22 x 1 x 1 m (open top); water column 1.228 x 1 x 0.55 m at the x-max end (released at t = 0);
# box 0.161 x 0.403 x 0.161 m on the floor, its front face (towards the water) at x = 0.8245 m, centred
# in y.  Probes as in the experiment (TNL-SPH positions, config/reference/spheric_test2/README.txt): wave gauges
# H1..H4 at x = 0.496, 0.992, 1.488, 2.638 m (y = 0.5; H1 is the one in the lee of the box, H4 the one in
# the reservoir -- the experimental file labels these differently, `shipwave compare` matches by position,
# config/reference/spheric_test2.yaml), pressure sensors P1-P4 on the front face (x = 0.8245, y = 0.471,
# z = 0.021/0.061/0.101/0.141) and P5-P8 on the top (z = 0.161, x = 0.8035/0.7635/0.7235/0.6835).
# The tank walls are mirror planes; the box is a body of surface elements (boundary integrals); its
# bottom face lies on the floor and is dropped (the box and its mirror image form one solid).
# dx = 0.02 m gives 1.0e5 fluid particles; run coarser with --scale (2: dx 0.04, 10.5k particles).

name: spheric_test2
description: "SPHERIC Test 2: 3D dam break on a box (Kleefsman et al. 2005)"

domain:
  min: [0.0, 0.0, 0.0]
  max: [3.22, 1.0, 1.0]

walls:
  - {axis: x, side: min}
  - {axis: x, side: max}
  - {axis: y, side: min}
  - {axis: y, side: max}
  - {axis: z, side: min}

fluid:
  - box: {min: [1.992, 0.0, 0.0], max: [3.22, 1.0, 0.55]}

bodies:
  - name: box
    box: {min: [0.6635, 0.2985, 0.0], max: [0.8245, 0.7015, 0.161]}

probes:
  - {name: H1, quantity: height, position: [0.496, 0.5, 0.0]}
  - {name: H2, quantity: height, position: [0.992, 0.5, 0.0]}
  - {name: H3, quantity: height, position: [1.488, 0.5, 0.0]}
  - {name: H4, quantity: height, position: [2.638, 0.5, 0.0]}
  - {name: P1, quantity: pressure, position: [0.8245, 0.471, 0.021]}
  - {name: P2, quantity: pressure, position: [0.8245, 0.471, 0.061]}
  - {name: P3, quantity: pressure, position: [0.8245, 0.471, 0.101]}
  - {name: P4, quantity: pressure, position: [0.8245, 0.471, 0.141]}
  - {name: P5, quantity: pressure, position: [0.8035, 0.471, 0.161]}
  - {name: P6, quantity: pressure, position: [0.7635, 0.471, 0.161]}
  - {name: P7, quantity: pressure, position: [0.7235, 0.471, 0.161]}
  - {name: P8, quantity: pressure, position: [0.6835, 0.471, 0.161]}

physics:
  u_max: 3.285                     # sqrt(2 g 0.55), m/s

numerics:
  dx: 0.02

run:
  t_end: 6.0
  snapshot_interval: 0.25
  diagnostics_interval: 0.005      # probes at 200 Hz (the experiment samples pressure at 10 kHz)
  progress_interval_s: 30
