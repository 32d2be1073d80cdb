"""Reproducibility tooling: atomic artefact I/O, the netCDF classic format, the import graph,
provenance and the reference check.
"""
