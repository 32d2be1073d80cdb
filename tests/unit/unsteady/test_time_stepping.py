"""The Runge–Kutta steps of ``time_stepping`` (kernels.ssp_coefficient, kernels.stage_times_and_weights)."""

import numpy as np
import pytest

from chuteflow.unsteady import kernels
from chuteflow.unsteady.scenario import TIME_STEPPING
from chuteflow.unsteady.solver import TABLEAUX

ORDER = {"ssp_rk43": 3, "ssp_rk3": 3, "ssp_rk2": 2}
SSP_COEFFICIENT = {"ssp_rk43": 2.0, "ssp_rk3": 1.0, "ssp_rk2": 1.0}


def butcher_matrix(tableau: np.ndarray) -> np.ndarray:
    """A with stage k = q + Δt Σ_j A_kj R(q^{(j)}), one row per stage and a last row for q^{n+1},
    built from the (c_k, d_k) rows by expanding q + c_k (q^{(k)} − q) + d_k Δt R(q^{(k)}).
    """
    stages = tableau.shape[0]
    a = np.zeros((stages + 1, stages))
    for k, (c, d) in enumerate(tableau):
        a[k + 1] = c * a[k]
        a[k + 1, k] += d
    return a


def test_every_time_stepping_has_a_tableau_and_a_known_order():
    assert set(TABLEAUX) == set(TIME_STEPPING) == set(ORDER)


@pytest.mark.parametrize("name", TIME_STEPPING)
def test_stage_times_and_weights_meet_the_order_conditions(name):
    """Σ b = 1 and Σ b τ = ½ (second order); third order adds Σ b τ² = ⅓ and Σ b A τ = ⅙."""
    tableau = TABLEAUX[name]
    a = butcher_matrix(tableau)
    times, weights = kernels.stage_times_and_weights(tableau)
    np.testing.assert_allclose(times, a[:-1].sum(axis=1), atol=1e-15)
    np.testing.assert_allclose(weights, a[-1], atol=1e-15)
    conditions = [weights.sum() - 1.0, weights @ times - 0.5]
    if ORDER[name] >= 3:
        conditions += [weights @ times**2 - 1.0 / 3.0, weights @ a[:-1] @ times - 1.0 / 6.0]
    np.testing.assert_allclose(conditions, 0.0, atol=1e-14)


@pytest.mark.parametrize("name", TIME_STEPPING)
def test_each_stage_is_a_convex_combination_with_a_forward_euler_step(name):
    """0 < c_k ≤ 1, d_k > 0, c_0 = 1, and the SSP coefficient is min c_k/d_k."""
    tableau = TABLEAUX[name]
    c, d = tableau.T
    assert c[0] == 1.0 and np.all((c > 0.0) & (c <= 1.0)) and np.all(d > 0.0)
    assert kernels.ssp_coefficient(tableau) == pytest.approx(SSP_COEFFICIENT[name], rel=1e-15)
