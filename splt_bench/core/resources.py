"""Locate the data folders (``tasks/``, ``datasets/``) in a wheel install or a source checkout.

A wheel carries them as ``splt_bench/_specs/<name>`` (hatchling force-include); in a source
checkout or editable install they are the top-level folders of the repository.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def data_dir(name: str) -> Path:
    packaged = Path(str(resources.files("splt_bench"))) / "_specs" / name
    if packaged.is_dir():
        return packaged
    repo = Path(__file__).resolve().parents[2] / name
    if repo.is_dir():
        return repo
    raise FileNotFoundError(f"splt-bench data folder '{name}' is missing from {packaged} "
                            f"and {repo}")


def tasks_dir() -> Path:
    return data_dir("tasks")


def datasets_dir() -> Path:
    return data_dir("datasets")
