"""Tasks: versioned specs (``tasks/*.toml``), their environments and the registry."""

import os

# Headless (no display), the MuJoCo tasks render through EGL unless the user chose a backend.
# MuJoCo reads MUJOCO_GL once, when it is first imported: before any task module imports it.
if not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")

from splt_bench.tasks.registry import get_spec, list_tasks, make_env, make_vec
from splt_bench.tasks.spec import SeedRange, TaskSpec

__all__ = ["SeedRange", "TaskSpec", "get_spec", "list_tasks", "make_env", "make_vec"]
