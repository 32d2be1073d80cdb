"""The Runge–Kutta steps of ``time_stepping``: their tableaux, the time step they allow, a stage's Courant check."""

import numpy as np
import pytest

from chuteflow.unsteady import kernels
from chuteflow.unsteady.grid import initial_state
from chuteflow.unsteady.scenario import TIME_STEPPING, scenario_from_mapping
from chuteflow.unsteady.solver import TABLEAUX, Model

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


def uniform_model(viscous: bool, cells_y: int, viscous_stepping: str = "explicit"):
    """A model and its state: uniform flow in a periodic channel, friction at the slope's angle
    (so no source changes the speeds), and the padded work arrays of ``kernels.integrate``.
    """
    scenario = scenario_from_mapping(
        {
            "slope_deg": 26.0,
            "basal_friction": {"coulomb_deg": 26.0},
            "viscous": viscous,
            "domain": {
                "length_m": 0.04,
                "cells_x": 8,
                "x_boundary": "periodic",
                "width_m": 0.01,
                "cells_y": cells_y,
                "walls": "frictionless",
            },
            "initial": {"kind": "uniform", "thickness_m": 0.005, "velocity_m_s": 0.5},
            "end_time_s": 0.1,
            "output_interval_s": 0.1,
            "viscous_stepping": viscous_stepping if viscous else "auto",
        }
    )
    model = Model.of(scenario)
    q = initial_state(model.grid, scenario.initial)
    h = np.empty((q.shape[1] + 2 * kernels.GHOSTS, q.shape[2] + 2 * kernels.GHOSTS))
    return model, q, h, np.empty_like(h), np.empty_like(h)


def time_step(model, q, h, u, v, ssp, implicit=False):
    """Δt of kernels.stable_time_step for the model's state with SSP coefficient ``ssp``, which
    takes the column operator if and only if ``implicit``.
    """
    bounds = model.boundaries
    dt, takes_columns = kernels.stable_time_step(
        q, 0.0, bounds.kind, model.walls.kind, True, False, model.params, ssp, h, u, v, 1
    )
    assert takes_columns == implicit
    return dt


@pytest.mark.parametrize("cells_y", [4, 64])
def test_auto_takes_the_column_operator_where_it_lets_the_step_grow_by_more_than_the_gain(cells_y):
    """Scenario schema: on 2.5 mm cells across the viscous limit does not bind and ``auto`` steps
    explicitly; on 0.16 mm cells it would cut the step 5.2-fold, and ``auto`` takes W and the
    step ``implicit`` takes, within 3 % of the Courant step (the limit of the explicit x terms).
    """
    courant = time_step(*uniform_model(viscous=False, cells_y=cells_y), 2.0)
    explicit = time_step(*uniform_model(True, cells_y, "explicit"), 2.0)
    implicit = time_step(*uniform_model(True, cells_y, "implicit"), 2.0, implicit=True)
    binds = implicit > kernels.AUTO_GAIN * explicit
    assert binds == (cells_y == 64)
    assert time_step(*uniform_model(True, cells_y, "auto"), 2.0, implicit=binds) == (implicit if binds else explicit)
    assert 0.97 * courant < implicit <= courant


def test_the_courant_limit_is_stretched_by_the_ssp_coefficient_and_the_viscous_limit_is_not():
    """Solver docstring: Δt = min(C cfl/r, 1/(r/C + 1/Δt_ν)).  Inviscid, Δt doubles with C = 2;
    on cells fine enough for the viscous limit to bind, 1/Δt_ν from the C = 1 step predicts the
    C = 2 step, which is then less than twice it.
    """
    model, q, h, u, v = uniform_model(viscous=False, cells_y=4)
    assert time_step(model, q, h, u, v, 2.0) == 2.0 * time_step(model, q, h, u, v, 1.0)
    model, q, h, u, v = uniform_model(viscous=True, cells_y=64)
    rate = model.cfl / time_step(*uniform_model(viscous=False, cells_y=64), 1.0)
    one, two = time_step(model, q, h, u, v, 1.0), time_step(model, q, h, u, v, 2.0)
    assert one < model.cfl / rate  # the viscous limit binds here
    assert two == pytest.approx(1.0 / (rate / 2.0 + (1.0 / one - rate)), rel=1e-12)
    assert two < 1.5 * one


@pytest.mark.parametrize("name", TIME_STEPPING)
def test_a_step_is_refused_once_a_stage_breaks_the_courant_condition(name):
    """kernels._step: each stage is a forward-Euler step of (d_k/c_k) Δt, so Δt may reach the SSP
    coefficient over r before the Courant number of a stage reaches 1, and not beyond.
    """
    model, q, h, u, v = uniform_model(viscous=False, cells_y=4)
    tableau = TABLEAUX[name]
    rate = model.cfl / time_step(model, q, h, u, v, 1.0)
    largest = kernels.ssp_coefficient(tableau) / rate
    outcomes = []
    for dt in (0.98 * largest, 1.02 * largest):
        outcome, _ = kernels._step(
            q, 0.0, dt, model.boundaries.kind, model.walls.kind, True, False, model.params, False, tableau,
            kernels.stage_times_and_weights(tableau), h, u, v, kernels._scratch(q), np.empty_like(q),
            np.empty(kernels.COLUMN_ITERATIONS + 1), 1,
        )  # fmt: skip
        outcomes.append(outcome)
    assert outcomes == [kernels.STEP_OK, kernels.STEP_COURANT]
