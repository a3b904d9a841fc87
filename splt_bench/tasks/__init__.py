"""Tasks: versioned specs (``tasks/*.toml``), their environments and the registry."""

from splt_bench.tasks.registry import get_spec, list_tasks, make_env, make_vec
from splt_bench.tasks.spec import SeedRange, TaskSpec

__all__ = ["SeedRange", "TaskSpec", "get_spec", "list_tasks", "make_env", "make_vec"]
