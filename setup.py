from glob import glob

from setuptools import find_packages, setup

package_name = "depth_completion_ros"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*.yaml")),
    ],
    package_data={package_name: ["models/*.pt", "models/*.int8.xml", "models/*.int8.bin", "models/*.md", "nodes/fastdds.xml"]},
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="depth_completion_ros developers",
    maintainer_email="dev@depth-completion-ros.org",
    description="Probabilistic depth completion and multi-resolution occupancy mapping for sparse lidar.",
    license="BSD-3-Clause",
    tests_require=["pytest"],
    entry_points={
        "console_scripts": [
            "dcr = depth_completion_ros.cli:main",
            *(f"{node} = depth_completion_ros.nodes.{node}:main" for node in (
                "bag_player", "lidar_camera_sync", "depth_completion", "occupancy_mapper", "rrt_star_planner")),
        ],
    },
)
