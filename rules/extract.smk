# Free-surface products of one run (colour-function level set), CF NetCDF.


rule extract:
    input:
        record="results/{case}/{scale}/run/run.json",
    output:
        grid="results/{case}/{scale}/extract/eta_grid.nc",
        mean="results/{case}/{scale}/extract/eta_mean.nc",
        cuts="results/{case}/{scale}/extract/eta_cuts.nc",
        probes="results/{case}/{scale}/extract/eta_probes.nc",
    params:
        run=run_dir,
        out=extract_dir,
        args=extract_args,
    log:
        "results/{case}/{scale}/logs/extract.log",
    benchmark:
        "results/{case}/{scale}/benchmarks/extract.tsv"
    threads: threads_of
    conda:
        "envs/shipwave.yaml"
    shell:
        "NUMBA_NUM_THREADS={threads} shipwave extract {params.run} --out {params.out} {params.args} "
        "--threads {threads} > {log} 2>&1"
