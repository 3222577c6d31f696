"""What this process may use of the machine, how it allocates, and work spread over it in order."""

from __future__ import annotations

import ctypes
import os
from collections import deque
from concurrent.futures import ThreadPoolExecutor


def usable_cpus() -> int:
    """CPUs this process may run on (its affinity, e.g. a container's cpuset), at least 1."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


# glibc's mallopt parameters (malloc.h) and the values the nodes run with: see reuse_large_buffers.
M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3
MMAP_THRESHOLD_BYTES = 32 << 20  # glibc's largest: a 6 MB scan, its arrays and 1.6 MB images all come from the heap
TRIM_THRESHOLD_BYTES = 64 << 20  # free memory at the heap's top kept for the next message (256 MB held no less)


def reuse_large_buffers() -> bool:
    """Make glibc reuse freed message-sized buffers instead of mapping fresh pages for each one.

    By default every allocation above 128 KB (a 6 MB scan as it is taken, the arrays made from it,
    each 1.6 MB image) is mapped from the kernel and unmapped when freed, so each message faults its
    pages in again: a quarter of the mapper's CPU time went to page faults in the realtime graph.
    With a fixed threshold they are reused from the heap, which then stays at its working size (flat,
    not growing). Every process of the package calls it first (the nodes, `dcr`). Returns False where
    the C library is not glibc or GLIBC_TUNABLES already sets malloc's behaviour (the user's choice
    is kept)."""
    if "glibc.malloc." in os.environ.get("GLIBC_TUNABLES", ""):
        return False
    try:
        mallopt = ctypes.CDLL("libc.so.6").mallopt
    except (OSError, AttributeError):
        return False
    return bool(mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES)) and bool(mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES))


def release_free_memory() -> bool:
    """Hand the heap's free pages back to the kernel (glibc's malloc_trim, every arena), for a
    thread that has just dropped a large working set it builds again only later: the planner after
    each checker rebuild. reuse_large_buffers keeps freed buffers for the next message, which is right
    for a stream of messages; a rebuild's temporaries (about 280 MB on the 55 s completed map) stayed
    resident between rebuilds instead, 550-660 MB against 365 MB after trimming, for 3-5 ms a trim.
    Returns False where the C library is not glibc."""
    try:
        trim = ctypes.CDLL("libc.so.6").malloc_trim
    except (OSError, AttributeError):
        return False
    trim(0)
    return True


def in_order(pool: ThreadPoolExecutor, fn, items, ahead: int):
    """fn(*item) for every item, computed up to `ahead` items in advance on the pool, yielded in order."""
    pending = deque()
    for item in items:
        pending.append(pool.submit(fn, *item))
        if len(pending) > ahead:
            yield pending.popleft().result()
    while pending:
        yield pending.popleft().result()
