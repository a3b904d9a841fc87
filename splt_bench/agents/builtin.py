"""Built-in agents: ``autopilot`` (the task's oracle), ``rule`` (highway: a lane keeper with an
IDM gap), ``random`` and ``constant``; and the
adapters ``d3rlpy`` and ``torchscript`` (:mod:`splt_bench.agents.adapters`), which load a
user's file and so run in the agent worker process like user code."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from splt_bench.core.agents import BatchAction
from splt_bench.core.errors import AgentSpecError
from splt_bench.oracles import oracle_of
from splt_bench.oracles.random import RandomAgent
from splt_bench.tasks.spec import TaskSpec


class ConstantAgent:
    """The same action at every step (``constant:action=1.0``; a list for several dims)."""

    batched = True

    def __init__(self, spec: TaskSpec, action: float | list[float]) -> None:
        self.action = np.atleast_1d(np.asarray(action, np.float64))
        if self.action.shape != (spec.action_dim,):
            raise ValueError(f"action = {action!r} should have {spec.action_dim} values")
        self.n = 0

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        self.n = len(seeds)

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        return BatchAction(np.tile(self.action, (self.n, 1)))


ADAPTER_NAMES = ("d3rlpy", "torchscript")       # they load (and so run) a user's file
BUILTIN_NAMES = ("autopilot", "rule", "random", "constant", *ADAPTER_NAMES)


def builder(name: str, spec: TaskSpec):
    """The constructor of built-in agent ``name``: called as ``builder(spec, **params)``."""
    if name == "autopilot":
        return oracle_of(spec).autopilot
    if name == "rule":
        make = getattr(oracle_of(spec), "rule", None)
        if make is None:
            raise AgentSpecError(f"agent 'rule' is a highway baseline; {spec.id} has none")
        return make
    if name in ADAPTER_NAMES:
        from splt_bench.agents.adapters import D3rlpyAgent, TorchScriptAgent

        return {"d3rlpy": D3rlpyAgent, "torchscript": TorchScriptAgent}[name]
    return {"random": RandomAgent, "constant": ConstantAgent}[name]
