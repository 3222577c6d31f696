"""The machine module: what a process may use of the machine, and how it allocates."""

import os
import subprocess
import sys

import pytest

# A node's message pattern: a 6 MB scan, its points, two images, freed in another order than made.
MESSAGE_ROUNDS = """
import resource, sys, threading, numpy as np
from depth_completion_ros.machine import reuse_large_buffers
applied = reuse_large_buffers() if sys.argv[1] == "reuse" else None
faults = lambda: resource.getrusage(resource.RUSAGE_SELF).ru_minflt
def rounds(out):
    for n in (1, 49):
        before = faults()
        for _ in range(n):
            cloud, xyz = np.ones(6_000_000 // 8), np.ones(65536 * 3)
            images = [np.ones(848 * 480) for _ in range(2)]
            del cloud
            small = np.ones(300_000 // 8)
            del xyz, images, small
        out.append(faults() - before)
out = []
worker = threading.Thread(target=rounds, args=(out,))  # the mapper fuses on a thread of its own
worker.start(); worker.join()
print(applied, *out)
"""


def test_reused_buffers_fault_a_message_s_pages_in_once_not_for_every_message():
    """With reuse_large_buffers, 49 more rounds of message-sized buffers fault fewer pages than the
    first round did; with glibc's default they fault them in again every round (the page faults
    that cost the mapper a quarter of its CPU in the realtime graph)."""
    env = {k: v for k, v in os.environ.items() if k != "GLIBC_TUNABLES"}  # glibc's own defaults

    def first_and_rest(mode):
        out = subprocess.run([sys.executable, "-c", MESSAGE_ROUNDS, mode], capture_output=True, text=True,
                             check=True, timeout=120, env=env).stdout.split()
        return out[0], int(out[1]), int(out[2])

    applied, first, rest = first_and_rest("reuse")
    if applied != "True":
        pytest.skip("the C library is not glibc: mallopt is not there")
    assert first > 1000 and rest < first, (first, rest)
    _, first_default, rest_default = first_and_rest("default")
    assert rest_default > 10 * first_default, (first_default, rest_default)


def test_a_users_malloc_tunables_are_kept():
    """GLIBC_TUNABLES that set malloc's behaviour win over reuse_large_buffers."""
    out = subprocess.run([sys.executable, "-c", MESSAGE_ROUNDS, "reuse"], capture_output=True, text=True, check=True,
                         timeout=120, env={**os.environ, "GLIBC_TUNABLES": "glibc.malloc.mmap_threshold=131072"})
    assert out.stdout.split()[0] == "False"


# A rebuild's pattern: large buffers with small ones kept between them, then the large ones dropped.
REBUILD_AND_RELEASE = """
import numpy as np
from depth_completion_ros.machine import release_free_memory, reuse_large_buffers
resident = lambda: int(open("/proc/self/statm").read().split()[1]) * 4096 >> 20
reuse_large_buffers()
start = resident()
blocks, pins = [], []
for _ in range(300):
    blocks.append(np.ones(1 << 17))  # 1 MB: below the mmap threshold, from the heap
    pins.append(np.ones(512))  # kept: the freed blocks are holes, not the heap's top
del blocks
dropped = resident()
print(start, dropped, release_free_memory(), resident())
"""


def test_released_memory_of_a_dropped_working_set_leaves_the_process():
    """With buffers reused from the heap, 300 MB dropped between small live buffers stay resident;
    release_free_memory (after each planner rebuild) hands them back."""
    start, dropped, applied, released = subprocess.run(
        [sys.executable, "-c", REBUILD_AND_RELEASE], capture_output=True, text=True, check=True, timeout=120,
        env={k: v for k, v in os.environ.items() if k != "GLIBC_TUNABLES"}).stdout.split()
    if applied != "True":
        pytest.skip("the C library is not glibc: malloc_trim is not there")
    assert int(dropped) - int(start) > 250, (start, dropped)
    assert int(released) - int(start) < 50, (start, released)
