"""The command line's malloc settings: a large block freed is reused, not faulted in again."""

import os
import subprocess
import sys

import pytest

from splt_bench.core import memory

# Transparent huge pages off for the probe (prctl PR_SET_THP_DISABLE = 41): numpy asks for huge
# pages on large arrays, so where the kernel has them free a 64 MiB block faults in as 32 huge
# pages, and the count would say more about the machine than about malloc.
PROBE = """
import ctypes, resource, sys
import numpy as np
from splt_bench.core.memory import keep_freed_memory
no_thp = sys.platform.startswith("linux") and ctypes.CDLL(None).prctl(41, 1, 0, 0, 0) == 0
applied = keep_freed_memory() if sys.argv[1] == "keep" else False
np.ones(2**26 // 8).sum()                     # 64 MiB, above glibc's largest mmap threshold
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
np.ones(2**26 // 8).sum()                     # the same size again
print(applied, no_thp, resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
"""


def _faults(mode: str, **env: str) -> tuple[str, bool, int]:
    clean = {k: v for k, v in os.environ.items() if k not in memory.ENV}
    out = subprocess.run([sys.executable, "-c", PROBE, mode], capture_output=True, text=True,
                         check=True, env={**clean, **env}).stdout.split()
    return out[0], out[1] == "True", int(out[2])


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's malloc only")
def test_a_freed_large_block_is_reused_instead_of_faulted_in_again():
    applied, no_thp, kept = _faults("keep")
    _, _, default = _faults("default")
    if not no_thp:
        pytest.skip("the kernel refused to turn transparent huge pages off for the probe")
    assert applied == "True"
    assert default > 10_000    # 16,384 pages of 4 KiB faulted in again
    assert kept < default // 10


def test_opting_out_or_the_users_own_settings_leave_glibc_alone():
    assert _faults("keep", SPLT_BENCH_MALLOC="default")[0] == "False"
    assert _faults("keep", MALLOC_MMAP_MAX_="65536")[0] == "False"
