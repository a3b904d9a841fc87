"""Versions that results, datasets and checkpoints carry, and the libraries they record."""

from __future__ import annotations

import platform
from importlib import metadata

__version__ = "0.1.0"
SCORING_VERSION = "splt-2"        # how raw episode facts become metrics (harness.metrics)
RESULTS_SCHEMA_VERSION = "2.1"    # results.schema.json
LIBRARIES = ("splt-bench", "numpy", "pyarrow", "gymnasium", "torch", "highway-env", "libsumo")


def library_versions() -> dict[str, str]:
    """Python's and every recorded library's installed version."""
    versions = {"python": platform.python_version()}
    for name in LIBRARIES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


#: CPU features that move training and planning speed (and, for some kernels, the last bits)
SPEED_FLAGS = ("avx2", "avx512f", "avx512_bf16", "avx512_fp16", "amx_tile")


def machine_facts() -> dict[str, object]:
    """The machine a timing was taken on: CPU model, cores, the vector features that matter
    and torch's kernel level, so that benchmark files from different machines can be told
    apart (a figure is only comparable with one taken on the same kind of machine; some data's
    bytes also follow the CPU's vendor and vector level, see README "Same bytes on which
    machines")."""
    import os
    import time

    facts: dict[str, object] = {"platform": platform.platform(), "cpu": platform.processor()
                                or platform.machine(), "logical_cpus": os.cpu_count()}
    if hasattr(os, "sched_getaffinity"):
        facts["usable_cpus"] = len(os.sched_getaffinity(0))
    fields: dict[str, str] = {}
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            for line in f:
                if not line.strip():          # the first processor's block is enough
                    break
                key, _, value = line.partition(":")
                fields[key.strip()] = value.strip()
    except OSError:
        pass
    if fields.get("model name"):
        facts["cpu"] = fields["model name"]
    if fields.get("vendor_id"):
        facts["cpu_vendor"] = fields["vendor_id"]
    if fields.get("cpu family"):
        facts["cpu_family_model"] = f"{fields['cpu family']}/{fields.get('model', '?')}"
    flags = set(fields.get("flags", "").split())
    if flags:
        facts["cpu_flags"] = [f for f in SPEED_FLAGS if f in flags]
    try:
        import torch

        facts["torch_cpu_capability"] = torch.backends.cpu.get_cpu_capability()
    except ImportError:
        pass
    facts["recorded_utc"] = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    return facts
