"""The scikit-fem discretisation of the cross-section (6.24)–(6.30): mesh, bases, DOF maps.

A :class:`Discretisation` holds scikit-fem's tensor mesh :class:`skfem.MeshQuad` of the graded
cell ends, the biquadratic Lagrange element :class:`skfem.ElementQuad2`, its cell basis (5 × 5
Gauss points per cell, scikit-fem's default order for Q2) and a :class:`skfem.FacetBasis` on
the friction walls (5 Gauss points per wall facet), for the wall term of (6.29). The boundaries
are named with ``with_boundaries``: ``base`` (z = 0, no-slip (6.27)), ``wall`` (y = 0) and,
for the full width, ``far_wall`` (y = width).

Forms are integrated from the basis arrays (``basis.basis``, ``basis.dx``) with batched matrix
products, and element matrices are summed into a :class:`SparsityPattern` built once per mesh
from the DOF map ``basis.element_dofs``: each Newton iterate only adds new values into it.
"""

import numpy as np
from scipy.sparse import csc_array
from skfem import Basis, ElementQuad2, FacetBasis, MeshQuad

from chuteflow.steady.full_rheology.nodal_field import TensorField


def _reference_arrays(element, basis):
    """Values (9, points) and gradients (2, 9, points) of the element's basis functions at the
    quadrature points ``basis.X`` of the reference square, the same for every cell.
    """
    local = [element.lbasis(basis.X, i) for i in range(basis.Nbfun)]
    return np.array([phi for phi, _ in local]), np.array([grad for _, grad in local]).transpose(1, 0, 2)


class Discretisation:
    """Q2 Lagrange elements on the tensor mesh ``y_nodes`` × ``z_nodes`` (cell ends, increasing).

    ``walls`` names the boundaries that carry wall friction (``"wall"``, ``"far_wall"``) and
    ``sticking`` those that are no-slip; the base is always no-slip. A field is a vector over
    the scikit-fem DOFs (``size`` of them); ``grid_order`` maps it to the grid of cell ends and
    midpoints, ``(2 n_y + 1) × (2 n_z + 1)``, that :meth:`field` evaluates.
    """

    def __init__(self, y_nodes, z_nodes, *, walls: tuple[str, ...], sticking: tuple[str, ...]):
        self.y_nodes = np.asarray(y_nodes, dtype=float)
        self.z_nodes = np.asarray(z_nodes, dtype=float)
        y0, y1 = self.y_nodes[0], self.y_nodes[-1]
        self.mesh = MeshQuad.init_tensor(self.y_nodes, self.z_nodes).with_boundaries(
            {
                "base": lambda x: x[1] == self.z_nodes[0],
                "wall": lambda x: x[0] == y0,
                "far_wall": lambda x: x[0] == y1,
            }
        )
        self.element = ElementQuad2()
        self.basis = Basis(self.mesh, self.element)
        self.size = self.basis.N
        self.dofs = self.basis.element_dofs.T  # (cells, 9)
        self.phi, self.grad = _reference_arrays(self.element, self.basis)
        self.inverse_jacobian = self.basis.mapping.invDF(self.basis.X)  # (2, 2, cells, points)
        """J⁻¹ at the quadrature points: ∇φ = J⁻ᵀ ∇̂φ (scikit-fem's H1 mapping)."""
        self.dx = self.basis.dx
        g = self.grad
        self.grad_products = {
            (a, b): np.einsum("kq,mq->qkm", g[a], g[b]).reshape(g.shape[2], -1) for a in range(2) for b in range(2)
        }
        """∂̂_a φ_k ∂̂_b φ_m at each quadrature point, (points, 81)."""
        self.y_points, self.z_points = np.asarray(self.basis.global_coordinates())
        fixed = np.concatenate([self.basis.get_dofs(name).all() for name in ("base", *sticking)])
        self.free = np.ones(self.size, dtype=bool)
        self.free[fixed] = False
        self.walls = walls
        if self.element.interior_dofs != 1 or self.dofs.shape[1] != 9:
            raise ValueError(
                f"{type(self.element).__name__} has {self.element.interior_dofs} interior "
                f"DOFs of {self.dofs.shape[1]}; the condensation expects Q2's one of nine"
            )
        self.interior = self.dofs[:, -1]
        """The cell-centre DOF of each cell (scikit-fem numbers a cell's interior DOF last)."""
        self.kept = self.free.copy()
        self.kept[self.interior] = False
        """Free DOFs other than the cell centres: those of the condensed system."""
        entries = [self.dofs[:, :-1]]
        if walls:
            facets = np.concatenate([self.mesh.boundaries[name] for name in walls])
            self.wall_basis = FacetBasis(self.mesh, self.element, facets=facets)
            self.wall_dofs = self.wall_basis.element_dofs.T  # (facets, 9)
            self.wall_phi = np.stack([np.asarray(phi[0]) for phi in self.wall_basis.basis], axis=1)
            self.wall_dx = self.wall_basis.dx
            self.wall_z = np.asarray(self.wall_basis.global_coordinates())[1]
            entries.append(self.wall_dofs[:, :-1])  # the cell centre vanishes on the wall
        rows = np.concatenate([np.repeat(d, d.shape[1], axis=1).ravel() for d in entries])
        cols = np.concatenate([np.tile(d, (1, d.shape[1])).ravel() for d in entries])
        self.pattern = SparsityPattern(rows, cols, self.kept)
        y_grid, z_grid = _node_grid(self.y_nodes), _node_grid(self.z_nodes)
        iy = np.searchsorted(y_grid, self.basis.doflocs[0] - 1e-12 * max(1.0, abs(y1)))
        iz = np.searchsorted(z_grid, self.basis.doflocs[1] - 1e-12 * max(1.0, self.z_nodes[-1]))
        self.grid_shape = (y_grid.size, z_grid.size)
        self.grid_order = np.empty(self.size, dtype=int)
        """DOF index of each node-grid point, row-major in (y, z)."""
        self.grid_order[iy * z_grid.size + iz] = np.arange(self.size)

    @property
    def shape(self) -> tuple[int]:
        """Shape of a field (one value per DOF)."""
        return (self.size,)

    @property
    def doflocs(self):
        """Coordinates (y, z) of the DOFs, each of shape :attr:`shape`."""
        return self.basis.doflocs[0], self.basis.doflocs[1]

    def on_grid(self, u):
        """The field ``u`` as values on the node grid of cell ends and midpoints."""
        return np.asarray(u)[self.grid_order].reshape(self.grid_shape)

    def field(self, u) -> TensorField:
        """The field ``u`` for evaluation at points and exact integrals."""
        return TensorField(self.y_nodes, self.z_nodes, self.on_grid(u))

    def at_points(self, u):
        """u, ∂u/∂y and ∂u/∂z at the cell quadrature points, each (cells, points)."""
        local = np.asarray(u)[self.dofs]  # (cells, 9)
        reference = [local @ self.grad[0], local @ self.grad[1]]
        j = self.inverse_jacobian
        return (
            local @ self.phi,
            j[0, 0] * reference[0] + j[1, 0] * reference[1],
            j[0, 1] * reference[0] + j[1, 1] * reference[1],
        )

    def integral(self, f) -> float:
        """∫∫ f dy dz of a point array ``f`` (cells, points)."""
        return float(np.sum(self.dx * f))

    def vector(self, f_y, f_z):
        """The DOF vector ∫∫ f_y ∂φ/∂y + f_z ∂φ/∂z over the basis functions φ."""
        j = self.inverse_jacobian
        local = sum((self.dx * (j[a, 0] * f_y + j[a, 1] * f_z)) @ self.grad[a].T for a in range(2))
        return np.bincount(self.dofs.ravel(), weights=local.ravel(), minlength=self.size)

    def load(self, f: float):
        """The DOF vector ∫∫ f φ of a constant ``f``."""
        local = f * self.dx @ self.phi.T
        return np.bincount(self.dofs.ravel(), weights=local.ravel(), minlength=self.size)

    def cell_matrices(self, c_yy, c_yz, c_zz):
        """Element matrices (cells, 81) of ∫∫ ∇φ_k · C ∇φ_m, C = [[c_yy, c_yz], [c_yz, c_zz]].

        With ∇φ = J⁻ᵀ∇̂φ the integrand is ∇̂φ_k · C' ∇̂φ_m, C' = J⁻¹ C J⁻ᵀ, so each element
        matrix is three products of the (cells, points) weights with the reference tables.
        """
        j = self.inverse_jacobian
        c = ((c_yy, c_yz), (c_yz, c_zz))

        def weight(a, b):  # dx (J⁻¹ C J⁻ᵀ)_ab
            return self.dx * sum(j[a, k] * c[k][m] * j[b, m] for k in range(2) for m in range(2))

        products = self.grad_products
        return (
            weight(0, 0) @ products[0, 0]
            + weight(1, 1) @ products[1, 1]
            + weight(0, 1) @ (products[0, 1] + products[1, 0])
        )

    def wall_values(self, u):
        """The field u at the wall quadrature points (facets, points)."""
        return (np.asarray(u)[self.wall_dofs][:, None, :] @ self.wall_phi)[:, 0]

    def wall_integral(self, f) -> float:
        """∫ f dz over the friction walls of a wall point array ``f``."""
        return float(np.sum(self.wall_dx * f))

    def wall_vector(self, f):
        """The DOF vector ∫ f φ dz over the friction walls."""
        local = self.wall_phi @ (self.wall_dx * f)[..., None]
        return np.bincount(self.wall_dofs.ravel(), weights=local.ravel(), minlength=self.size)

    def wall_matrices(self, c):
        """Element matrices (facets, 9, 9) of ∫ c φ_k φ_m dz over the friction walls."""
        weighted = self.wall_phi * (self.wall_dx * c)[:, None, :]
        return weighted @ self.wall_phi.transpose(0, 2, 1)

    def matrix(self, cells, wall=None) -> "TangentMatrix":
        """The matrix on the free DOFs summed from element matrices of the cells (and walls)."""
        return TangentMatrix(self, cells, wall)


class SparsityPattern:
    """The compressed-column pattern of the free–free block, from COO indices given once.

    ``rows``/``cols`` are the global DOF pairs of every element-matrix entry, in the order the
    values will later come; entries touching a fixed DOF are dropped. :meth:`matrix` sums the
    values into the pattern (one ``bincount``), so no sort or duplicate search is repeated.
    """

    def __init__(self, rows, cols, free):
        number = np.full(free.size, -1)
        self.n = int(np.count_nonzero(free))
        number[free] = np.arange(self.n)
        r, c = number[rows], number[cols]
        self.keep = np.flatnonzero((r >= 0) & (c >= 0))
        keys = c[self.keep] * self.n + r[self.keep]  # column-major
        unique, self.slot = np.unique(keys, return_inverse=True)
        self.indices = unique % self.n
        self.indptr = np.concatenate([[0], np.cumsum(np.bincount(unique // self.n, minlength=self.n))])
        self.nnz = unique.size

    def matrix(self, values) -> csc_array:
        """The matrix holding the sum of ``values`` (one per COO entry) in each position."""
        data = np.bincount(self.slot, weights=values[self.keep], minlength=self.nnz)
        return csc_array((data, self.indices, self.indptr), shape=(self.n, self.n))


class TangentMatrix:
    """A symmetric matrix on the free DOFs, from element matrices, with its cell centres condensed.

    A cell-centre DOF couples only inside its cell, so each is eliminated in its cell (static
    condensation, batched over cells): the Schur complement K_bb − K_bc K_cb / K_cc of the eight
    other DOFs is summed into the :class:`SparsityPattern`, solved by scipy's sparse LU (SuperLU,
    minimum-degree ordering on AᵀA + A), and the centres are recovered cell by cell.
    """

    def __init__(self, fe: Discretisation, cells, wall=None):
        self.fe, self.cells, self.wall = fe, cells.reshape(-1, 9, 9), wall
        self.pivot = self.cells[:, -1, -1]
        self.to_centre = self.cells[:, -1, :-1]
        schur = self.cells[:, :-1, :-1] - self.cells[:, :-1, -1:] * (self.to_centre / self.pivot[:, None])[:, None, :]
        values = [schur.ravel()]
        if wall is not None:
            values.append(wall.reshape(-1, 9, 9)[:, :-1, :-1].ravel())
        self.matrix = fe.pattern.matrix(np.concatenate(values))

    def solve(self, rhs):
        """The solution x of A x = ``rhs`` on the free DOFs, with x = 0 on the others."""
        from scipy.sparse.linalg import spsolve

        fe = self.fe
        centre = rhs[fe.interior]
        moved = self.cells[:, :-1, -1] * (centre / self.pivot)[:, None]
        reduced = rhs - np.bincount(fe.dofs[:, :-1].ravel(), weights=moved.ravel(), minlength=fe.size)
        x = np.zeros_like(rhs)
        x[fe.kept] = spsolve(self.matrix, reduced[fe.kept], permc_spec="MMD_AT_PLUS_A")
        x[fe.interior] = (centre - np.sum(self.to_centre * x[fe.dofs[:, :-1]], axis=1)) / self.pivot
        return x

    def dense(self):
        """The matrix over all DOFs, zero in the rows and columns of fixed DOFs; for tests."""
        fe, out = self.fe, np.zeros((self.fe.size, self.fe.size))
        blocks = [(fe.dofs, self.cells)]
        if self.wall is not None:
            blocks.append((fe.wall_dofs, self.wall.reshape(-1, 9, 9)))
        for dofs, local in blocks:
            np.add.at(out, (dofs[:, :, None], dofs[:, None, :]), local)
        out[~fe.free] = 0.0
        out[:, ~fe.free] = 0.0
        return out


def _node_grid(nodes):
    """Cell ends and midpoints of one axis, increasing."""
    grid = np.empty(2 * nodes.size - 1)
    grid[0::2] = nodes
    grid[1::2] = 0.5 * (nodes[:-1] + nodes[1:])
    return grid
