"""The task registry: spec files in ``tasks/`` keyed by id, and their backends.

Backends are named by strings and imported on first use, so ``import splt_bench`` does not import
SUMO or highway-env.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import Any

import gymnasium as gym

from splt_bench.core.errors import SpecError, UnknownTaskError
from splt_bench.core.resolve import resolve
from splt_bench.core.resources import tasks_dir
from splt_bench.tasks.spec import TaskSpec, load_spec


@dataclass(frozen=True)
class Backend:
    """Where a backend's pieces live, as ``module:attribute`` strings."""

    env: str            # gymnasium.Env class taking (spec)
    vec: str            # VecTask class taking (spec, num_envs)
    eval_options: str   # function (spec, seed) -> reset options of an evaluation seed
    has_goal: bool = True            # episodes can end at a goal (route completion 100)
    route_length: str | None = None  # function (spec, seed) -> evaluation route length, m


BACKENDS: dict[str, Backend] = {
    "nocrash": Backend(
        env="splt_bench.tasks.nocrash.vec:NoCrashEnv",
        vec="splt_bench.tasks.nocrash.vec:NoCrashVec",
        eval_options="splt_bench.tasks.nocrash.vec:eval_options",
        route_length="splt_bench.tasks.nocrash.vec:eval_route_length",
    ),
    "highway": Backend(
        env="splt_bench.tasks.highway.vec:HighwayLeaderboardEnv",
        vec="splt_bench.tasks.highway.vec:HighwayVec",
        eval_options="splt_bench.tasks.highway.vec:eval_options",
    ),
    "brake_or_go": Backend(
        env="splt_bench.tasks.brake_or_go:BrakeOrGoEnv",
        vec="splt_bench.tasks.brake_or_go:BrakeOrGoVec",
        eval_options="splt_bench.tasks.brake_or_go:eval_options",
        has_goal=False,
    ),
    "mujoco": Backend(
        env="splt_bench.tasks.mujoco:MujocoTaskEnv",
        vec="splt_bench.tasks.mujoco:MujocoVec",
        eval_options="splt_bench.tasks.mujoco:eval_options",
        has_goal=False,
    ),
}


@cache
def _specs() -> dict[str, TaskSpec]:
    specs: dict[str, TaskSpec] = {}
    for path in sorted(tasks_dir().glob("*.toml")):
        spec = load_spec(path)
        if spec.backend not in BACKENDS:
            raise SpecError(f"{path}: field 'backend' = {spec.backend!r} is not one of "
                            f"{', '.join(sorted(BACKENDS))}")
        specs[spec.id] = spec
    return specs


def list_tasks() -> list[TaskSpec]:
    return list(_specs().values())


def get_spec(task_id: str) -> TaskSpec:
    specs = _specs()
    if task_id not in specs:
        raise UnknownTaskError(f"unknown task '{task_id}' (known: {', '.join(specs)})")
    return specs[task_id]


def backend(spec: TaskSpec) -> Backend:
    return BACKENDS[spec.backend]


def make_env(task_id: str, render_mode: str | None = None) -> gym.Env:
    spec = get_spec(task_id)
    return resolve(backend(spec).env)(spec, render_mode=render_mode)


def make_vec(task: str | TaskSpec, num_envs: int, in_process: bool = False):
    """The vector form of a task (an id, or a spec with its task options). ``in_process``: a
    task bounded by ``max_envs`` runs its one simulation in this process (``num_envs`` = 1)."""
    spec = get_spec(task) if isinstance(task, str) else task
    vec = resolve(backend(spec).vec)
    if in_process and max_envs(spec) is not None:
        return vec(spec, num_envs, in_process=True)
    return vec(spec, num_envs)


def max_envs(spec: TaskSpec) -> int | None:
    """How many episodes the task's vec runs at once, where it is bounded: vecs that run each
    episode in a worker process of its own (SUMO) declare ``max_envs``; others are unbounded."""
    return getattr(resolve(backend(spec).vec), "max_envs", None)


@cache
def action_space(task_id: str) -> gym.spaces.Box:
    """The task's (single-episode) action space."""
    vec = make_vec(task_id, 1)
    try:
        return vec.action_space
    finally:
        vec.close()


def eval_options(spec: TaskSpec, seed: int) -> dict[str, Any] | None:
    return resolve(backend(spec).eval_options)(spec, seed)


def eval_route_length(spec: TaskSpec, seed: int) -> float:
    """The route length of evaluation seed ``seed`` (the spec's, where routes do not differ)."""
    fn = backend(spec).route_length
    return float(resolve(fn)(spec, seed)) if fn else spec.route_length_m


def register_gymnasium_envs() -> None:
    for spec in list_tasks():
        if spec.gym_id not in gym.registry:
            gym.register(id=spec.gym_id, entry_point=backend(spec).env,
                         kwargs={"task": spec.id}, max_episode_steps=spec.max_steps,
                         disable_env_checker=True)
