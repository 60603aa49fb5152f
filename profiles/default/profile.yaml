# Workflow profile, applied automatically to every `snakemake` run of this repository (local or not).
# Keep it minimal: Snakemake merges profiles per top-level key and applies this one LAST, so any
# default-resources / set-resources / set-threads / resources key here would silently replace the
# same key of `--profile profiles/slurm` (ecosystem.md §1.7).  Site settings go in a global profile.
printshellcmds: true
show-failed-logs: true
