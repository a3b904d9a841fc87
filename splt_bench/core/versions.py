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
