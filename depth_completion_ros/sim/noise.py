"""Deterministic value noise: the basis of every procedural texture (numba kernels, one pass per
point with no temporaries). Serial kernels: the simulator renders whole frames on several threads
at once, which numba's parallel kernels (workqueue layer) do not allow."""

from __future__ import annotations

import numpy as np
from numba import njit

_PRIMES = (np.uint64(73856093), np.uint64(19349663), np.uint64(83492791))


def _seed_mix(seed: int) -> np.uint64:
    return np.uint64(seed * 2654435761 % (1 << 32))


@njit(cache=True, nogil=True, inline="always")
def _hash(ix, iy, iz, mix):
    """A cheap integer hash of a lattice point to a uniform float32 in [0, 1)."""
    h = (np.uint64(ix) * _PRIMES[0]) ^ (np.uint64(iy) * _PRIMES[1]) ^ (np.uint64(iz) * _PRIMES[2])
    h ^= mix
    h ^= h >> np.uint64(13)
    h *= np.uint64(0x5BD1E995)
    h ^= h >> np.uint64(15)
    return np.float32(h & np.uint64(0xFFFFFF)) / np.float32(1 << 24)


@njit(cache=True, nogil=True)
def _hash_points(ix, iy, iz, mix):
    out = np.empty(len(ix), np.float32)
    for k in range(len(ix)):
        out[k] = _hash(ix[k], iy[k], iz[k], mix)
    return out


@njit(cache=True, nogil=True)
def _value_noise(p, scale, mix):
    out = np.empty(len(p), np.float32)
    one, two, three = np.float32(1), np.float32(2), np.float32(3)
    for k in range(len(p)):
        i = np.empty(3, np.int64)
        f = np.empty(3, np.float32)
        for a in range(3):
            q = p[k, a] / scale
            fl = np.floor(q)
            i[a] = np.int64(fl)
            t = np.float32(q - fl)
            f[a] = t * t * (three - two * t)
        total = np.float32(0)
        for dx in range(2):
            wx = f[0] if dx else one - f[0]
            for dy in range(2):
                wy = f[1] if dy else one - f[1]
                for dz in range(2):
                    wz = f[2] if dz else one - f[2]
                    total += wx * wy * wz * _hash(i[0] + dx, i[1] + dy, i[2] + dz, mix)
        out[k] = total
    return out


def hash01(ix: np.ndarray, iy: np.ndarray, iz: np.ndarray, seed: int) -> np.ndarray:
    """Uniform [0, 1) value per integer lattice point (no tables)."""
    ix, iy, iz = (np.ascontiguousarray(a, np.int64).ravel() for a in np.broadcast_arrays(ix, iy, iz))
    return _hash_points(ix, iy, iz, _seed_mix(seed))


def value_noise(p: np.ndarray, scale: float, seed: int) -> np.ndarray:
    """Trilinearly interpolated lattice noise in [0, 1) at points p (N x 3) with lattice spacing `scale` m."""
    return _value_noise(np.ascontiguousarray(p, np.float64).reshape(-1, 3), float(scale), _seed_mix(seed))


def fractal_noise(p: np.ndarray, scale: float, seed: int, octaves: int = 3) -> np.ndarray:
    """Sum of octaves of value noise, normalised to [0, 1)."""
    total = np.zeros(len(p), dtype=np.float32)
    amplitude, norm = 1.0, 0.0
    for k in range(octaves):
        total += amplitude * value_noise(p, scale / 2**k, seed + 7919 * k)
        norm += amplitude
        amplitude *= 0.5
    return total / norm
