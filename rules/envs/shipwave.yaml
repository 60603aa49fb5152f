# The software stack of every rule (documents it and satisfies `snakemake --lint`; a run without
# --sdm conda uses the active environment: `pip install -e ".[pipeline]"` from the repository root).
channels:
  - conda-forge
dependencies:
  - python>=3.10,<3.14
  - pip
  - pip:
      - -e ../..[pipeline]
