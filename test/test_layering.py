"""The package's layering, read from its imports: a map is depth and sigma arrays in, occupancy out;
the core never imports rclpy; cli.py sits on top of everything and nothing imports it."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "depth_completion_ros"


def imported_modules(path: Path) -> set[str]:
    """Absolute names of the package modules and top-level packages a file imports."""
    package = ".".join(path.relative_to(PACKAGE.parent).with_suffix("").parts[:-1])
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".")[: len(package.split(".")) - node.level + 1] if node.level else []
            module = ".".join([*base, node.module] if node.module else base)
            names.add(module)
            names.update(f"{module}.{alias.name}" for alias in node.names)
    return names


def files(area: str = ""):
    return sorted((PACKAGE / area).rglob("*.py"))


@pytest.mark.parametrize("forbidden", ["sim", "completion", "evaluation", "planning", "nodes", "cli"])
def test_the_map_knows_no_simulator_network_or_command(forbidden):
    offenders = [f.name for f in files("mapping") if any(
        m == f"depth_completion_ros.{forbidden}" or m.startswith(f"depth_completion_ros.{forbidden}.")
        for m in imported_modules(f))]
    assert offenders == [], f"mapping/ imports depth_completion_ros.{forbidden}: {offenders}"


def test_only_the_nodes_import_rclpy_and_nothing_imports_the_cli():
    for path in files():
        modules = imported_modules(path)
        if "nodes" not in path.relative_to(PACKAGE).parts:
            assert not any(m == "rclpy" or m.startswith("rclpy.") for m in modules), f"{path.name} imports rclpy"
        if path.name != "__main__.py":
            assert not any(m in ("depth_completion_ros.cli", "depth_completion_ros.cli.write_json") for m in modules), \
                f"{path.relative_to(PACKAGE)} imports cli.py"
