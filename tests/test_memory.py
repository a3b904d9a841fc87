"""The command line's malloc settings: a large block freed is reused, not faulted in again."""

import os
import subprocess
import sys

import pytest

from splt_bench.core import memory

PROBE = """
import resource, sys
import numpy as np
from splt_bench.core.memory import keep_freed_memory
applied = keep_freed_memory() if sys.argv[1] == "keep" else False
np.ones(2**26 // 8).sum()                     # 64 MiB, above glibc's largest mmap threshold
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
np.ones(2**26 // 8).sum()                     # the same size again
print(applied, resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
"""


def _faults(mode: str, **env: str) -> tuple[str, int]:
    clean = {k: v for k, v in os.environ.items() if k not in memory.ENV}
    out = subprocess.run([sys.executable, "-c", PROBE, mode], capture_output=True, text=True,
                         check=True, env={**clean, **env}).stdout.split()
    return out[0], int(out[1])


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's malloc only")
def test_a_freed_large_block_is_reused_instead_of_faulted_in_again():
    applied, kept = _faults("keep")
    _, default = _faults("default")
    assert applied == "True"
    assert default > 100       # 16,384 pages of 4 KiB faulted in again (or 2 MiB huge pages)
    assert kept < default // 10


def test_opting_out_or_the_users_own_settings_leave_glibc_alone():
    assert _faults("keep", SPLT_BENCH_MALLOC="default")[0] == "False"
    assert _faults("keep", MALLOC_MMAP_MAX_="65536")[0] == "False"
