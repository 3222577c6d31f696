"""`dcr simulate`: write an NCD-style bag plus the exact ground truth real datasets cannot give."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import trimesh
from numba import njit
from numpy.lib.format import open_memmap
from scipy.spatial import cKDTree
from tqdm import tqdm

from ..recordings.poses import write_poses_csv
from ..bagio.writer import BagWriter
from ..machine import in_order, usable_cpus
from ..msgs import OUSTER_POINT_DTYPE, array_to_cloud, array_to_image, camera_to_camera_info, matrix_to_odometry
from ..sensors.calibration import CalibratedCamera, Calibration, write_calibration
from .planning_queries import campus_queries, write_queries
from .rigs import Rig
from .sequence import CAMERA_HZ, CAMERA_OFFSET_NS, LIDAR_HZ, START_NS, Sequence
from .trajectory import make_trajectory

ODOM_HZ = 50.0
SURVEY_DENSITY = 2500.0  # points per m^2: 2 cm mean spacing, like the Leica survey of NCD
FAR_STATION_STRIDE = 2  # samples its nearest stations miss are traced from every second station
SURVEY_RADIUS = 50.0  # survey what the map can see: surfaces within max range of the trajectory
ODOM_TOPIC = "/ground_truth/odom"
QUERY_HORIZON_S = 600.0  # planning queries come from this much of the route, whatever the bag's length


def ouster_points(scan: dict) -> np.ndarray:
    """The organised Ouster OS1 point array (NCD-era layout, ring uint8) of a rendered scan."""
    points = np.zeros(scan["range"].shape, dtype=OUSTER_POINT_DTYPE)
    points["x"], points["y"], points["z"] = scan["xyz"][..., 0], scan["xyz"][..., 1], scan["xyz"][..., 2]
    points["intensity"] = scan["intensity"]
    points["t"] = scan["t"]
    points["reflectivity"] = scan["reflectivity"]
    points["ring"] = scan["ring"]
    points["ambient"] = (scan["reflectivity"] // 4).astype(np.uint16)
    points["range"] = np.rint(scan["range"] * 1000).astype(np.uint32)
    return points


def simulate(out: Path, rig: Rig, seed: int, duration: float, fmt: str, style: str | None = None,
             survey_radius: float = SURVEY_RADIUS, camera_rate: float = CAMERA_HZ) -> Path:
    """Render the sequence into a bag at `out` and ground truth into `out/ground_truth`. Returns the bag path.

    `camera_rate` below the RealSense's 15 Hz renders fewer images (the pipeline takes one per camera
    per 5 Hz scan), which is most of the simulator's time.
    """
    out = Path(out)
    if out.exists():
        raise ValueError(f"{out} already exists; remove it or choose another --out")
    if not 0 < camera_rate <= CAMERA_HZ:
        raise ValueError(f"camera rate must lie in (0, {CAMERA_HZ}] Hz, got {camera_rate}")
    seq = Sequence(rig, seed, duration, style)
    lidar_stamps = seq.stamps(LIDAR_HZ)
    camera_stamps = seq.stamps(camera_rate, CAMERA_OFFSET_NS)
    odom_stamps = seq.stamps(ODOM_HZ)
    bag_dir = out if fmt != "ros1" else out / f"{out.name}.bag"
    gt = out / "ground_truth"
    events = sorted([(t, "lidar", None) for t in lidar_stamps] + [(t, "odom", None) for t in odom_stamps]
                    + [(t, "camera", m) for t in camera_stamps for m in rig.cameras], key=lambda e: e[:2])
    camera_index = {int(t): i for i, t in enumerate(camera_stamps)}
    if fmt == "ros1":
        out.mkdir(parents=True)
    workers = usable_cpus()
    with BagWriter(bag_dir, fmt) as bag, ThreadPoolExecutor(workers + 1, thread_name_prefix="simulate") as pool:
        (gt / "depth").mkdir(parents=True)
        # The ground truth needs only the world and the path, so it is made while the messages render.
        ground_truth = pool.submit(write_ground_truth, gt, seq, lidar_stamps, survey_radius)
        depth_files = {
            m.name: open_memmap(gt / "depth" / f"{m.name}.npy", "w+", np.float32, (len(camera_stamps), *m.camera.shape))
            for m in rig.cameras
        }
        types = bag.types

        def render(stamp, kind, mount):
            """The messages of one event (and a camera's exact depth); frames render independently."""
            if kind == "lidar":
                cloud = array_to_cloud(ouster_points(seq.lidar_scan(stamp)), rig.lidar.frame_id, stamp, types)
                return [(rig.lidar_topic, "sensor_msgs/msg/PointCloud2", cloud)], None
            if kind == "odom":
                odom = matrix_to_odometry(seq.trajectory.at(stamp), "map", rig.lidar.frame_id, stamp, types)
                return [(ODOM_TOPIC, "nav_msgs/msg/Odometry", odom)], None
            image, depth = seq.camera_frame(mount, stamp)
            return [(mount.image_topic, "sensor_msgs/msg/Image",
                     array_to_image(image, "mono8", mount.camera.frame_id, stamp, types)),
                    (mount.info_topic, "sensor_msgs/msg/CameraInfo", camera_to_camera_info(mount.camera, stamp, types))], depth

        rendered = in_order(pool, render, events, ahead=2 * workers)
        for (stamp, kind, mount), (messages, depth) in tqdm(zip(events, rendered), total=len(events),
                                                             desc=f"simulate {rig.name} seed {seed}", unit="msg"):
            for topic, msgtype, msg in messages:
                bag.write(topic, msgtype, msg, stamp)
            if depth is not None:
                depth_files[mount.name][camera_index[int(stamp)]] = depth
        for memmap in depth_files.values():
            memmap.flush()
        ground_truth.result()
    np.save(gt / "depth" / "stamps_ns.npy", camera_stamps)
    return bag_dir


@njit(cache=True, nogil=True)
def _rays_to_trace(pts, normals, stations, station_of, seen, radius):
    """For each point not yet seen: the ray from its station, if within `radius` and the face turns
    towards the station (indices, origins, unit directions, distances), in one pass."""
    todo = np.empty(len(pts), np.int64)
    origin = np.empty((len(pts), 3), np.float32)
    direction = np.empty((len(pts), 3), np.float32)
    dist = np.empty(len(pts), np.float64)
    m = 0
    for i in range(len(pts)):
        if seen[i]:
            continue
        s = stations[station_of[i]]
        rx, ry, rz = pts[i, 0] - s[0], pts[i, 1] - s[1], pts[i, 2] - s[2]
        d = np.sqrt(rx * rx + ry * ry + rz * rz)
        if not 0 < d <= radius or rx * normals[i, 0] + ry * normals[i, 1] + rz * normals[i, 2] >= 0:
            continue
        todo[m], dist[m] = i, d
        origin[m, 0], origin[m, 1], origin[m, 2] = s[0], s[1], s[2]
        direction[m, 0], direction[m, 1], direction[m, 2] = rx / d, ry / d, rz / d
        m += 1
    return todo[:m], origin[:m], direction[:m], dist[:m]


def _visible(seq: Sequence, stations: np.ndarray, pts: np.ndarray, normals: np.ndarray, radius: float,
             nearest: int, chunk: int = 20_000_000) -> np.ndarray:
    """Whether a ray from one of the `nearest` stations (tried nearest first) of each point reaches
    it, from no further than `radius`; faces turned away from a station are not traced from it."""
    nearest = min(nearest, len(stations))
    seen = np.zeros(len(pts), dtype=bool)
    tree = cKDTree(stations)
    step = max(1, chunk // nearest)
    for start in range(0, len(pts), step):
        part = slice(start, start + step)
        _, order = tree.query(pts[part], k=nearest, workers=-1)
        order = order.reshape(-1, nearest)
        p, n, part_seen = pts[part], normals[part], seen[part]
        for rank in range(nearest):
            todo, origin, direction, dist = _rays_to_trace(p, n, stations, np.ascontiguousarray(order[:, rank]),
                                                           part_seen, radius)
            if len(todo):
                part_seen[todo] = seq.raycaster.distances(origin, direction) >= dist - 0.01
        seen[part] = part_seen
    return seen


def survey_stations(positions: np.ndarray, spacing: float = 1.0) -> np.ndarray:
    """Positions along the path (N x 3) every `spacing` metres travelled, the first one included."""
    along = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(positions, axis=0), axis=1))])
    return positions[np.unique(np.searchsorted(along, np.arange(0.0, along[-1] + 1e-9, spacing)))]


def survey_cloud(seq: Sequence, stamps_ns: np.ndarray, radius: float = SURVEY_RADIUS, chunk: int = 4_000_000) -> np.ndarray:
    """Dense points (>= 2500 per m^2) on every surface seen from the trajectory within `radius`.

    Like a terrestrial laser survey: surfaces are sampled uniformly, then a sample is kept if a ray
    from a survey station on the path reaches it: first its three nearest stations (every metre),
    then, for the rest, every station two metres apart, so facades seen only from afar are there.
    Faces turned away from a station are not traced from it.
    """
    mesh = seq.world.mesh
    stations = survey_stations(seq.trajectory.at(stamps_ns)[:, :3, 3])
    tree = cKDTree(stations)
    tri = mesh.triangles
    near = np.min([tree.query(tri[:, k], workers=-1)[0] for k in range(3)], axis=0) <= radius
    # A (planar) face turned away from every station is seen by none: not worth sampling.
    facing = np.zeros(len(tri), dtype=bool)
    for station in stations:
        facing |= np.einsum("ij,ij->i", mesh.face_normals, station - tri[:, 0]) > 0
    faces = np.flatnonzero(near & facing)
    rng = np.random.default_rng(seq.seed + 303)
    face_of = np.repeat(faces, rng.poisson(mesh.area_faces[faces] * SURVEY_DENSITY))
    kept = []
    for start in range(0, len(face_of), chunk):
        f = face_of[start:start + chunk]
        r1, r2 = rng.random(len(f)), rng.random(len(f))
        flip = r1 + r2 > 1
        r1[flip], r2[flip] = 1 - r1[flip], 1 - r2[flip]
        a, b, c = tri[f, 0], tri[f, 1], tri[f, 2]
        pts = a + r1[:, None] * (b - a) + r2[:, None] * (c - a)
        normals = mesh.face_normals[f]
        seen = _visible(seq, stations, pts, normals, radius, nearest=3)
        rest = np.flatnonzero(~seen)
        far_stations = stations[::FAR_STATION_STRIDE]
        seen[rest] = _visible(seq, far_stations, pts[rest], normals[rest], radius, nearest=len(far_stations))
        kept.append(pts[seen].astype(np.float32))
    return np.concatenate(kept) if kept else np.zeros((0, 3), np.float32)


def write_ground_truth(gt: Path, seq: Sequence, lidar_stamps: np.ndarray, survey_radius: float):
    rig = seq.rig
    write_poses_csv(gt / "registered_poses.csv", lidar_stamps, seq.trajectory.at(lidar_stamps))
    seq.world.mesh.export(gt / "world.ply")
    trimesh.PointCloud(survey_cloud(seq, lidar_stamps, survey_radius)).export(gt / "survey_cloud.ply")
    cameras = [CalibratedCamera(m.name, m.image_topic, m.info_topic, m.camera, m.T_lidar_cam) for m in rig.cameras]
    write_calibration(gt / "calibration.yaml", Calibration(rig.name, rig.lidar, rig.lidar_topic, ODOM_TOPIC, cameras),
                      seed=seq.seed, world_style=seq.style,
                      dense_depth={"sky_m": 256.0, "files": {m.name: f"depth/{m.name}.npy" for m in rig.cameras},
                                   "stamps": "depth/stamps_ns.npy"})
    if seq.world.style == "campus":  # campus and park: the same layout, the same queries
        route = make_trajectory(seq.world, rig.platform, seq.seed, QUERY_HORIZON_S, START_NS)
        write_queries(gt, campus_queries(seq.world.route, route))
