"""Path planning on the occupancy map: a safe-space collision checker and OMPL's RRT*.

Names load on first use (PEP 562) so that `dcr --help` does not pay for numba or OMPL.
"""

import importlib

_EXPORTS = {
    "SafeSpace": ".safe_space",
    "PlanResult": ".rrt_star",
    "plan": ".rrt_star",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(_EXPORTS[name], __name__), name)
