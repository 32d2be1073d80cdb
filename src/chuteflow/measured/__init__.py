"""Measured data of §7: the file schemas, the misfit of the theories and wall-friction fits."""
