"""Reproducibility tooling: atomic artefact I/O, the import graph, provenance and the reference check."""
