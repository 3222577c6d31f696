"""Shared fixtures: the real KITTI sample beside the checkout and short simulated bags.

Simulated bags are session-scoped: rendering costs seconds, so every test module that needs a
bag reuses the same ones instead of rendering its own.
"""

import os
from dataclasses import dataclass
from pathlib import Path

import pytest

# Before torch is imported: tests run processes side by side on few cores, where spinning OpenMP
# threads would stall each other (see depth_completion_ros/cli.py for the commands' policies).
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

KITTI_SAMPLE = Path(__file__).resolve().parents[2] / "shared" / "kitti_raw_sample"

SIM_SEED = 3
SIM_SURVEY_RADIUS = 4.0  # metres: enough surface for the survey checks, a fraction of the default cost
# format -> (rig, seconds): maths3cam (three cameras) in one format, the single-camera NCD rig in the others.
SIM_BAGS = {"mcap": ("maths3cam", 0.5), "sqlite3": ("ncd", 0.5), "ros1": ("ncd", 0.5)}


@dataclass(frozen=True)
class SimulatedBag:
    root: Path  # the --out directory: the bag (or the directory holding the .bag) and ground_truth/
    bag: Path  # what simulate() returned: ROS 2 bag directory or ROS 1 .bag file
    fmt: str
    rig: str
    seed: int
    duration: float
    survey_radius: float

    @property
    def ground_truth(self) -> Path:
        return self.root / "ground_truth"


@pytest.fixture(scope="session", autouse=True)
def runtime_cache(tmp_path_factory):
    """Exported and compiled networks and measured runtime choices of this test session, not the user's."""
    os.environ["DCR_CACHE_DIR"] = str(tmp_path_factory.mktemp("dcr_cache"))


@pytest.fixture(scope="session")
def ros():
    """An rclpy context on a random ROS domain, seen only on this machine (the real DDS)."""
    rclpy = pytest.importorskip("rclpy")
    import random

    os.environ["ROS_DOMAIN_ID"] = str(random.randint(1, 101))
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    from rclpy.context import Context

    from depth_completion_ros.nodes.common import use_graph_transport

    use_graph_transport()

    context = Context()
    rclpy.init(context=context)
    yield context
    rclpy.shutdown(context=context)


@pytest.fixture(scope="session")
def spin_until():
    """spin_until(executor, condition, timeout_s): spin until condition() holds, failing on timeout."""
    import time

    def spin(executor, condition, timeout_s=30.0):
        deadline = time.monotonic() + timeout_s
        while not condition():
            assert time.monotonic() < deadline, "timed out waiting for the nodes"
            executor.spin_once(timeout_sec=0.02)

    return spin


@pytest.fixture(scope="module")
def torch_one_thread():
    """One torch thread per test process: the CPUs are shared, and OpenMP spin-waits stall otherwise."""
    import torch

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


@pytest.fixture(scope="session")
def kitti_sample_dir() -> Path:
    if not (KITTI_SAMPLE / "calib.yaml").is_file():
        pytest.skip(f"real KITTI sample not found at {KITTI_SAMPLE} (../shared/kitti_raw_sample beside the checkout)")
    return KITTI_SAMPLE


@pytest.fixture(scope="session")
def simulated_bags(tmp_path_factory) -> dict[str, SimulatedBag]:
    """One short simulated bag per format (mcap, sqlite3, ros1), keyed by format."""
    from depth_completion_ros.sim.rigs import get_rig
    from depth_completion_ros.sim.simulate import simulate

    base = tmp_path_factory.mktemp("simulated_bags")
    bags = {}
    for fmt, (rig, duration) in SIM_BAGS.items():
        root = base / f"{rig}_{fmt}"
        bag = simulate(root, get_rig(rig), SIM_SEED, duration, fmt, survey_radius=SIM_SURVEY_RADIUS)
        bags[fmt] = SimulatedBag(root, bag, fmt, rig, SIM_SEED, duration, SIM_SURVEY_RADIUS)
    return bags
