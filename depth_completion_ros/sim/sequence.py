"""A simulated sequence: world, rig, lighting and trajectory for a seed, rendered on demand.

Shared by the bag writer (`dcr simulate`) and the training-set export (`dcr dataset`) so both see
exactly the same sensors.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..sensors.se3 import PoseTrajectory
from .render import Lighting, Raycaster, render_camera, render_lidar
from .rigs import Rig
from .trajectory import make_trajectory
from .world import World, make_world

START_NS = 1_583_836_591_000_000_000  # 2020-03-10, the Newer College recording season
LIDAR_HZ = 10.0
CAMERA_HZ = 15.0
CAMERA_OFFSET_NS = 4_000_000  # cameras are not triggered by the lidar: a few ms apart


@dataclass
class Sequence:
    rig: Rig
    seed: int
    duration: float
    style: str | None = None
    world: World = field(init=False)
    raycaster: Raycaster = field(init=False)
    lighting: Lighting = field(init=False)
    trajectory: PoseTrajectory = field(init=False)

    def __post_init__(self):
        self.style = self.style or self.rig.world_style
        self.world = make_world(self.seed, self.style)
        self.raycaster = Raycaster(self.world.mesh)
        self.lighting = Lighting.from_seed(self.seed)
        self.trajectory = make_trajectory(self.world, self.rig.platform, self.seed, self.duration + 0.5, START_NS)

    def stamps(self, rate_hz: float, offset_ns: int = 0) -> np.ndarray:
        n = int(np.floor(self.duration * rate_hz + 1e-9))
        return START_NS + offset_ns + np.rint(np.arange(n) * 1e9 / rate_hz).astype(np.int64)

    def _rng(self, stamp_ns: int, stream: int) -> np.random.Generator:
        """Noise depends only on (seed, stamp, stream), so any frame renders identically on its own."""
        return np.random.default_rng([self.seed, int(stamp_ns - START_NS), stream])

    def lidar_scan(self, stamp_ns: int) -> dict:
        return render_lidar(self.world, self.raycaster, self.rig.lidar, self.trajectory.at(stamp_ns), self._rng(stamp_ns, 0))

    def camera_frame(self, mount, stamp_ns: int) -> tuple[np.ndarray, np.ndarray]:
        """Grey image and exact dense depth of one camera; exposure drifts smoothly with time."""
        index = self.rig.cameras.index(mount)
        t = (stamp_ns - START_NS) * 1e-9
        phase = self.seed * 0.77 + 2.1 * index
        gain = 1.15 + 0.15 * np.sin(0.4 * t + phase) + 0.05 * np.sin(1.3 * t + 2 * phase)
        T_world_cam = self.trajectory.at(stamp_ns) @ mount.T_lidar_cam
        return render_camera(self.world, self.raycaster, self.lighting, mount.camera, T_world_cam,
                             self._rng(stamp_ns, 1 + index), gain=gain)
