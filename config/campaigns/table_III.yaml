# Seed Table III (Test4-Test7, seed §V: the Alliance-ratio Wigley at Fn 0.328) at a coarse scale:
#   shipwave campaign --configfile config/campaigns/table_III.yaml
# run (hull region packed, stream ramped) -> extract (time-mean map, hull profile, Cw) -> reference
# (Michell/Kelvin field of the same hull, band-limited to the run's dx) -> compare (wave pattern: Kelvin
# angle, transverse wavelength, map correlation, upstream noise; Cw) -> tables (results/report/table_III.md:
# the seed's columns beside ours at the scale run, with our error and wall time) -> report.
# Scale 8 (dx/L = 0.02, D/dx = 3.15) is the coarsest at which both domains are whole numbers of dx:
# Test4 35 k particles (~10-20 min on 2 cores), Test5 133 k (~2 h; see the headers of config/cases/test4.yaml,
# test5.yaml for the finer scales).  Test6 (two bands: a fine band of 7 layers at 0.0133 over Test4's 0.02)
# 59 k particles with the hull; Test7 is a cluster case, not run here.
solver: {threads: 2}
cases:
  test4:
    scene: config/cases/test4.yaml
    scales: [8]
    checkpoint_interval: 0.5         # simulated s: a killed or timed-out job resumes from the last one
    compare:
      # Test4's steady region ends at x = 0.53 at t = 4: the default window is empty, this one is the
      # validation's (docs/validation.md); no Kelvin angle can be fitted on it
      pattern: {kind: wave-pattern, fn: 0.328, x_window: [0.0, 0.95], y_window: [0.12, 0.5]}
      resistance: {kind: resistance, fn: 0.328}
  test5:
    scene: config/cases/test5.yaml
    scales: [8]
    checkpoint_interval: 0.5
    compare:
      pattern: {kind: wave-pattern, fn: 0.328}
      resistance: {kind: resistance, fn: 0.328}
  test6:
    scene: config/cases/test6.yaml
    scales: [8]
    # the band must hold one kernel support (4 fine layers of 0.0133) at this scale, the seed's 0.25 D is 1.2;
    # the flow under the hull lifts coarse particles behind it: within 2h of the surface 57 / 23 / 2 / 0 with
    # 4 / 5 / 6 / 7 layers; 7 (1.5 drafts) keeps the surface fine at 2.66x fewer pairs than all-fine
    # (docs/validation.md, Test6)
    set: {multi_resolution.band_depth: 0.09333333333333334}
    checkpoint_interval: 0.5
    compare:
      # Test4's window (above); the pattern of Test6 against Test4's is docs/validation.md's comparison
      pattern: {kind: wave-pattern, fn: 0.328, x_window: [0.0, 0.95], y_window: [0.12, 0.5]}
      resistance: {kind: resistance, fn: 0.328}
  test7:
    enabled: false
    pending_reason: "its fine band (dx/L 0.0008, 145 M particles in the seed) needs a cluster (profiles/slurm); at a 2-core scale it would repeat Test6"
    scene: config/cases/test7.yaml
report: {title: "shipwave: seed Table III (Test4-Test7) at scale 8"}
