"""Convergence orders of the full-rheology discretisation (§6): Q2 on a manufactured problem, û_f."""

import math

import numpy as np
from skfem import FacetBasis, LinearForm

from chuteflow.physics.walls import NO_SLIP
from chuteflow.steady.full_rheology import convergence_study
from chuteflow.steady.full_rheology.discretisation import Discretisation


def _poisson_error(cells: int) -> float:
    """L2 error of −Δu = (5π²/4) u on the unit square for u = sin(πy) sin(πz/2): u = 0 on y = 0 and
    z = 0 (Dirichlet DOFs, as the wall and base), ∂u/∂n = π cos(πy) sin(πz/2) on y = 1, 0 on z = 1.
    """
    nodes = 0.5 * (1.0 - np.cos(np.pi * np.linspace(0.0, 1.0, cells + 1)))  # graded to both ends
    fe = Discretisation(nodes, nodes, walls=(), sticking=("wall",))

    def exact(y, z):
        return np.sin(np.pi * y) * np.sin(0.5 * np.pi * z)

    @LinearForm
    def source(v, w):
        y, z = w.x
        return 1.25 * np.pi**2 * exact(y, z) * v

    @LinearForm
    def traction(v, w):  # ∂u/∂n on y = 1
        y, z = w.x
        return np.pi * np.cos(np.pi * y) * np.sin(0.5 * np.pi * z) * v

    edges = FacetBasis(fe.mesh, fe.element, facets=fe.mesh.boundaries["far_wall"])
    rhs = source.assemble(fe.basis) + traction.assemble(edges)
    ones = np.ones_like(fe.dx)
    u = fe.matrix(fe.cell_matrices(ones, 0.0 * ones, ones)).solve(np.where(fe.free, rhs, 0.0))
    values, _, _ = fe.at_points(u)
    return math.sqrt(fe.integral((values - exact(fe.y_points, fe.z_points)) ** 2))


def test_q2_discretisation_converges_at_third_order_in_l2():
    """Manufactured linear problem on the solver's discretisation: Q2 gives O(h³) in L2."""
    errors = [_poisson_error(cells) for cells in (4, 8, 16)]
    order = -np.polyfit(np.log([4, 8, 16]), np.log(errors), 1)[0]
    assert abs(order - 3.0) <= 0.3, f"observed L2 order {order:.2f}, errors {errors}"


def test_no_slip_mean_velocity_converges_at_second_order():
    """û_f of the no-slip channel (ε = 0.1, ζ = 26°) over levels 2, 4, 8: the changes shrink, the
    Richardson order is the expected 2 (it was only required to exceed 0.5 before), and the error
    estimate of the finest level is below its last change.
    """
    study = convergence_study(0.1, 26.0, NO_SLIP, levels=(2, 4, 8))
    d1, d2 = study.differences
    assert abs(d2) < abs(d1)
    assert abs(study.observed_order - 2.0) <= 0.3, study
    assert study.error_estimate < abs(d2)
