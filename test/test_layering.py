"""The package's layering, read from its imports: no import runs back up a layer; a map is depth and
sigma arrays in, occupancy out; the core never imports rclpy; cli.py sits on top of everything and
nothing imports it."""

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


# Bottom to top: the shared helpers, then each area, then what drives the node graph from outside.
LAYERS = ("results", "plotting", "machine", "sensors", "msgs", "recordings", "mapping", "completion", "bagio",
          "pipeline", "sim", "planning", "evaluation", "nodes", "graph", "cli")


def area(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "depth_completion_ros" else None


def test_no_import_runs_back_up_a_layer():
    rank = {name: i for i, name in enumerate(LAYERS)}
    upward = []
    for path in files():
        own = path.relative_to(PACKAGE).with_suffix("").parts[0]
        if own == "__init__":
            continue
        assert own in rank, f"{own} is in no layer of LAYERS"
        upward += [f"{path.relative_to(PACKAGE)} -> {m}" for m in imported_modules(path)
                   if area(m) in rank and rank[area(m)] > rank[own]]
    assert upward == []


@pytest.mark.parametrize("forbidden", ["sim", "completion", "evaluation", "planning", "nodes", "cli"])
def test_the_map_knows_no_simulator_network_or_command(forbidden):
    offenders = [f.name for f in files("mapping") if any(
        m == f"depth_completion_ros.{forbidden}" or m.startswith(f"depth_completion_ros.{forbidden}.")
        for m in imported_modules(f))]
    assert offenders == [], f"mapping/ imports depth_completion_ros.{forbidden}: {offenders}"


def test_only_the_ros_side_imports_rclpy_and_nothing_imports_the_cli():
    for path in files():
        modules = imported_modules(path)
        if path.relative_to(PACKAGE).parts[0] not in ("nodes", "graph"):
            assert not any(m == "rclpy" or m.startswith("rclpy.") for m in modules), f"{path.name} imports rclpy"
        if path.name != "__main__.py":
            assert not any(m in ("depth_completion_ros.cli", "depth_completion_ros.cli.write_json") for m in modules), \
                f"{path.relative_to(PACKAGE)} imports cli.py"
