"""Deterministic, vectorised value noise: the basis of every procedural texture."""

from __future__ import annotations

import numpy as np

_PRIMES = np.array([73856093, 19349663, 83492791], dtype=np.uint64)


def hash01(ix: np.ndarray, iy: np.ndarray, iz: np.ndarray, seed: int) -> np.ndarray:
    """Uniform [0, 1) value per integer lattice point (a cheap integer hash, no tables)."""
    h = (ix.astype(np.uint64) * _PRIMES[0]) ^ (iy.astype(np.uint64) * _PRIMES[1]) ^ (iz.astype(np.uint64) * _PRIMES[2])
    h ^= np.uint64(seed * 2654435761 % (1 << 32))
    h ^= h >> np.uint64(13)
    h *= np.uint64(0x5BD1E995)
    h ^= h >> np.uint64(15)
    return (h & np.uint64(0xFFFFFF)).astype(np.float32) / np.float32(1 << 24)


def value_noise(p: np.ndarray, scale: float, seed: int) -> np.ndarray:
    """Trilinearly interpolated lattice noise in [0, 1) at points p (N x 3) with lattice spacing `scale` m."""
    q = p / scale
    i = np.floor(q)
    f = (q - i).astype(np.float32)
    f = f * f * (3 - 2 * f)
    i = i.astype(np.int64)
    out = np.zeros(len(p), dtype=np.float32)
    for dx in (0, 1):
        wx = f[:, 0] if dx else 1 - f[:, 0]
        for dy in (0, 1):
            wy = f[:, 1] if dy else 1 - f[:, 1]
            for dz in (0, 1):
                wz = f[:, 2] if dz else 1 - f[:, 2]
                out += wx * wy * wz * hash01(i[:, 0] + dx, i[:, 1] + dy, i[:, 2] + dz, seed)
    return out


def fractal_noise(p: np.ndarray, scale: float, seed: int, octaves: int = 3) -> np.ndarray:
    """Sum of octaves of value noise, normalised to [0, 1)."""
    total = np.zeros(len(p), dtype=np.float32)
    amplitude, norm = 1.0, 0.0
    for k in range(octaves):
        total += amplitude * value_noise(p, scale / 2**k, seed + 7919 * k)
        norm += amplitude
        amplitude *= 0.5
    return total / norm
