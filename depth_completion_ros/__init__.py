"""Probabilistic depth completion and multi-resolution occupancy mapping for sparse lidar."""

__version__ = "0.1.0"


def lazy_exports(package: str, exports: dict[str, str]):
    """A module __getattr__ (PEP 562) that imports each exported name from its submodule on first
    use, so that light commands (`dcr --help`) never pay for numba, torch or OMPL."""
    import importlib

    def __getattr__(name):
        if name not in exports:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        return getattr(importlib.import_module(exports[name], package), name)

    return __getattr__
