"""The `dcr` command line: each area of the package registers its own subcommands."""

from __future__ import annotations

import argparse
import importlib
import os
import sys

# torch's OpenMP threads spin-wait by default; on a shared 2-core machine (or beside a ROS node's
# other threads) that stalls every forward pass. Must be set before torch is imported.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

# Modules that define `register(subparsers)`; heavy imports (torch, numba) stay inside handlers.
COMMAND_MODULES = (
    "depth_completion_ros.sim.commands",
    "depth_completion_ros.completion.commands",
    "depth_completion_ros.mapping.commands",
    "depth_completion_ros.evaluation.commands",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dcr",
        description="depth_completion_ros: simulate NCD-style data, train and evaluate depth completion, build and score maps.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except (ValueError, FileNotFoundError) as exc:
        print(f"dcr {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
