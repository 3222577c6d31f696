"""The `dcr` command line: each area of the package registers its own subcommands."""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from .machine import reuse_large_buffers

# Modules that define `register(subparsers)`; heavy imports (torch, numba) stay inside handlers.
COMMAND_MODULES = (
    "depth_completion_ros.sim.commands",
    "depth_completion_ros.bagio.commands",
    "depth_completion_ros.completion.commands",
    "depth_completion_ros.evaluation.bench_map",
    "depth_completion_ros.evaluation.beam_gap",
    "depth_completion_ros.evaluation.commands",
    "depth_completion_ros.evaluation.experiments",
    "depth_completion_ros.planning.commands",
    "depth_completion_ros.graph.launch",
    "depth_completion_ros.graph.benchmark",
    "depth_completion_ros.graph.demo",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dcr",
        description="depth_completion_ros: simulate NCD-style data, train and evaluate depth completion, build and score maps, plan paths.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    # A command may ask for an OpenMP wait policy (torch is imported only inside handlers, so this
    # comes first). Training sleeps its threads between kernels ("PASSIVE": 1.3 s instead of 1.6 s a
    # step on 2 cores, where they would spin against the data loading); inference keeps OpenMP's
    # default spinning, which FastDepth* needs for its many small kernels (127 ms instead of 190 ms).
    if getattr(args, "omp_wait_policy", None):
        os.environ.setdefault("OMP_WAIT_POLICY", args.omp_wait_policy)
    reuse_large_buffers()  # as the nodes do: dcr map's frames allocate alike (its loop 2-4 % faster)
    try:
        return int(args.func(args) or 0)
    except (ValueError, FileNotFoundError) as exc:
        print(f"dcr {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
