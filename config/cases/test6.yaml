# The seed's Test6 (Table III, seed section V.B): Test4's domain, hull and stream with the two-band layout --
# a fine band dx/L = 0.0025 / 1.5 = 0.00167 (the seed: 0.0017, D/dx 38) of thickness 0.25 D under the free
# surface, and below it the coarse particles of Test4's spacing (ratio 1.5, one h, so h/dx 1.33 in the band
# and 0.89 below, the seed's 266 and 80 neighbours), to t_f sqrt(g/L) = 4.  The seed runs it to check that
# the two-band pattern matches Test4's at the same coarse spacing (its Figs. 15-16); docs/validation.md
# compares the two.  The hull (draft D = T = 0.063) crosses the band interface.  Non-dimensional as Test4
# (L = g = rho0 = 1, U = 0.328; config/cases/test4.yaml gives the frame, the buffers and the damping strip).
#
# The band must hold at least one kernel support 3h = 4 fine layers: 0.25 D = 0.0158 does at --scale 1 and 2
# (9 and 5 layers); at a coarser scale give the band with --set multi_resolution.band_depth=4*dx or more
# (config/campaigns/table_III.yaml runs scale 8 with 7 layers, 0.0933, 1.5 drafts).  Time mean over t = 3..4.
#
#   --scale   fine dx   coarse dx   band (layers)    particles before the hull: fine + coarse   steps to t = 4
#   8         0.0133    0.02        0.0933 (7)       39 480 + 20 160 = 60 k                     ~ 820
#   2         0.0033    0.005       0.0167 (5)       0.45 M + 1.98 M = 2.4 M                    ~ 3 300
#   1         0.0017    0.0025      0.0150 (9)       3.3 M + 15.8 M = 19.1 M (the seed: 22 M)   ~ 6 600
# (counts: the layout of shipwave.scenes.two_band_fluid; steps: dt ~ 0.0049 measured at scale 8, x scale)

name: test6
description: "Seed Test6: Test4 (Alliance-ratio Wigley, Fn 0.328) with a fine band of dx/L 0.0017 over Test4's spacing (ratio 1.5), t_f 4"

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
  dx: 0.0016666666666666668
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
