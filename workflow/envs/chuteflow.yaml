# The software of every rule, for `snakemake --software-deployment-method conda`.
# Conda-forge builds of the runtime dependencies in pyproject.toml, pinned to the versions of
# constraints.txt (tests/workflow/test_environment.py checks that the pins agree). The package itself is
# not installed here: each script adapter imports chuteflow from the repository's src/, the
# very files the rules list as their code inputs.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - numpy=2.4.6
  - scipy=1.17.1
  - pandas=3.1.2
  - matplotlib-base=3.11.2
  - pyyaml=6.0.4
  - xarray=2026.9.0
  - scikit-fem=12.0.2
  - numba=0.68.1
