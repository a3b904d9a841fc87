"""Names of pieces as ``module:attribute`` strings, imported on first use."""

from __future__ import annotations

import importlib
from typing import Any


def resolve(target: str) -> Any:
    """The object ``module:attribute`` names (the module itself without ``:attribute``)."""
    module, _, attr = target.partition(":")
    obj = importlib.import_module(module)
    return getattr(obj, attr) if attr else obj
