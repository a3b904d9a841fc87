"""Keep freed memory for reuse instead of returning it to the kernel (glibc's malloc only).

glibc serves a block above its mmap threshold (32 MiB at most) by a fresh ``mmap`` and gives it
back with ``munmap`` when it is freed. A loop that allocates the same large tensors again and
again then pays a page fault and a zeroed page for every 4 KiB on every pass: TT's beam search
over 100 toy episodes (25,600 beam rows) spent about a quarter of its time in the kernel that
way (``benchmarks/malloc-keep-quiet.json``). With mmap off and a high trim threshold, freed
blocks stay in the heap and the next allocation of that size reuses them. Tensor contents and
their 64-byte alignment do not depend on where the block comes from, so results are unchanged.

:func:`keep_freed_memory` sets it for this process (``mallopt``) and, through glibc's
``MALLOC_*_`` variables, for every process started from it (spawned workers, agent workers).
The command line calls it; importing the library changes nothing. ``SPLT_BENCH_MALLOC=default``
leaves glibc's defaults alone, and so does any ``MALLOC_MMAP_MAX_`` or ``MALLOC_TRIM_THRESHOLD_``
already set (the user's own choice).
"""

from __future__ import annotations

import ctypes
import os
import sys

M_TRIM_THRESHOLD, M_MMAP_MAX = -1, -4
TRIM_THRESHOLD = 2**31 - 1          # mallopt takes an int: give memory back beyond 2 GiB free
ENV = {"MALLOC_MMAP_MAX_": "0", "MALLOC_TRIM_THRESHOLD_": str(TRIM_THRESHOLD)}


def keep_freed_memory() -> bool:
    """Apply the settings; returns whether they apply (glibc on Linux, not opted out)."""
    if (os.environ.get("SPLT_BENCH_MALLOC") == "default" or not sys.platform.startswith("linux")
            or any(name in os.environ for name in ENV)):
        return False
    try:
        mallopt = ctypes.CDLL(None).mallopt          # absent from musl and other libcs
    except (OSError, AttributeError):
        return False
    mallopt.argtypes, mallopt.restype = [ctypes.c_int, ctypes.c_int], ctypes.c_int
    os.environ.update(ENV)
    return bool(mallopt(M_MMAP_MAX, 0)) and bool(mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD))
