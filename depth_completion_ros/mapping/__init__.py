"""Multi-resolution probabilistic occupancy mapping (supereight2 MultiresOFusion, Tao et al. 2022).

Names load on first use (PEP 562) so that `dcr --help`, which imports mapping.commands, does not
pay for numba.
"""

import importlib

_EXPORTS = {
    "MapConfig": ".config",
    "OccupancyMap": ".octree",
    "inverse_sensor_model": ".sensor_model",
    "linear_sigma": ".sensor_model",
    "pixel_model": ".sensor_model",
    "surface_thickness": ".sensor_model",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(_EXPORTS[name], __name__), name)
