"""A converged Q2 field as values on its node grid, for evaluation and exact integrals.

The DOFs of :class:`~chuteflow.steady.full_rheology.discretisation.Discretisation` on a tensor
mesh are the cell ends and midpoints of both axes, so a field is a grid of nodal values and is,
on each cell, the tensor product of the quadratics through them: point values are Lagrange
interpolation on that grid and integrals over y or z Simpson's rule, both exact for Q2.
"""

import numpy as np


def quadratics(t):
    """Values of the quadratics through t = 0, ½, 1 at ``t``, shape (len(t), 3)."""
    return np.stack([2 * (t - 0.5) * (t - 1.0), -4.0 * t * (t - 1.0), 2 * t * (t - 0.5)], axis=-1)


class TensorField:
    """A Q2 field on a tensor-product mesh (cell ends ``y_nodes`` × ``z_nodes``) as the grid of
    its nodal values at cell ends and midpoints, with exact quadrature.

    On each cell the field is the tensor product of quadratics through the cell's end and
    mid nodes, so Lagrange interpolation reproduces it and Simpson's rule integrates it exactly.
    """

    def __init__(self, y_nodes, z_nodes, values):
        self.y_nodes = np.asarray(y_nodes, dtype=float)
        self.z_nodes = np.asarray(z_nodes, dtype=float)
        values = np.array(values, dtype=float)
        shape = (2 * self.y_nodes.size - 1, 2 * self.z_nodes.size - 1)
        if values.shape != shape:
            raise ValueError(f"values have shape {values.shape}, the node grid {shape}")
        values.setflags(write=False)
        self.values = values
        self.y_weights = _simpson_weights(self.y_nodes)
        self.z_weights = _simpson_weights(self.z_nodes)

    def __call__(self, y, z):
        """Field at points (y, z) (broadcast)."""
        y, z = np.broadcast_arrays(np.asarray(y, dtype=float), np.asarray(z, dtype=float))
        jy, wy = _lagrange(self.y_nodes, y.ravel())
        jz, wz = _lagrange(self.z_nodes, z.ravel())
        out = np.zeros(y.size)
        for a in range(3):
            for b in range(3):
                out += wy[:, a] * wz[:, b] * self.values[jy[:, a], jz[:, b]]
        return out.reshape(y.shape)

    def integral_over_z(self, y):
        """∫ u dz over the whole depth at positions y."""
        column = self.values @ self.z_weights
        jy, wy = _lagrange(self.y_nodes, np.ravel(y))
        return np.sum(wy * column[jy], axis=1).reshape(np.shape(y))

    def integral_over_y(self, z):
        """∫ u dy over the whole mesh width at heights z."""
        row = self.y_weights @ self.values
        jz, wz = _lagrange(self.z_nodes, np.ravel(z))
        return np.sum(wz * row[jz], axis=1).reshape(np.shape(z))

    def integral(self) -> float:
        """∫∫ u dy dz."""
        return float(self.y_weights @ self.values @ self.z_weights)


def _simpson_weights(nodes):
    h = np.diff(nodes)
    weights = np.zeros(2 * nodes.size - 1)
    weights[0:-1:2] += h / 6.0
    weights[1::2] += 4.0 * h / 6.0
    weights[2::2] += h / 6.0
    return weights


def _lagrange(nodes, x):
    """Fine-grid indices (n, 3) and quadratic Lagrange weights (n, 3) of the cells holding x."""
    cell = np.clip(np.searchsorted(nodes, x, side="right") - 1, 0, nodes.size - 2)
    x0, x2 = nodes[cell], nodes[cell + 1]
    t = (x - x0) / (x2 - x0)
    return 2 * cell[:, None] + np.arange(3), quadratics(t)
