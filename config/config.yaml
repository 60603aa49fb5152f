# The default campaign: the validation cases that exist, at coarse scales (`shipwave campaign` into an empty
# results/: 4.2 min on 2 idle AVX2 cores without the install, of which the ship run 111 s; the Snakemake
# benchmark TSVs under results/*/*/benchmarks/ hold each job's time).  Schema with every key: config/config.schema.yaml.  Paths are relative to the
# repository root.  Each case runs once per scale (dx multiplier); `set` holds its numerics
# overrides (changing them re-runs only that case's chain).
solver:
  threads: 2           # numba threads per rank (NUMBA_NUM_THREADS)
  mpi_tasks: 1         # MPI ranks; > 1 launches "mpi_launcher -n N shipwave run ..."
  mpi_launcher: mpiexec

cases:
  dam_break_quasi2d:   # Martin & Moyce 1952, quasi-2D slab between mirror walls
    scene: config/cases/dam_break_quasi2d.yaml
    scales: [4, 2, 1]  # a/dx = 5, 10, 20: three resolutions give the front's observed order and limit
    set: {run.snapshot_interval: 0.0075}
    extract: {cuts: [0.01], probes: {x0p2: [0.2, 0.01], x0p4: [0.4, 0.01]}}
    compare:
      front:
        kind: front
        column_width: 0.1
        # no target: the gap to the experiment is reported; the front is judged by its convergence (report)

  dam_break_3d:        # the same column in a 0.1 m wide box, 3D
    scene: config/cases/dam_break_3d.yaml
    scales: [2, 1]     # a/dx = 5, 10
    set: {run.snapshot_interval: 0.0075}
    compare:
      front:
        kind: front
        column_width: 0.1

  hydrostatic_tank:    # still water, t sqrt(g/H) = 50
    scene: config/cases/hydrostatic_tank.yaml
    scales: [2]        # dx = 0.02 m, 1000 particles
    compare:
      still_water:
        kind: hydrostatic
        depth: 0.2
        # bounds of tests/verification/test_hydrostatic_tank.py
        targets: {bottom_pressure_rel_error: 0.01, surface_drift_dx: 0.5}

  wigley_fn0316:       # the standard Wigley in a uniform stream at Fn 0.316 (ship frame, half domain):
    # its hull wave profile against U. Tokyo, Cw against the SRI/U. Tokyo resistance tests and Michell,
    # its wave pattern against the Michell/Kelvin field (contour map in the report).  Scale 4: dx = T/1.5,
    # 5 k particles, a pipeline check, not a converged pattern (validation/ship/ holds the finer runs).
    scene: config/cases/wigley_fn0.316.yaml
    scales: [4]
    compare:
      profile: {kind: hull-profile, fn: 0.316}
      resistance: {kind: resistance, fn: 0.316}
      pattern: {kind: wave-pattern, fn: 0.316}

  break1:              # seed Table I (breaking wave on a flared channel wall), open-channel cases
    enabled: false
    pending_reason: "open-channel case; Table I size (4e6 particles) is a cluster run"
    scene: config/cases/break1.yaml
    scales: [1]
    hulls:             # the ruled wall meshed for each scale (rule hull: shipwave hull --scene --scene-scale)
      ruled_wall: {args: "--ruled --ruled-length 10"}

  break2:
    enabled: false
    pending_reason: "open-channel case; Table I size (32e6 particles) is a cluster run"
    scene: config/cases/break2.yaml
    scales: [1]
    hulls:             # the ruled wall meshed for each scale (rule hull: shipwave hull --scene --scene-scale)
      ruled_wall: {args: "--ruled --ruled-length 10"}

  spheric_test2:       # SPHERIC Test 2 (Kleefsman 2005): 3D dam break on a box, gauges and pressures
    # Not in the default campaign: at scale 3 (dx 0.06 m, 2880 particles) the experiment's 6 s took 142 s
    # with two threads on the idle machine (592 s for 3 s with one thread under load; docs/validation.md),
    # which would add more than half of the campaign's 4.2 min again.
    enabled: false
    pending_reason: "not in the default campaign (6 s at scale 3: 142 s on 2 idle cores; 3 s took 592 s on 1 thread under load); set cases.spheric_test2.enabled: true"
    scene: config/cases/spheric_test2.yaml
    scales: [3]
    in_run_probes: true          # its run writes probes.csv (H1..H4 heights, P1..P8 pressures)
    compare:
      gauges:
        kind: series
        sim: probes
        mapping: config/reference/spheric_test2.yaml
