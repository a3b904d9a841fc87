"""The agent contract and the adapter that checks every action.

A user's agent implements :class:`Agent` (one episode at a time). Agents that act on many
episodes at once (the oracles, trained planners) implement :class:`BatchAgent`. The harness wraps
single agents in :class:`PerEpisodeAgents`, which turns an exception, a bad action or a step over
the time limit into a recorded failure of that episode, and lets the others go on.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from splt_bench.tasks.spec import TaskSpec


@runtime_checkable
class Agent(Protocol):
    """What ``splt-bench score --agent module:factory`` expects from ``factory(**params)``.

    ``act`` returns an action of the task's action shape, or ``(action, info)`` where ``info``
    may hold ``predicted_return`` (the agent's own estimate of the episode return; the harness
    uses the one from the first step for the optimism gap).
    """

    def reset(self, task: TaskSpec, seed: int) -> None: ...

    def act(self, observation: np.ndarray) -> Any: ...


@dataclass
class BatchAction:
    actions: np.ndarray                               # (N, action_dim)
    predicted_return: np.ndarray | None = None        # (N,), NaN where unknown
    failures: dict[int, str] = field(default_factory=dict)   # slot -> reason


class BatchAgent(Protocol):
    """Acts for many episodes at once. May also define ``observe_batch(rewards, live)``, which
    the runner calls after every step with the rewards of the step."""

    batched: bool   # True

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> dict[int, str] | None: ...

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction: ...


class StepTimeout(Exception):
    pass


class BadAction(ValueError):
    pass


class _TimedCaller:
    """Runs calls on a daemon thread and gives up waiting after ``timeout`` seconds.

    A call that hangs keeps its (daemon) thread; the next call gets a fresh one.
    """

    def __init__(self, timeout: float | None) -> None:
        self.timeout = timeout
        self._jobs: queue.Queue | None = None

    def _start(self) -> None:
        jobs: queue.Queue = queue.Queue()

        def work() -> None:
            while True:
                fn, args, out = jobs.get()
                try:
                    out.put((True, fn(*args)))
                except BaseException as e:
                    out.put((False, e))

        threading.Thread(target=work, daemon=True).start()
        self._jobs = jobs

    def __call__(self, fn: Callable, *args: Any) -> Any:
        if self.timeout is None:
            return fn(*args)
        if self._jobs is None:
            self._start()
        out: queue.Queue = queue.Queue(maxsize=1)
        self._jobs.put((fn, args, out))
        try:
            ok, value = out.get(timeout=self.timeout)
        except queue.Empty:
            self._jobs = None   # abandon the stuck thread
            raise StepTimeout(f"step took longer than {self.timeout:g} s") from None
        if not ok:
            raise value
        return value


def describe_exception(e: BaseException) -> str:
    text = str(e).splitlines()[0] if str(e) else ""
    return f"{type(e).__name__}: {text}" if text else type(e).__name__


def coerce_action(raw: Any, action_dim: int) -> np.ndarray:
    """One agent action as float64 (action_dim,), or BadAction saying what is wrong with it."""
    try:
        action = np.asarray(raw)
    except Exception as e:
        raise BadAction(f"action is not array-like ({describe_exception(e)})") from None
    if action.dtype == bool or not np.issubdtype(action.dtype, np.number):
        raise BadAction(f"action has dtype {action.dtype}, expected a float array")
    if action.ndim == 0 and action_dim == 1:
        action = action.reshape(1)
    if action.shape != (action_dim,):
        raise BadAction(f"action has shape {action.shape}, expected ({action_dim},)")
    action = action.astype(np.float64)
    if not np.all(np.isfinite(action)):
        raise BadAction(f"action is not finite: {action.tolist()}")
    return action


class PerEpisodeAgents:
    """A :class:`BatchAgent` made of one single :class:`Agent` per episode slot."""

    batched = True

    def __init__(self, factory: Callable[[], Agent], step_timeout: float | None = 30.0) -> None:
        self.factory, self.call = factory, _TimedCaller(step_timeout)
        self.agents: list[Agent | None] = []
        self.action_dim = 0

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> dict[int, str]:
        self.action_dim = task.action_dim
        self.agents, failures = [], {}
        for slot, seed in enumerate(seeds):
            try:
                agent = self.call(self.factory)
                self.call(agent.reset, task, int(seed))
            except Exception as e:
                agent, failures[slot] = None, f"agent reset failed: {describe_exception(e)}"
            self.agents.append(agent)
        return failures

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        n = len(self.agents)
        actions = np.zeros((n, self.action_dim))
        predicted = np.full(n, np.nan)
        failures: dict[int, str] = {}
        for slot in np.flatnonzero(live):
            agent = self.agents[slot]
            try:
                out = self.call(agent.act, observations[slot].copy())
                raw, info = (out if isinstance(out, tuple) and len(out) == 2
                             and isinstance(out[1], Mapping) else (out, {}))
                actions[slot] = coerce_action(raw, self.action_dim)
                if info.get("predicted_return") is not None:
                    predicted[slot] = float(info["predicted_return"])
            except StepTimeout as e:
                failures[slot] = f"agent timed out: {e}"
            except BadAction as e:
                failures[slot] = f"agent returned a bad action: {e}"
            except Exception as e:
                failures[slot] = f"agent raised {describe_exception(e)}"
        return BatchAction(actions, predicted, failures)
