# The seed's Test7 (Table III, seed section V.B): Test4's domain, hull and stream with the two-band layout at
# dx/L = 0.0008 in the band (D/dx 75.9; 0.0025 / 3 = 0.00083 here, so the coarse particles are 1.5 x that,
# 0.00125, half Test4's spacing), band 0.25 D under the free surface, ratio 1.5, to t_f sqrt(g/L) = 4: the
# resolution at which the seed captures the breaking bow wave (its Figs. 17-20).  145 M particles in the seed:
# a cluster run (profiles/slurm).  As Test6 (config/cases/test6.yaml), the band must hold 4 fine layers at a
# coarse scale (--set multi_resolution.band_depth=...).
#
#   --scale   fine dx   coarse dx   band (layers)    particles before the hull: fine + coarse
#   16        0.0133    0.02        0.0533 (4)       48 k (Test6's scale 8)
#   1         0.00083   0.00125     0.0158 (19)      27.6 M + 125.8 M = 153 M (the seed: 145 M)

name: test7
description: "Seed Test7: Test4 (Alliance-ratio Wigley, Fn 0.328) with a fine band of dx/L 0.0008 (ratio 1.5), t_f 4"

domain:
  min: [-0.5, 0.0, -0.26]
  max: [1.3, 0.8, 0.15]

walls:
  - {axis: y, side: min}           # the centre plane: symmetry
  - {axis: y, side: max}
  - {axis: z, side: min}           # the bed

fluid:
  - box: {min: [-0.26, 0.0, -0.26], max: [1.0, 0.8, 0.0]}

bodies:
  - name: hull
    wigley: {length: 1.0, beam: 0.186, draft: 0.063, position: [0.5, 0.0, 0.0]}

open_boundaries:
  inflow: {position: -0.26, velocity: 0.328, depth: 0.26, ramp_time: 1.5}
  outflow: {position: 1.0}
  damping: {length: 0.0, lateral_width: 0.1, lateral_sides: [max]}

packing:
  iterations: 60

multi_resolution:
  band_depth: 0.01575
  ratio: 1.5

physics:
  rho0: 1.0
  gravity: [0.0, 0.0, -1.0]
  u_max: 0.328

numerics:
  dx: 0.0008333333333333334
  body_fill_gap: 0.0
  # the stream moves every particle U dt per step: a skin of 0.2 R keeps the table ~2 steps instead of
  # half a step (1.6x faster steps than the default 0.05 R; benchmarks/bench_ship_skin.py)
  neighbour_skin: 0.2

run:
  t_end: 4.0
  snapshot_interval: 0.25
  diagnostics_interval: 0.05

extract:
  mean_window: [3.0, 4.0]
  cuts: [0.1509, 0.2, 0.3]
