"""The reconstruction pipeline of Tao et al. (IROS 2022), one frame at a time:

1. every lidar scan is masked to the sparse beams and fused raw with the linear sigma model;
2. for every camera, the sparse beams are projected into the image, the network completes them into
   dense depth and sigma, and the map fuses the completion, rejecting pixels whose sigma is more than
   rho times the sensor model's.

Two protocols share these steps. The robot's (raw16, raw64, completed) fuses every scan as a 360-degree
range image, and completed adds the cameras' completed depth on top. The paper's Table II (sparse16,
sparse64, completed_only) fuses depth images in the cameras' view only: the kept returns projected into
each camera as a sparse depth image with the linear sigma model, or the completed images alone.

A completion keeps what it was given: where the sparse image holds a lidar return, the map fuses
that return with the sensor's sigma(d), not the network's estimate of it (the replacement step of
CSPN, Cheng et al. 2018), so the rho gate never rejects depth the lidar measured.

Two kinds of completed pixel have errors heavy-tailed far beyond any calibrated sigma, and they are
where completed depth carves free space through surfaces: pixels the lidar does not bracket (no kept
return above and below them in their column: the ground below the lowest ring, the tops of buildings
above the highest), which the network extrapolates, and pixels on a depth edge (the completed depth
of their 5 x 5 neighbourhood spans more than 10 %), which it blends between foreground and
background. Unless `fuse_untrusted`, their sigma is set to infinity, so the map rejects them as it
rejects any sigma beyond rho sigma(d).

With every 360-degree scan the robot's protocol also fuses the ball of `body_radius` around the lidar
as free: the robot's body was there, in the lidar's blind zone, so a planner can start where it stands.

Arrays in, arrays out, no ROS: `dcr map` drives it from a bag, the mapper node from topics.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .mapping import MapConfig, OccupancyMap
from .mapping.sensor_model import linear_sigma
from .sensors.camera import PinholeCamera
from .sensors.lidar import SphericalLidar, beam_mask, range_image_from_points
from .sensors.projection import lidar_support, project_to_depth
from .sensors.se3 import check_rigid, invert

INPUTS = ("raw16", "raw64", "completed", "sparse16", "sparse64", "completed_only")
FULL_BEAM_INPUTS = ("raw64", "sparse64")  # the inputs that keep all 64 beams
LIDAR_RATE_HZ = 5.0  # the paper integrates lidar at 5 Hz
# The robot's body around its lidar, fused free at every scan: more than a planner's 0.3 m robot plus
# its half-voxel margin, so the robot's own pose is a valid start.
BODY_RADIUS_M = 0.5


@dataclass(frozen=True)
class PipelineConfig:
    input: str = "completed"  # one of INPUTS (see the module docstring for the two protocols)
    keep_every_nth_ring: int = 4  # 64 -> 16 beams
    body_radius: float = BODY_RADIUS_M  # the ball around the lidar fused free with each 360-degree scan (0: none)
    fuse_untrusted: bool = False  # fuse extrapolated and depth-edge completed pixels too (see the module docstring)

    def __post_init__(self):
        if self.input not in INPUTS:
            raise ValueError(f"input must be one of {INPUTS}, got {self.input!r}")
        if self.keep_every_nth_ring < 1:
            raise ValueError(f"keep_every_nth_ring must be >= 1, got {self.keep_every_nth_ring}")
        if not 0 <= self.body_radius < 10:
            raise ValueError(f"body_radius must lie in [0, 10) m, got {self.body_radius}")

    @property
    def fuses_scan(self) -> bool:
        """The 360-degree scan is fused with the spherical lidar model (the robot's protocol)."""
        return self.input in ("raw16", "raw64", "completed")

    @property
    def projects_scan(self) -> bool:
        """The kept returns are fused as sparse depth images in the cameras' view (the paper's raw rows)."""
        return self.input in ("sparse16", "sparse64")

    @property
    def completes(self) -> bool:
        """Each camera's sparse depth is completed and fused with its sigma, rho-gated."""
        return self.input in ("completed", "completed_only")

    @property
    def uses_cameras(self) -> bool:
        return self.projects_scan or self.completes

    def kept_returns(self, xyz: np.ndarray, rings: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Finite returns of the beams this input keeps (all 64 for raw64 and sparse64): N x 3 points and their rings.

        Keeping is idempotent (kept rings keep their indices), so a cloud already thinned by the sync
        node passes through unchanged."""
        xyz = np.asarray(xyz, dtype=np.float32).reshape(-1, 3)
        rings = np.asarray(rings).reshape(-1)
        if self.input not in FULL_BEAM_INPUTS:  # the beams first: the finite test then reads a quarter of the cloud
            kept = beam_mask(rings, self.keep_every_nth_ring)
            xyz, rings = xyz[kept], rings[kept]
        valid = np.all(np.isfinite(xyz), axis=1) & (np.einsum("ij,ij->i", xyz, xyz) > 0)
        return xyz[valid], rings[valid]


EDGE_WINDOW_PX = 5
EDGE_RELATIVE_SPAN = 0.1  # (max - min) / depth over the window above which a pixel lies on a depth edge


def trusted_pixels(depth: np.ndarray, sparse: np.ndarray) -> np.ndarray:
    """Completed pixels the lidar brackets and that lie on no depth edge (see the module docstring)."""
    depth = np.asarray(depth, dtype=np.float32)
    return lidar_support(sparse) & off_depth_edges(depth, EDGE_WINDOW_PX // 2, EDGE_RELATIVE_SPAN)


def off_depth_edges(depth: np.ndarray, radius: int, most: float) -> np.ndarray:
    """Whether (max - min) / depth over each pixel's (2 radius + 1)^2 window, clipped at the borders, is at
    most `most` (float32 depth). A NaN counts as +inf, so its window is on an edge. OpenCV's dilation
    and erosion give the window's extremes exactly as scipy's maximum_filter and minimum_filter do
    (replicated borders, as their 'reflect', hold no new extremes): completion_for_map costs 4.0-4.9 ms
    of CPU a frame at 848x480 on one thread of the AMD EPYC, against 20-25 ms with scipy's filters."""
    import cv2

    value = np.where(np.isnan(depth), np.float32(np.inf), depth)
    window = np.ones((2 * radius + 1, 2 * radius + 1), np.uint8)
    highest = cv2.dilate(value, window, borderType=cv2.BORDER_REPLICATE)
    lowest = cv2.erode(value, window, borderType=cv2.BORDER_REPLICATE)
    with np.errstate(invalid="ignore", divide="ignore"):
        return (highest - lowest) / depth <= np.float32(most)


def completion_for_map(depth: np.ndarray, sigma: np.ndarray, sparse: np.ndarray, fuse_untrusted: bool = False,
                       map_config: MapConfig = MapConfig()) -> tuple[np.ndarray, np.ndarray]:
    """The completed depth and sigma the map fuses: the lidar's own returns kept as measured, with the
    map's sensor sigma(d), and sigma infinite (no ray) where a completed pixel is not trusted, unless
    `fuse_untrusted` (see the module docstring)."""
    sparse = np.asarray(sparse, np.float32)
    depth = np.array(depth, np.float32)
    sigma = np.array(sigma, np.float32)
    if not fuse_untrusted:
        sigma[~trusted_pixels(depth, sparse)] = np.inf
    measured = sparse > 0
    depth[measured] = sparse[measured]
    sigma[measured] = linear_sigma(sparse[measured], map_config)
    return depth, sigma


class ReconstructionPipeline:
    """The map and the steps that feed it. `completer` may be left out where the completion runs
    elsewhere (the mapper node fuses what the depth_completion node sends)."""

    def __init__(self, occupancy: OccupancyMap, lidar: SphericalLidar, config: PipelineConfig = PipelineConfig(),
                 completer=None):
        self.map = occupancy
        self.lidar = lidar
        self.config = config
        self.completer = completer

    @property
    def uses_cameras(self) -> bool:
        return self.config.uses_cameras

    def integrate_scan(self, xyz: np.ndarray, rings: np.ndarray, T_world_lidar: np.ndarray, cameras=()) -> int:
        """Fuse one scan (organised or not) of the kept beams as the input says: as a 360-degree range
        image, or projected into each of `cameras` [(camera, T_lidar_cam)] as a sparse depth image.
        The completing inputs fuse their cameras with complete_views and fuse_completion. Returns the
        returns used."""
        points, kept_rings = self.config.kept_returns(xyz, rings)
        if np.any(kept_rings >= self.lidar.rings) or np.any(kept_rings < 0):
            raise ValueError(f"ring indices must lie in [0, {self.lidar.rings}) for lidar {self.lidar.name!r}")
        T_world_lidar = check_rigid(T_world_lidar, "T_world_lidar")
        if self.config.fuses_scan:
            self.map.integrate_scan(range_image_from_points(points, self.lidar, kept_rings), self.lidar, T_world_lidar)
            if self.config.body_radius > 0:
                self.map.integrate_free_ball(T_world_lidar[:3, 3], self.config.body_radius)
        if self.config.projects_scan:
            for camera, T_lidar_cam in cameras:
                T_lidar_cam = check_rigid(T_lidar_cam, "T_lidar_cam")
                sparse = project_to_depth(points, invert(T_lidar_cam), camera, max_range=self.map.config.max_range)
                self.map.integrate_depth(sparse, None, camera, T_world_lidar @ T_lidar_cam)
        return len(points)

    def fuse_completion(self, depth: np.ndarray, sigma: np.ndarray, camera: PinholeCamera, T_world_cam: np.ndarray):
        """Fuse completed depth and its sigma; pixels with sigma > rho * sigma(d) are rejected by the map."""
        self.map.integrate_depth(depth, sigma, camera, T_world_cam)

    def complete_views(self, views: list, xyz: np.ndarray, rings: np.ndarray, T_world_lidar: np.ndarray) -> list:
        """Complete the sparse projection of a scan in every camera of `views` [(image, camera, T_world_cam)]
        as one batch. Returns [(sparse, depth, sigma)] in the order of `views`, depth and sigma as the map
        takes them (fuse each with fuse_completion): completing and fusing are timed apart."""
        if self.completer is None:
            raise ValueError("completing camera images needs a depth completer (a network or a baseline)")
        points, _ = self.config.kept_returns(xyz, rings)
        sparses = [project_to_depth(points, invert(check_rigid(T_world_cam, "T_world_cam")) @ check_rigid(T_world_lidar, "T_world_lidar"),
                                    camera, max_range=self.map.config.max_range)
                   for _, camera, T_world_cam in views]
        completions = self.completer.complete_batch([image for image, _, _ in views], sparses)
        return [(sparse, *completion_for_map(depth, sigma, sparse, self.config.fuse_untrusted, self.map.config))
                for sparse, (depth, sigma) in zip(sparses, completions)]
