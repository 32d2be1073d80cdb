"""Q2 finite elements on a tensor-product grid of rectangles, with numpy alone (the §6 solver core).

The grid has cells [y_i, y_{i+1}] × [z_j, z_{j+1}]. A Q2 field is held as its values on the
*node grid* of cell ends and midpoints, ``(2 n_y + 1) × (2 n_z + 1)`` values, and is biquadratic
on each cell. Every element is an axis-aligned rectangle, so each basis function is the product
φ_a(y) ψ_b(z) of two 1-D quadratics and its values and gradients at the Gauss points are products
of 1-D tables computed once per grid; forms are then a few vectorised products per Newton step.

A symmetric matrix of a form lives in :class:`ColumnMatrix`: one dense block per column of cells
coupling its three node lines y = const. Node lines at cell midpoints couple only inside their
column, so they are eliminated column by column (static condensation, batched), and the
remaining block-tridiagonal system on the lines at cell ends is solved by block elimination.
Its cost grows like n_y n_z³, which for the grids of §6 (n_z ≤ 32) is a few milliseconds.
"""

import numpy as np


def _gauss_legendre(points: int):
    """Nodes and weights of the ``points``-point Gauss–Legendre rule on [0, 1]."""
    x, w = np.polynomial.legendre.leggauss(points)
    return 0.5 * (x + 1.0), 0.5 * w


def quadratics(t):
    """Values and t-derivatives of the quadratics through t = 0, ½, 1, shape (len(t), 3)."""
    values = np.stack([2 * (t - 0.5) * (t - 1.0), -4.0 * t * (t - 1.0), 2 * t * (t - 0.5)], axis=-1)
    slopes = np.stack([4 * t - 3.0, 4.0 - 8.0 * t, 4 * t - 1.0], axis=-1)
    return values, slopes


class _Axis:
    """1-D quadratic elements on ``nodes``: Gauss points, weights, basis values and slopes."""

    def __init__(self, nodes, points: int):
        self.nodes = np.asarray(nodes, dtype=float)
        self.cells = self.nodes.size - 1
        h = np.diff(self.nodes)
        t, w = _gauss_legendre(points)
        self.points = self.nodes[:-1, None] + h[:, None] * t  # (cells, P)
        self.weights = h[:, None] * w  # (cells, P)
        self.values, slopes = quadratics(t)  # (P, 3)
        self.slopes = slopes[None, :, :] / h[:, None, None]  # (cells, P, 3)
        self.grid = np.empty(2 * self.nodes.size - 1)
        self.grid[0::2] = self.nodes
        self.grid[1::2] = 0.5 * (self.nodes[:-1] + self.nodes[1:])
        self.dofs = 2 * np.arange(self.cells)[:, None] + np.arange(3)  # (cells, 3) node indices


class TensorQ2:
    """The Q2 space on the tensor grid ``y_nodes`` × ``z_nodes`` (cell ends, increasing).

    Point arrays have shape (n_y, n_z, P, P): cell (i, j), Gauss point (p, q) with P = ``points``
    per direction (5 integrates polynomials of degree 9 exactly in each direction).
    """

    def __init__(self, y_nodes, z_nodes, points: int = 5):
        self.y_axis = _Axis(y_nodes, points)
        self.z_axis = _Axis(z_nodes, points)
        self.shape = (self.y_axis.grid.size, self.z_axis.grid.size)
        """Shape of the node grid holding a field."""
        self.y_points = self.y_axis.points[:, None, :, None]
        self.z_points = self.z_axis.points[None, :, None, :]
        self.weights = self.y_axis.weights[:, None, :, None] * self.z_axis.weights[None, :, None, :]
        self._element = (self.y_axis.dofs[:, None, :, None], self.z_axis.dofs[None, :, None, :])
        # basis gradients at the points, (n_y, n_z, P², 9) for the local functions 3a + b
        y, z = self.y_axis, self.z_axis
        g_y = y.slopes[:, None, :, None, :, None] * z.values[None, None, None, :, None, :]
        g_z = y.values[None, None, :, None, :, None] * z.slopes[None, :, None, :, None, :]
        shape = self.weights.shape[:2] + (-1, 9)
        self._grad_y = np.broadcast_to(g_y, self.weights.shape + (3, 3)).reshape(shape)
        self._grad_z = np.broadcast_to(g_z, self.weights.shape + (3, 3)).reshape(shape)

    @property
    def nodes(self):
        """Coordinates (Y, Z) of the node grid, each of shape :attr:`shape`."""
        return np.meshgrid(self.y_axis.grid, self.z_axis.grid, indexing="ij")

    def at_points(self, u):
        """u, ∂u/∂y and ∂u/∂z at the Gauss points of the field ``u`` (node grid)."""
        local = u[self._element]  # (n_y, n_z, 3, 3)
        y, z = self.y_axis, self.z_axis
        along_z = local @ z.values.T  # (n_y, n_z, 3, P): sums over b first
        value = y.values @ along_z
        u_y = y.slopes[:, None] @ along_z
        u_z = (y.values @ local) @ np.swapaxes(z.slopes, 1, 2)
        return value, u_y, u_z

    def integral(self, f) -> float:
        """∫∫ f dy dz of a point array ``f``."""
        return float(np.sum(self.weights * f))

    def vector(self, f, f_y, f_z):
        """The node-grid vector ∫∫ f φ + f_y ∂φ/∂y + f_z ∂φ/∂z over the basis functions φ."""
        y, z = self.y_axis, self.z_axis
        w = self.weights
        by_value = (w * f) @ z.values + (w * f_z) @ z.slopes  # (n_y, n_z, P, 3)
        local = y.values.T @ by_value + np.swapaxes(y.slopes, 1, 2)[:, None] @ ((w * f_y) @ z.values)
        return self.scatter(local)

    def scatter(self, local):
        """Sum element arrays (n_y, n_z, 3, 3) into a node-grid array."""
        out = np.zeros(self.shape)
        ny, nz = self.y_axis.cells, self.z_axis.cells
        for a in range(3):
            for b in range(3):
                out[a:a + 2 * ny:2, b:b + 2 * nz:2] += local[:, :, a, b]
        return out

    def matrix(self, c_yy, c_yz, c_zz) -> "ColumnMatrix":
        """The matrix ∫∫ ∇φ_k · C ∇φ_m, C = [[c_yy, c_yz], [c_yz, c_zz]] a symmetric point field."""
        w = self.weights
        shape = w.shape[:2] + (-1, 1)
        wyy, wyz, wzz = ((w * c).reshape(shape) for c in (c_yy, c_yz, c_zz))
        a_y, a_z = self._grad_y, self._grad_z
        b_y = wyy * a_y + wyz * a_z
        b_z = wyz * a_y + wzz * a_z
        local = np.swapaxes(a_y, -1, -2) @ b_y + np.swapaxes(a_z, -1, -2) @ b_z
        return ColumnMatrix.assemble(local.reshape(w.shape[:2] + (3, 3, 3, 3)), self.shape[1])

    def line_vector(self, f):
        """∫ f ψ_b dz over the basis of one node line y = const, ``f`` of shape (n_z, P)."""
        local = (self.z_axis.weights * f) @ self.z_axis.values
        out = np.zeros(self.shape[1])
        for b in range(3):
            out[b:b + 2 * self.z_axis.cells:2] += local[:, b]
        return out

    def line_matrix(self, c):
        """The dense matrix ∫ c ψ_b ψ_b' dz on one node line, ``c`` of shape (n_z, P)."""
        v = self.z_axis.values
        local = np.einsum("jq,qb,qc->jbc", self.z_axis.weights * c, v, v)
        out = np.zeros((self.shape[1], self.shape[1]))
        for b in range(3):
            for c_ in range(3):
                out[self.z_axis.dofs[:, b], self.z_axis.dofs[:, c_]] += local[:, b, c_]
        return out

    def line_integral(self, f) -> float:
        """∫ f dz along one node line, ``f`` of shape (n_z, P)."""
        return float(np.sum(self.z_axis.weights * f))

    def line_values(self, u_line):
        """Values at the Gauss points (n_z, P) of a field given on one node line."""
        return u_line[self.z_axis.dofs] @ self.z_axis.values.T


class ColumnMatrix:
    """A symmetric matrix on the node grid stored as one dense block per column of cells.

    ``blocks[i, a, a', :, :]`` couples node lines 2i + a and 2i + a' (a, a' = 0, 1, 2) of cell
    column i; a line at a cell end is shared by two columns, whose blocks add.
    """

    def __init__(self, blocks):
        self.blocks = blocks

    @classmethod
    def assemble(cls, local, nz_nodes: int) -> "ColumnMatrix":
        """Sum element matrices ``local[i, j, a, b, a', b']`` (cell (i, j), local node (a, b))."""
        ny, nz = local.shape[:2]
        blocks = np.zeros((ny, 3, 3, nz_nodes, nz_nodes))
        # cell j's entries (b, b') sit at (2j + b, 2j + b'): a strided view per parity of j,
        # since cells j and j + 1 share a node but cells j and j + 2 do not
        item = blocks.itemsize
        strides = blocks.strides[:3] + (4 * (nz_nodes + 1) * item, nz_nodes * item, item)
        cells = local.transpose(0, 2, 4, 1, 3, 5)  # (i, a, a', j, b, b')
        for parity in (0, 1):
            count = (nz - parity + 1) // 2
            view = np.lib.stride_tricks.as_strided(
                blocks[:, :, :, 2 * parity:, 2 * parity:], (ny, 3, 3, count, 3, 3), strides)
            view += cells[:, :, :, parity::2]
        return cls(blocks)

    def add_to_line(self, line: int, matrix) -> None:
        """Add ``matrix`` to the diagonal block of node line ``line`` at a cell end (0 or 2 n_y)."""
        if line == 0:
            self.blocks[0, 0, 0] += matrix
        else:
            self.blocks[-1, 2, 2] += matrix

    def dense(self):
        """The full matrix over the node grid (row-major in (y, z)); for tests."""
        ny, _, _, nz, _ = self.blocks.shape
        n = (2 * ny + 1) * nz
        out = np.zeros((n, n))
        for i in range(ny):
            for a in range(3):
                for a_ in range(3):
                    r, c = (2 * i + a) * nz, (2 * i + a_) * nz
                    out[r:r + nz, c:c + nz] += self.blocks[i, a, a_]
        return out

    def solve(self, rhs, *, first_row: int, fix_first_line: bool, fix_last_line: bool):
        """x with A x = ``rhs`` on the free DOFs and x = 0 on the others.

        The free DOFs are the rows z-index ≥ ``first_row`` of every node line, except the first
        (y = y_0) and the last node line if ``fix_first_line``/``fix_last_line`` (Dirichlet walls).
        Raises ``numpy.linalg.LinAlgError`` if a pivot block is singular.
        """
        ny = self.blocks.shape[0]
        rows = slice(first_row, None)

        def block(a, b):  # (n_y, m, m) coupling of lines 2i + a and 2i + b on the free rows
            return self.blocks[:, a, b, rows, rows]

        b = rhs[:, rows]
        # condense the midpoint lines: x_mid = M⁻¹ (b_mid − A_mid,0 x_0 − A_mid,2 x_2)
        inverse = np.linalg.inv(block(1, 1))
        to_left, to_right = inverse @ block(1, 0), inverse @ block(1, 2)
        mid_rhs = (inverse @ b[1::2, :, None])[..., 0]
        end_rhs = b[0::2].copy()
        end_rhs[:-1] -= (block(0, 1) @ mid_rhs[..., None])[..., 0]
        end_rhs[1:] -= (block(2, 1) @ mid_rhs[..., None])[..., 0]
        m = end_rhs.shape[1]
        diagonal = np.zeros((ny + 1, m, m))
        diagonal[:-1] += block(0, 0) - block(0, 1) @ to_left
        diagonal[1:] += block(2, 2) - block(2, 1) @ to_right
        upper = block(0, 2) - block(0, 1) @ to_right  # couples end lines i and i + 1
        # block-tridiagonal elimination on the cell-end lines first … last
        first, last = int(fix_first_line), ny - int(fix_last_line)
        factors, z = [], []
        for line in range(first, last + 1):
            d, r = diagonal[line], end_rhs[line]
            if line > first:
                lower = upper[line - 1].T
                d = d - lower @ factors[-1]
                r = r - lower @ z[-1]
            if line < last:
                solution = np.linalg.solve(d, np.column_stack([upper[line], r]))
                factors.append(solution[:, :-1])
                z.append(solution[:, -1])
            else:
                z.append(np.linalg.solve(d, r))
        ends = np.zeros((ny + 1, m))
        ends[last] = z[-1]
        for index in range(last - first - 1, -1, -1):
            ends[first + index] = z[index] - factors[index] @ ends[first + index + 1]
        mids = mid_rhs - (to_left @ ends[:-1, :, None])[..., 0] - (to_right @ ends[1:, :, None])[..., 0]
        x = np.zeros_like(rhs)
        x[0::2, rows] = ends
        x[1::2, rows] = mids
        return x
