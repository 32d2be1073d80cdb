"""Either theory's steady solution of a channel, chosen by the theory's name.

Both solutions offer the same interface: ``u_f``, ``depth_averaged_velocity(ŷ)``,
``surface_velocity(ŷ)``, ``width_averaged_velocity(ẑ)`` and ``velocity(ŷ, ẑ)``, so no caller
needs to know which theory made one.  Kept apart from :mod:`chuteflow.steady.channel` so that
code using only the depth-averaged theory does not depend on the full rheology's sources.
"""

from chuteflow.steady.channel import Channel
from chuteflow.steady.depth_averaged import DepthAveragedSolution, solve_depth_averaged
from chuteflow.steady.full_rheology import FullRheologySolution, solve_full_rheology
from chuteflow.steady.theory import DEPTH_AVERAGED, check_theory


def solve(channel: Channel, theory: str = DEPTH_AVERAGED, **options) -> DepthAveragedSolution | FullRheologySolution:
    """The scaled solution of ``theory`` (:data:`~chuteflow.steady.theory.THEORIES`) in ``channel``.

    ``options`` go to the solver (:func:`~chuteflow.steady.depth_averaged.solve_depth_averaged`:
    ``tolerance``; :func:`~chuteflow.steady.full_rheology.solve_full_rheology`: ``resolution``,
    ``regularisation``, ``start``, …).  Without options the depth-averaged solution is the one
    the channel caches (:attr:`Channel.solution`).
    """
    if check_theory(theory) == DEPTH_AVERAGED:
        if not options:
            return channel.solution
        return solve_depth_averaged(channel.eps, channel.slope_deg, channel.wall, material=channel.material, **options)
    return solve_full_rheology(channel.eps, channel.slope_deg, channel.wall, material=channel.material, **options)
