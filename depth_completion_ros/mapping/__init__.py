"""Multi-resolution probabilistic occupancy mapping (supereight2 MultiresOFusion, Tao et al. 2022).

Names load on first use (PEP 562) so that `dcr --help`, which imports mapping.commands, does not
pay for numba.
"""

from .. import lazy_exports

_EXPORTS = {
    "IntegrationStats": ".octree",
    "MapConfig": ".config",
    "OccupancyMap": ".octree",
    "inverse_sensor_model": ".sensor_model",
    "linear_sigma": ".sensor_model",
    "pixel_model": ".sensor_model",
}
__all__ = sorted(_EXPORTS)

__getattr__ = lazy_exports(__name__, _EXPORTS)
