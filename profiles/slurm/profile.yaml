# Global profile for a SLURM cluster (snakemake-executor-plugin-slurm):
#   snakemake --profile profiles/slurm            # or: shipwave campaign -- --profile profiles/slurm
# Edit the partition and account placeholders first.  The solver rules (run, run_probes) are MPI jobs:
# `tasks` ranks launched by `srun` (the rule's {resources.mpi}), each with `cpus_per_task` cores and
# the same number of numba threads (set-threads -> NUMBA_NUM_THREADS and --threads of shipwave run).
# More than one rank needs the MPI driver of `shipwave run`; with a serial solver use tasks: 1
# and mpi: "" (the plugin refuses MPI jobs with a single task).
executor: slurm
jobs: 50
latency-wait: 60
retries: 1                     # a run job past its runtime resumes from its last checkpoint (case key checkpoint_interval)
default-resources:
  slurm_partition: "CHANGE_ME_partition"
  slurm_account: "CHANGE_ME_account"
  runtime: 120                 # minutes -> sbatch -t
  mem_mb_per_cpu: 1800         # -> --mem-per-cpu
set-threads:
  run: 4
  run_probes: 4
  extract: 4
set-resources:
  # srun inside a batch job does not inherit --cpus-per-task since Slurm 22.05: pass it explicitly
  run: {mpi: "srun --cpus-per-task=4", tasks: 2, cpus_per_task: 4, runtime: 720}
  run_probes: {mpi: "srun --cpus-per-task=4", tasks: 2, cpus_per_task: 4, runtime: 720}
  extract: {cpus_per_task: 4}
