"""Tests of the tensor-product Q2 assembly and block solver against scikit-fem and dense algebra."""

import numpy as np
import pytest
from skfem import Basis, BilinearForm, ElementQuad2, LinearForm, MeshQuad

from chuteflow.steady.full_rheology.tensor_q2 import TensorQ2

Y_NODES = np.array([0.0, 0.1, 0.35, 0.7, 1.3])
Z_NODES = np.array([0.0, 0.2, 0.5, 1.0])


@pytest.fixture(scope="module")
def spaces():
    """Our space and scikit-fem's Q2 basis on the same graded tensor mesh, with the DOF map."""
    fe = TensorQ2(Y_NODES, Z_NODES)
    basis = Basis(MeshQuad.init_tensor(Y_NODES, Z_NODES), ElementQuad2())  # 5 × 5 Gauss points
    iy = np.searchsorted(fe.y_axis.grid, basis.doflocs[0] - 1e-12)
    iz = np.searchsorted(fe.z_axis.grid, basis.doflocs[1] - 1e-12)
    np.testing.assert_allclose(fe.y_axis.grid[iy], basis.doflocs[0], atol=1e-14)
    np.testing.assert_allclose(fe.z_axis.grid[iz], basis.doflocs[1], atol=1e-14)
    return fe, basis, iy * fe.shape[1] + iz


def coefficients(x, y):
    """A symmetric positive definite coefficient field C(y, z)."""
    return 1.0 + x * y, 0.3 * np.cos(x + y), 2.0 + y**2


def test_matrix_equals_scikit_fem(spaces):
    fe, basis, flat = spaces

    @BilinearForm
    def form(u, v, w):
        c_yy, c_yz, c_zz = coefficients(*w.x)
        return (c_yy * u.grad[0] * v.grad[0] + c_yz * (u.grad[0] * v.grad[1] + u.grad[1] * v.grad[0])
                + c_zz * u.grad[1] * v.grad[1])

    reference = np.zeros((flat.size, flat.size))
    reference[np.ix_(flat, flat)] = form.assemble(basis).toarray()
    full = np.ones_like(fe.weights)
    ours = fe.matrix(*(c * full for c in coefficients(fe.y_points, fe.z_points))).dense()
    np.testing.assert_allclose(ours, reference, atol=1e-13 * np.abs(reference).max())


def test_vector_values_and_integral_equal_scikit_fem(spaces):
    fe, basis, flat = spaces

    @LinearForm
    def form(v, w):
        y, z = w.x
        return np.sin(y) * v + z * v.grad[0] + y * z * v.grad[1]

    reference = np.zeros(flat.size)
    reference[flat] = form.assemble(basis)
    full = np.ones_like(fe.weights)
    y, z = fe.y_points * full, fe.z_points * full
    np.testing.assert_allclose(fe.vector(np.sin(y), z, y * z).ravel(), reference, atol=1e-15)
    ny, nz = fe.nodes
    u = np.sin(2 * ny + nz) * nz + ny**2
    values, _, _ = fe.at_points(u)
    points = basis.interpolate(u.ravel()[flat])
    assert fe.integral(values) == pytest.approx(float(np.sum(basis.dx * points)), rel=1e-14)


@pytest.mark.parametrize(
    ("fix_first", "fix_last"),
    [pytest.param(False, False, id="natural"), pytest.param(True, False, id="one-wall"),
     pytest.param(True, True, id="two-walls")],
)
def test_block_solver_equals_dense_solve(spaces, fix_first, fix_last):
    fe, _, _ = spaces
    full = np.ones_like(fe.weights)
    matrix = fe.matrix(*(c * full for c in coefficients(fe.y_points, fe.z_points)))
    rhs = np.random.default_rng(1).random(fe.shape)
    free = np.zeros(fe.shape, dtype=bool)
    free[:, 1:] = True  # row z = 0 fixed
    free[0] &= not fix_first
    free[-1] &= not fix_last
    dense, mask = matrix.dense(), free.ravel()
    expected = np.zeros(mask.size)
    expected[mask] = np.linalg.solve(dense[np.ix_(mask, mask)], rhs.ravel()[mask])
    x = matrix.solve(rhs, first_row=1, fix_first_line=fix_first, fix_last_line=fix_last)
    np.testing.assert_allclose(x.ravel(), expected, atol=1e-12 * np.abs(expected).max())
