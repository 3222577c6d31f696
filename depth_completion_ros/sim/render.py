"""Embree ray casting of a world: camera images with exact dense depth, and lidar scans."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from embreex import rtcore_scene
from embreex.mesh_construction import TriangleMesh

from ..machine import usable_cpus
from ..sensors.camera import PinholeCamera
from ..sensors.lidar import SphericalLidar
from .textures import albedo

SKY_DEPTH = 256.0  # metres, the sky value of Virtual KITTI's depth maps


PARALLEL_RAYS = 100_000  # casts of more rays than this are split over the CPUs (Embree frees the GIL)


class Raycaster:
    """First-hit ray casting against a triangle mesh (Embree via embreex), on every CPU for large casts."""

    def __init__(self, mesh):
        self._scene = rtcore_scene.EmbreeScene()
        TriangleMesh(self._scene, np.ascontiguousarray(mesh.triangles, dtype=np.float32))
        self.face_normals = np.asarray(mesh.face_normals, dtype=np.float32)
        self._threads = usable_cpus()
        self._pool = ThreadPoolExecutor(self._threads) if self._threads > 1 else None

    def cast(self, origins: np.ndarray, directions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Distance along unit `directions` (inf on a miss) and the face hit (-1 on a miss)."""
        directions = np.ascontiguousarray(directions, dtype=np.float32).reshape(-1, 3)
        origins = np.ascontiguousarray(np.broadcast_to(origins, directions.shape), dtype=np.float32)
        if self._pool is None or len(directions) < PARALLEL_RAYS:
            hits = [self._scene.run(origins, directions, output=1)]
        else:
            bounds = np.linspace(0, len(directions), self._threads + 1).astype(int)
            hits = list(self._pool.map(lambda ab: self._scene.run(origins[ab[0]:ab[1]], directions[ab[0]:ab[1]], output=1),
                                       zip(bounds[:-1], bounds[1:])))
        face = np.concatenate([h["primID"] for h in hits]).astype(np.int64)
        t = np.where(face >= 0, np.concatenate([h["tfar"] for h in hits]), np.inf).astype(np.float32)
        return t, face

    def distances(self, origins: np.ndarray, directions: np.ndarray) -> np.ndarray:
        return self.cast(origins, directions)[0]


@dataclass
class Lighting:
    """Sun, sky and exposure of one sequence; `gain` varies slowly per frame (auto exposure)."""

    sun: np.ndarray
    ambient: float = 0.35
    sky_zenith: float = 0.55
    sky_horizon: float = 0.9

    @classmethod
    def from_seed(cls, seed: int) -> "Lighting":
        rng = np.random.default_rng(seed + 101)
        az, el = rng.uniform(0, 2 * np.pi), rng.uniform(np.deg2rad(25), np.deg2rad(60))
        sun = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        return cls(sun=sun, ambient=rng.uniform(0.25, 0.45))


def _shade(world, raycaster, lighting, points, dirs, faces):
    n = raycaster.face_normals[faces]
    n = np.where((np.einsum("ij,ij->i", n, dirs) > 0)[:, None], -n, n)
    a = albedo(world, points, n, faces)
    lambert = np.clip(n @ lighting.sun, 0.0, None).astype(np.float32)
    lit = lambert > 0
    shadow_t = np.full(len(points), np.inf, dtype=np.float32)
    if lit.any():
        shadow_t[lit] = raycaster.distances(points[lit] + 2e-3 * n[lit], np.broadcast_to(lighting.sun, (lit.sum(), 3)))
    lambert[np.isfinite(shadow_t)] = 0.0
    return a * (lighting.ambient + (1 - lighting.ambient) * lambert * 1.2), a, n


@lru_cache(maxsize=8)
def _unit_pixel_rays(width, height, fx, fy, cx, cy) -> tuple[np.ndarray, np.ndarray]:
    """Unit ray through every pixel centre in the camera frame and the length of its z = 1 ray
    (read-only; computing them took a seventh of a frame)."""
    rays = PinholeCamera.from_intrinsics(width, height, fx, fy, cx, cy).pixel_rays().reshape(-1, 3)
    norm = np.linalg.norm(rays, axis=1)
    unit = rays / norm[:, None]
    unit.flags.writeable = norm.flags.writeable = False
    return unit, norm


def render_camera(world, raycaster, lighting, camera: PinholeCamera, T_world_cam: np.ndarray,
                  rng: np.random.Generator, gain: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Grey mono8 image and exact z-depth (float32 metres, sky = 256) seen by a camera."""
    P = camera.P
    unit_rays, norm = _unit_pixel_rays(camera.width, camera.height, P[0, 0], P[1, 1], P[0, 2], P[1, 2])
    dirs = unit_rays @ T_world_cam[:3, :3].T
    origin = T_world_cam[:3, 3]
    t, faces = raycaster.cast(origin, dirs)
    hit = faces >= 0
    depth = np.full(len(t), SKY_DEPTH, dtype=np.float32)
    depth[hit] = np.minimum(t[hit] / norm[hit], SKY_DEPTH)
    radiance = np.empty(len(t), dtype=np.float32)
    points = origin + dirs[hit] * t[hit, None]
    radiance[hit] = _shade(world, raycaster, lighting, points, dirs[hit], faces[hit])[0]
    elevation = np.clip(dirs[~hit, 2], 0.0, 1.0)
    radiance[~hit] = lighting.sky_horizon + (lighting.sky_zenith - lighting.sky_horizon) * elevation
    signal = radiance * gain * 220.0
    noisy = signal + rng.normal(0.0, 1.0, signal.shape) * np.sqrt(4.0 + 0.05 * signal)
    image = np.clip(np.rint(noisy), 0, 255).astype(np.uint8)
    return image.reshape(camera.shape), depth.reshape(camera.shape)


def render_lidar(world, raycaster, lidar: SphericalLidar, T_world_lidar: np.ndarray, rng: np.random.Generator,
                 range_noise: float = 0.03, scan_period_ns: int = 100_000_000) -> dict:
    """One organised scan (rings x columns): xyz in the lidar frame, range, intensity,
    reflectivity, per-point time t (ns since scan start) and ring; zeros where there is no return.

    Returns vanish at grazing incidence and on dark surfaces (glass, foliage shadows), like a real
    Ouster. The scan is cast from one pose (no motion distortion) so ground truth stays exact.
    """
    dirs_l = lidar.ray_directions().reshape(-1, 3)
    dirs = dirs_l @ T_world_lidar[:3, :3].T
    origin = T_world_lidar[:3, 3]
    t, faces = raycaster.cast(origin, dirs)
    hit = (faces >= 0) & (t >= lidar.min_range) & (t <= lidar.max_range)
    n = raycaster.face_normals[np.where(hit, faces, 0)]
    cos_inc = np.abs(np.einsum("ij,ij->i", n, dirs))
    alb = np.zeros(len(t), dtype=np.float32)
    alb[hit] = albedo(world, origin + dirs[hit] * t[hit, None], n[hit], faces[hit])
    u = rng.random(len(t))
    grazing = cos_inc < 0.12
    dark = alb < 0.09
    keep = hit & ~(grazing & (u < 0.8)) & ~(dark & (u < 0.6))
    rng_m = np.where(keep, t + rng.normal(0.0, range_noise, len(t)), 0.0).astype(np.float32)
    rng_m[rng_m < lidar.min_range] = 0.0
    keep &= rng_m > 0
    xyz = (dirs_l * rng_m[:, None]).astype(np.float32)
    shape = (lidar.rings, lidar.columns)
    columns = np.tile(np.arange(lidar.columns), lidar.rings)
    intensity = np.where(keep, alb * cos_inc * 40000.0 / np.maximum(rng_m, 1.0) ** 2, 0.0)
    return {
        "xyz": xyz.reshape(*shape, 3),
        "range": rng_m.reshape(shape),
        "intensity": intensity.astype(np.float32).reshape(shape),
        "reflectivity": np.where(keep, alb * 255, 0).astype(np.uint16).reshape(shape),
        "t": (columns * (scan_period_ns // lidar.columns)).astype(np.uint32).reshape(shape),
        "ring": np.repeat(np.arange(lidar.rings), lidar.columns).reshape(shape),
    }


def render_range_image(raycaster: Raycaster, T_world_lidar: np.ndarray, lidar: SphericalLidar) -> np.ndarray:
    """Exact, noise-free range image (rings x columns, inf where nothing is hit)."""
    dirs = lidar.ray_directions().reshape(-1, 3) @ T_world_lidar[:3, :3].T
    return raycaster.distances(T_world_lidar[:3, 3], dirs).reshape(lidar.rings, lidar.columns)
