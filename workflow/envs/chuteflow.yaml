# The software of every rule, for `snakemake --sdm conda`. The pip install of the
# repository (README) gives the same packages, pinned by constraints.txt.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -c ../../constraints.txt
      - -e ../..
