"""Oracles: each task's privileged autopilot family, used for data generation and as a baseline.

An oracle module provides ``autopilot(spec, **params)`` (the built-in ``autopilot`` agent),
``dataset_policy(spec, recipe, oracle_rngs, noise_rngs)``, which draws each episode's oracle
parameters from the dataset recipe and returns the batched data-collection policy and those
parameters (stored in the dataset's episode table), and ``EXPERT``, the parameters of the best
controller of the data (DT(e)'s reference, measured by :mod:`splt_bench.data.reference`).
"""

from __future__ import annotations

import importlib
from types import ModuleType

from splt_bench.tasks.spec import TaskSpec

# task backend -> its oracle module (imported on first use)
ORACLES = {"brake_or_go": "splt_bench.oracles.brake_or_go",
           "nocrash": "splt_bench.oracles.nocrash",
           "highway": "splt_bench.oracles.highway",
           "mujoco": "splt_bench.oracles.mujoco"}


def oracle_of(spec: TaskSpec) -> ModuleType:
    """The oracle module of a task."""
    return importlib.import_module(ORACLES[spec.backend])


def expert_params(spec: TaskSpec) -> dict:
    """The parameters of the task's best data controller: the module's ``expert_params(spec)``
    where it has one (the controller depends on the dataset recipe), else ``EXPERTS[task id]``
    where it names the task, else its ``EXPERT``."""
    module = oracle_of(spec)
    if hasattr(module, "expert_params"):
        return module.expert_params(spec)
    return getattr(module, "EXPERTS", {}).get(spec.id, module.EXPERT)


def expert(spec: TaskSpec):
    """The batched agent of the task's best data controller."""
    return oracle_of(spec).autopilot(spec, **expert_params(spec))


def expert_label(spec: TaskSpec) -> str:
    """The expert as a built-in agent string, e.g. ``autopilot:aggressiveness=0.5``."""
    return "autopilot" + "".join(f":{k}={v}" for k, v in expert_params(spec).items())
