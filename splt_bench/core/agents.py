"""The agent contract: what the runner calls, and the adapter for one-episode-at-a-time agents.

A user's agent implements :class:`Agent` (one episode at a time). Agents that act on many
episodes at once (the oracles, trained planners) implement :class:`BatchAgent`. The harness wraps
single agents in :class:`PerEpisodeAgents`, which turns an exception or a bad action into a
recorded failure of that episode and lets the others go on. Time limits and crashes of user code
are the harness's worker process's job (:mod:`splt_bench.harness.isolation`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np

if TYPE_CHECKING:   # core imports nothing of splt-bench's at run time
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
    lost: set[int] = field(default_factory=set)       # slots to run again from reset


class BatchAgent(Protocol):
    """Acts for many episodes at once. May also define ``observe_batch(rewards, live)``, which
    the runner calls after every step with the rewards of the step, and ``lost_at_reset`` (a set
    of slots), read after ``reset_batch``: episodes to run again from reset in a later batch."""

    batched: bool   # True

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> dict[int, str] | None: ...

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction: ...


class BadAction(ValueError):
    pass


def describe_exception(e: BaseException) -> str:
    if isinstance(e, SystemExit):
        return f"SystemExit (sys.exit({e.code!r}))"
    text = str(e).splitlines()[0] if str(e) else ""
    return f"{type(e).__name__}: {text[:200]}" if text else type(e).__name__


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
    reason = nonfinite(action)
    if reason:
        raise BadAction(reason)
    return action


def nonfinite(action: np.ndarray) -> str | None:
    """What is wrong with a float action that has a NaN or an infinity, else None."""
    return None if np.all(np.isfinite(action)) else f"action is not finite: {action.tolist()}"


def split_output(out: Any) -> tuple[Any, float]:
    """``act``'s return value as (raw action, predicted return or NaN)."""
    raw, info = (out if isinstance(out, tuple) and len(out) == 2
                 and isinstance(out[1], Mapping) else (out, {}))
    predicted = info.get("predicted_return")
    if predicted is None:
        return raw, float("nan")
    try:
        return raw, float(predicted)
    except (TypeError, ValueError, OverflowError):
        raise BadAction(f"predicted_return {type(predicted).__name__} is not a number") from None


class PerEpisodeAgents:
    """A :class:`BatchAgent` made of one single :class:`Agent` per episode slot.

    ``before(slot)`` is called before each call into slot's agent (the isolation worker uses it
    to tell the harness which episode a hang or a crash belongs to).
    """

    batched = True

    def __init__(self, factory: Callable[[], Agent],
                 before: Callable[[int], None] = lambda slot: None) -> None:
        self.factory, self.before = factory, before
        self.agents: list[Agent | None] = []
        self.action_dim = 0

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> dict[int, str]:
        self.action_dim = task.action_dim
        self.agents, failures = [], {}
        for slot, seed in enumerate(seeds):
            self.before(slot)
            try:
                agent = self.factory()
                agent.reset(task, int(seed))
            except (Exception, SystemExit) as e:
                agent, failures[slot] = None, describe_exception(e)
            self.agents.append(agent)
        return failures

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        n = len(self.agents)
        actions = np.zeros((n, self.action_dim))
        predicted = np.full(n, np.nan)
        failures: dict[int, str] = {}
        for slot in np.flatnonzero(live):
            self.before(int(slot))
            try:
                raw, predicted[slot] = split_output(self.agents[slot].act(
                    observations[slot].copy()))
                actions[slot] = coerce_action(raw, self.action_dim)
            except BadAction as e:
                failures[int(slot)] = f"agent returned a bad action: {e}"
            except (Exception, SystemExit) as e:
                failures[int(slot)] = f"agent raised {describe_exception(e)}"
        return BatchAction(actions, predicted, failures)
