"""Tests of the scikit-fem core of the full-rheology solver (§6): basis types, assembly, condensed solve."""

import numpy as np
import pytest
import skfem
from skfem import BilinearForm, ElementQuad2, FacetBasis, LinearForm, MeshQuad

from chuteflow.physics.material import TABLE1
from chuteflow.physics.walls import Wall
from chuteflow.steady.full_rheology import scaled_section
from chuteflow.steady.full_rheology.discretisation import Discretisation
from chuteflow.steady.full_rheology.fem import _Model

Y_NODES = np.array([0.0, 0.1, 0.35, 0.7, 1.3])
Z_NODES = np.array([0.0, 0.2, 0.5, 1.0])


def coefficients(y, z):
    """A symmetric positive definite coefficient field C(y, z)."""
    return 1.0 + y * z, 0.3 * np.cos(y + z), 2.0 + z**2


@BilinearForm
def anisotropic_diffusion(u, v, w):
    c_yy, c_yz, c_zz = coefficients(*w.x)
    return (
        c_yy * u.grad[0] * v.grad[0]
        + c_yz * (u.grad[0] * v.grad[1] + u.grad[1] * v.grad[0])
        + c_zz * u.grad[1] * v.grad[1]
    )


@BilinearForm
def wall_mass(u, v, w):
    return (1.0 - w.x[1]) * u * v


@pytest.fixture(scope="module")
def fe():
    """Friction walls on both sides, so the wall FacetBasis spans two boundaries."""
    return Discretisation(Y_NODES, Z_NODES, walls=("wall", "far_wall"), sticking=())


def test_the_solver_core_is_scikit_fem():
    model = _Model(scaled_section(0.1, 26.0, Wall.coulomb(7.0), TABLE1), 2)
    assert isinstance(model.fe.basis, skfem.CellBasis)
    assert isinstance(model.fe.basis.elem, ElementQuad2)
    assert isinstance(model.fe.mesh, MeshQuad)
    assert isinstance(model.fe.wall_basis, FacetBasis)
    assert model.fe.dofs.shape == (model.fe.mesh.t.shape[1], 9)


def test_cell_matrices_equal_scikit_fem_bilinear_form(fe):
    reference = anisotropic_diffusion.assemble(fe.basis).toarray()
    local = fe.cell_matrices(*coefficients(fe.y_points, fe.z_points)).reshape(-1, 9, 9)
    ours = np.zeros_like(reference)
    np.add.at(ours, (fe.dofs[:, :, None], fe.dofs[:, None, :]), local)
    np.testing.assert_allclose(ours, reference, atol=1e-13 * np.abs(reference).max())


def test_vectors_and_wall_terms_equal_scikit_fem(fe):
    @LinearForm
    def flux(v, w):
        y, z = w.x
        return z * v.grad[0] + y * z * v.grad[1]

    np.testing.assert_allclose(fe.vector(fe.z_points, fe.y_points * fe.z_points), flux.assemble(fe.basis), atol=1e-15)
    np.testing.assert_allclose(fe.load(-0.5), LinearForm(lambda v, _: -0.5 * v).assemble(fe.basis), atol=1e-15)
    reference = wall_mass.assemble(fe.wall_basis).toarray()
    local = fe.wall_matrices(1.0 - fe.wall_z)
    ours = np.zeros_like(reference)
    np.add.at(ours, (fe.wall_dofs[:, :, None], fe.wall_dofs[:, None, :]), local)
    np.testing.assert_allclose(ours, reference, atol=1e-15)
    u = np.sin(fe.basis.doflocs[0]) + fe.basis.doflocs[1] ** 2
    expected = float(np.sum(fe.wall_basis.dx * fe.wall_basis.interpolate(u)))
    assert fe.wall_integral(fe.wall_values(u)) == pytest.approx(expected, rel=1e-14)


@pytest.mark.parametrize(
    "sticking", [pytest.param((), id="friction-walls"), pytest.param(("wall",), id="no-slip-wall")]
)
def test_condensed_solve_equals_a_dense_solve(sticking):
    walls = () if sticking else ("wall", "far_wall")
    fe = Discretisation(Y_NODES, Z_NODES, walls=walls, sticking=sticking)
    wall = fe.wall_matrices(1.0 - fe.wall_z) if walls else None
    matrix = fe.matrix(fe.cell_matrices(*coefficients(fe.y_points, fe.z_points)), wall)
    rhs = np.where(fe.free, np.random.default_rng(1).random(fe.size), 0.0)
    dense = matrix.dense()
    expected = np.zeros(fe.size)
    expected[fe.free] = np.linalg.solve(dense[np.ix_(fe.free, fe.free)], rhs[fe.free])
    np.testing.assert_allclose(matrix.solve(rhs), expected, atol=1e-12 * np.abs(expected).max())
