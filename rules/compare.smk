# One comparison of a case's products against its reference (config: cases.<case>.compare.<name>).


rule compare:
    input:
        unpack(compare_inputs),
    output:
        metrics="results/{case}/{scale}/compare/{comparison}/metrics.json",
    params:
        args=compare_args,
        out=compare_dir,
    log:
        "results/{case}/{scale}/logs/compare_{comparison}.log",
    benchmark:
        "results/{case}/{scale}/benchmarks/compare_{comparison}.tsv"
    conda:
        "envs/shipwave.yaml"
    shell:
        "shipwave compare {params.args} --out {params.out} --case {wildcards.case} > {log} 2>&1"


rule reference:
    # the thin-ship (Michell/Kelvin) field of a ship case: hull, Fn, dx (band limit) and grid from its scene
    input:
        scene=scene_file,
    output:
        michell="results/{case}/{scale}/reference/michell.nc",
    params:
        sets=run_sets,  # the run's overrides: the scene loads as the run's
    log:
        "results/{case}/{scale}/logs/reference.log",
    conda:
        "envs/shipwave.yaml"
    shell:
        "shipwave reference --scene {input.scene} --scene-scale {wildcards.scale} {params.sets} --out {output.michell} > {log} 2>&1"
