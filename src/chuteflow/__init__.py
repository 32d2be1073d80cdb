"""chuteflow: a replication of Baker, Barker & Gray (2016), J. Fluid Mech. 787, 367–395."""

from chuteflow.materials import TABLE1, Material

__all__ = ["TABLE1", "Material"]
