"""Brent's method for a bracketed root, without importing ``scipy.optimize``.

A line-by-line port of ``brentq`` in scipy (``scipy/optimize/Zeros/brentq.c``, after Brent
1973, *Algorithms for Minimization without Derivatives*, ch. 4): the same iterates, hence the
same roots to the last bit (tests/unit/base/test_roots.py checks this against scipy).  Importing
``scipy.optimize`` costs about 0.3 s, most of a ``chuteflow depth-averaged`` run.
"""

import math
from collections.abc import Callable


class RootNotConverged(RuntimeError):
    """Brent's method did not meet its tolerance within the iteration limit."""


def _ratio(numerator: float, denominator: float) -> float:
    """``numerator/denominator`` as C computes it: ±inf or NaN instead of an exception (a bisection follows)."""
    if denominator == 0.0:
        return math.inf if numerator != 0.0 else math.nan
    return numerator / denominator


def brentq(
    f: Callable[[float], float],
    a: float,
    b: float,
    *,
    xtol: float = 2e-12,
    rtol: float = 8.881784197001252e-16,
    maxiter: int = 100,
) -> float:
    """A root of ``f`` in [``a``, ``b``], where ``f(a)`` and ``f(b)`` differ in sign.

    Converged when the bracket is narrower than ``xtol + rtol·|x|``.  Raises ``ValueError`` if
    the ends do not bracket a root and :class:`RootNotConverged` after ``maxiter`` iterations.
    """
    x_pre, x_cur = float(a), float(b)
    f_pre, f_cur = f(x_pre), f(x_cur)
    if f_pre == 0.0:
        return x_pre
    if f_cur == 0.0:
        return x_cur
    if math.copysign(1.0, f_pre) == math.copysign(1.0, f_cur):
        raise ValueError(f"f(a) = {f_pre:g} and f(b) = {f_cur:g} must differ in sign (a = {a:g}, b = {b:g})")
    x_blk = f_blk = s_pre = s_cur = 0.0
    for _ in range(maxiter):
        if f_pre != 0.0 and f_cur != 0.0 and math.copysign(1.0, f_pre) != math.copysign(1.0, f_cur):
            x_blk, f_blk = x_pre, f_pre
            s_pre = s_cur = x_cur - x_pre
        if abs(f_blk) < abs(f_cur):
            x_pre, x_cur, x_blk = x_cur, x_blk, x_cur
            f_pre, f_cur, f_blk = f_cur, f_blk, f_cur
        delta = (xtol + rtol * abs(x_cur)) / 2.0
        s_bis = (x_blk - x_cur) / 2.0
        if f_cur == 0.0 or abs(s_bis) < delta:
            return x_cur
        if abs(s_pre) > delta and abs(f_cur) < abs(f_pre):
            if x_pre == x_blk:  # secant step
                s_try = _ratio(-f_cur * (x_cur - x_pre), f_cur - f_pre)
            else:  # inverse quadratic extrapolation
                d_pre = (f_pre - f_cur) / (x_pre - x_cur)
                d_blk = (f_blk - f_cur) / (x_blk - x_cur)
                s_try = _ratio(-f_cur * (f_blk * d_blk - f_pre * d_pre), d_blk * d_pre * (f_blk - f_pre))
            if 2.0 * abs(s_try) < min(abs(s_pre), 3.0 * abs(s_bis) - delta):
                s_pre, s_cur = s_cur, s_try
            else:
                s_pre = s_cur = s_bis
        else:
            s_pre = s_cur = s_bis
        x_pre, f_pre = x_cur, f_cur
        x_cur += s_cur if abs(s_cur) > delta else (delta if s_bis > 0 else -delta)
        f_cur = f(x_cur)
    raise RootNotConverged(f"no convergence in {maxiter} iterations; last x = {x_cur!r}, f = {f_cur!r}")
