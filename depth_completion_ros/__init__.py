"""Probabilistic depth completion and multi-resolution occupancy mapping for sparse lidar."""

__version__ = "0.1.0"
