"""Path planning on the occupancy map: a safe-space collision checker and OMPL's RRT*.

Names load on first use (PEP 562) so that `dcr --help` does not pay for numba or OMPL.
"""

from .. import lazy_exports

_EXPORTS = {
    "SafeSpace": ".safe_space",
    "PlanResult": ".rrt_star",
    "plan": ".rrt_star",
}
__all__ = sorted(_EXPORTS)

__getattr__ = lazy_exports(__name__, _EXPORTS)
