# One comparison of a case's products against its reference (config: cases.<case>.compare.<name>).


rule compare:
    input:
        unpack(compare_inputs),
    output:
        metrics="results/{case}/{scale}/compare/{comparison}/metrics.json",
    params:
        args=compare_args,
        out=lambda wc: f"results/{wc.case}/{wc.scale}/compare/{wc.comparison}",
    log:
        "results/{case}/{scale}/logs/compare_{comparison}.log",
    benchmark:
        "results/{case}/{scale}/benchmarks/compare_{comparison}.tsv"
    conda:
        "envs/shipwave.yaml"
    shell:
        "shipwave compare {params.args} --out {params.out} --case {wildcards.case} > {log} 2>&1"
