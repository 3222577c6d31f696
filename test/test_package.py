"""The ROS 2 package itself: package.xml, the installed ament index marker and data files, the
console scripts, and a working rclpy from the pinned wheels."""

import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXEC_DEPENDS = {"rclpy", "std_msgs", "geometry_msgs", "sensor_msgs", "nav_msgs", "visualization_msgs",
                "diagnostic_msgs", "std_srvs", "rosgraph_msgs"}


def test_package_xml_is_format_3_ament_python_with_the_exec_depends():
    root = ET.parse(ROOT / "package.xml").getroot()
    assert root.get("format") == "3"
    assert root.findtext("name") == "depth_completion_ros"
    assert root.find("export/build_type").text == "ament_python"
    assert EXEC_DEPENDS <= {e.text for e in root.findall("exec_depend")}


def test_wheel_installs_ament_marker_package_xml_config_models_and_scripts(tmp_path):
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w",
                    str(tmp_path), str(ROOT)], check=True, cwd=tmp_path)
    wheel = next(tmp_path.glob("depth_completion_ros-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    data = "depth_completion_ros-0.1.0.data/data/"
    assert data + "share/ament_index/resource_index/packages/depth_completion_ros" in names
    assert data + "share/depth_completion_ros/package.xml" in names
    assert data + "share/depth_completion_ros/config/sim_campus.yaml" in names
    assert {"depth_completion_ros/models/fastdepth_unc.pt", "depth_completion_ros/models/fastdepth_kitti.pt",
            "depth_completion_ros/models/MODEL_CARD.md"} <= names
    entry_points = zipfile.ZipFile(wheel).read("depth_completion_ros-0.1.0.dist-info/entry_points.txt").decode()
    assert "dcr = depth_completion_ros.cli:main" in entry_points


def test_bundled_models_fit_the_size_budget():
    for path in (ROOT / "depth_completion_ros" / "models").glob("*.pt"):
        assert path.stat().st_size <= 20 * 2**20, path


def test_rclpy_initialises_with_the_pinned_rmw():
    code = "import rclpy; c = rclpy.context.Context(); rclpy.init(context=c); print(c.ok()); rclpy.shutdown(context=c)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "True"

