# JSON Schema (draft 2020-12, written in YAML) of the campaign configuration config/config.yaml.
# Checked by snakemake.utils.validate in the Snakefile; `default:` values fill in missing keys.
$schema: "https://json-schema.org/draft/2020-12/schema"
description: shipwave campaign - which cases x resolution scales x numerics to run, and how to compare them
type: object
additionalProperties: false
required: [cases]
properties:
  solver:
    type: object
    additionalProperties: false
    default: {}
    description: defaults of every solver job (a case may override them)
    properties:
      threads: {type: integer, minimum: 1, default: 2, description: numba threads per MPI rank}
      mpi_tasks: {type: integer, minimum: 1, default: 1, description: MPI ranks (1 = no mpiexec)}
      mpi_launcher: {type: string, default: mpiexec, description: "launcher used when mpi_tasks > 1 (srun on SLURM)"}
  report:
    type: object
    additionalProperties: false
    default: {}
    properties:
      title: {type: string, default: shipwave campaign report}
  cases:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [scene]
      properties:
        enabled: {type: boolean, default: true, description: "false: listed in the tables as 'not run'"}
        pending_reason: {type: string, default: "disabled in config/config.yaml"}
        scene: {type: string, description: scene file (YAML), relative to the repository root}
        scales:
          type: array
          minItems: 1
          items: {type: number, exclusiveMinimum: 0}
          default: [1]
          description: dx multipliers (shipwave run --scale); one run per scale
        set:
          type: object
          default: {}
          description: "scene overrides, key -> value (shipwave run --set key=value), e.g. numerics.cfl: 1.0"
        in_run_probes: {type: boolean, default: false, description: "the run writes probes.csv (declared output)"}
        hulls:
          type: object
          default: {}
          propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
          description: >-
            body name of the scene -> {args: "shipwave hull body arguments"}: the hull rule meshes that
            body for each scale (element size 0.5 h of the run, `shipwave hull --scene --scene-scale`)
            and the run reads it (--set bodies.K.file=...)
          additionalProperties:
            type: object
            required: [args]
            additionalProperties: false
            properties:
              args: {type: string, description: "e.g. --ruled --ruled-length 10 (no --out, --scene, --element-size)"}
        threads: {type: integer, minimum: 1}
        mpi_tasks: {type: integer, minimum: 1}
        checkpoint_interval:
          type: number
          exclusiveMinimum: 0
          description: "simulated seconds between checkpoints (shipwave run --checkpoint-interval); a retried job resumes from the last"
        extract:
          type: object
          additionalProperties: false
          default: {}
          properties:
            spacing: {type: number, exclusiveMinimum: 0, description: "grid spacing [m] (default dx)"}
            x_range: {$ref: "#/$defs/range"}
            y_range: {$ref: "#/$defs/range"}
            z_range: {$ref: "#/$defs/range"}
            average: {$ref: "#/$defs/range"}
            probes:
              type: object
              description: "name -> [x, y] [m]"
              additionalProperties: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
            cuts: {type: array, items: {type: number}, description: "y of the longitudinal cuts [m]"}
        compare:
          type: object
          default: {}
          propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
          additionalProperties:
            type: object
            required: [kind]
            additionalProperties: false
            properties:
              kind:
                type: string
                description: "a comparison kind of shipwave/compare/registry.py (shipwave compare --help lists them; config_problem of shipwave/campaign.py checks the name against it)"
              fn: {type: number, exclusiveMinimum: 0, description: "hull-profile/resistance/wave-pattern: Froude number U/sqrt(g L)"}
              body: {type: string, description: "hull-profile/resistance: the body (default hull)"}
              column_width: {type: number, exclusiveMinimum: 0, description: "front: column width a [m]"}
              z_max: {type: number, description: "front: ignore Z_exp above this"}
              x_window: {type: array, items: {type: number}, minItems: 2, maxItems: 2, description: "wave-pattern: x range analysed [m] (default: the bow to the steady-region limit)"}
              y_window: {type: array, items: {type: number}, minItems: 2, maxItems: 2, description: "wave-pattern: |y| range of the Kelvin-angle cuts [m] (default: away from the hull)"}
              depth: {type: number, exclusiveMinimum: 0, description: "hydrostatic: still-water depth H [m]"}
              sim: {enum: [probes, eta_probes], description: "series: probes.csv of the run or eta_probes.nc"}
              mapping: {type: string, description: "series: column mapping file (config/reference/*.yaml)"}
              reference: {type: string, description: "cut/field: reference file; hull-profile: experimental profile (default: U. Tokyo at fn)"}
              y: {type: number, description: "cut: y of the cut [m]"}
              time: {type: number, description: "cut/field: simulated time [s] (default: last)"}
              format: {enum: [csv, whitespace, csv_decimal_comma]}
              window:
                type: array
                items: {type: number}
                minItems: 2
                maxItems: 2
                description: "jet: time window [s] of the mass balance (default: t > 4 s to the end)"
              targets:
                type: object
                additionalProperties: {type: number}
                description: "pass thresholds on |value| of summary metrics"
$defs:
  range: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
