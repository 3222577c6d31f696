"""Procedural albedo of every surface kind, evaluated at ray hit points (no UV maps needed).

Textures give a network the cues real images have: block and slab edges, window grids, foliage,
gravel. Facade coordinates: s runs along the wall (horizontal tangent), z is height.
"""

from __future__ import annotations

import numpy as np

from .noise import fractal_noise, hash01, value_noise


def _facade_coords(p, n):
    t = np.stack([-n[:, 1], n[:, 0]], axis=1)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-6)
    return p[:, 0] * t[:, 0] + p[:, 1] * t[:, 1], p[:, 2]


def _blocks(s, z, bw, bh, seed, mortar=0.03):
    """Running-bond blocks: per-block brightness jitter and dark mortar joints."""
    row = np.floor(z / bh)
    s_off = s / bw + 0.5 * (row % 2)
    col = np.floor(s_off)
    jitter = hash01(col.astype(np.int64), row.astype(np.int64), np.zeros_like(col, dtype=np.int64), seed) - 0.5
    fz, fs = z / bh - row, s_off - col
    joint = (fz < mortar / bh) | (fs < mortar / bw)
    return 1.0 + 0.25 * jitter, joint


def _facade(p, n, m):
    q = m.params
    s, z = _facade_coords(p, n)
    vertical = np.abs(n[:, 2]) < 0.5
    shade, joint = _blocks(s, z, q["block_w"], q["block_h"], m.seed)
    a = m.albedo * shade * np.where(joint, 0.55, 1.0)
    a *= 0.85 + 0.3 * fractal_noise(p, 1.5, m.seed, 2)
    # Window grid above the ground floor, doors on the ground floor.
    z_rel = z - q["ground"]
    storey = np.floor(z_rel / q["storey"])
    fz = z_rel / q["storey"] - storey
    col = np.floor(s / q["win_dx"])
    fs = s / q["win_dx"] - col
    win_s = np.abs(fs - 0.5) < q["win_w"] / (2 * q["win_dx"])
    win_z = (fz > 0.3) & (fz < 0.3 + q["win_h"] / q["storey"])
    frame_s = np.abs(fs - 0.5) < (q["win_w"] / 2 + 0.08) / q["win_dx"]
    frame_z = (fz > 0.3 - 0.08 / q["storey"]) & (fz < 0.3 + (q["win_h"] + 0.08) / q["storey"])
    upper = storey >= 1
    glass = (hash01(col.astype(np.int64), storey.astype(np.int64), np.ones_like(col, dtype=np.int64), m.seed) * 0.12 + 0.04)
    a = np.where(vertical & upper & frame_s & frame_z, 0.75, a)
    a = np.where(vertical & upper & win_s & win_z, glass, a)
    door = (col.astype(np.int64) % q["door_every"] == 0) & (np.abs(fs - 0.5) < 0.6 / q["win_dx"]) & (z_rel < 2.2) & ~upper
    return np.where(vertical & door, 0.12, a)


def _wall(p, n, m):
    s, z = _facade_coords(p, n)
    shade, joint = _blocks(s, z, m.params["block_w"], m.params["block_h"], m.seed, mortar=0.015)
    return m.albedo * shade * np.where(joint, 0.6, 1.0) * (0.85 + 0.3 * value_noise(p, 0.7, m.seed))


def _paving(p, n, m):
    slab = m.params["slab"]
    shade, joint = _blocks(p[:, 0], p[:, 1], slab, slab, m.seed, mortar=0.02)
    return m.albedo * shade * np.where(joint, 0.6, 1.0) * (0.8 + 0.4 * fractal_noise(p, 2.0, m.seed, 2))


def _asphalt(p, n, m):
    a = m.albedo * (0.8 + 0.4 * fractal_noise(p, 0.5, m.seed, 3))
    dash = (np.abs(p[:, 1]) < 0.08) & ((p[:, 0] % 6.0) < 3.0)
    edge = np.abs(np.abs(p[:, 1]) - (m.params["lane"] - 0.3)) < 0.08
    return np.where(dash | edge, 0.8, a)


def _noisy(scale, octaves, spread):
    def texture(p, n, m):
        return m.albedo * (1 - spread / 2 + spread * fractal_noise(p, scale, m.seed, octaves))
    return texture


def _bark(p, n, m):
    stretched = p * np.array([8.0, 8.0, 0.5])
    return m.albedo * (0.6 + 0.8 * value_noise(stretched, 1.0, m.seed))


def _wood(p, n, m):
    return m.albedo * (0.8 + 0.4 * np.sin(p[:, 0] * 40 + 3 * value_noise(p, 0.3, m.seed)) ** 2)


TEXTURES = {
    "facade": _facade,
    "wall": _wall,
    "paving": _paving,
    "asphalt": _asphalt,
    "grass": _noisy(0.6, 3, 0.7),
    "gravel": _noisy(0.15, 3, 0.6),
    "foliage": _noisy(0.25, 3, 1.0),
    "hedge": _noisy(0.15, 3, 0.9),
    "metal": _noisy(1.0, 1, 0.1),
    "bark": _bark,
    "wood": _wood,
    "car": _noisy(0.5, 1, 0.2),
}


def albedo(world, points: np.ndarray, normals: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Albedo in [0, 1] at hit points on the given faces of the world mesh."""
    mats = world.face_material[faces]
    out = np.empty(len(points), dtype=np.float32)
    for k in np.unique(mats):
        sel = mats == k
        m = world.materials[k]
        out[sel] = TEXTURES[m.kind](points[sel], normals[sel], m)
    return np.clip(out, 0.0, 1.0)
