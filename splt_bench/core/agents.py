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
    may hold ``predicted_return`` (the agent's own estimate of the return from this decision on,
    on the terms of its ``prediction_terms`` attribute, a :class:`PredictionTerms` or a dict of
    its fields; without one: the undiscounted return to the episode's end) and ``trace``, a dict
    of up to 16 named numbers about the decision (written by ``score --trace``; their per-episode
    means go into the results).
    """

    def reset(self, task: TaskSpec, seed: int) -> None: ...

    def act(self, observation: np.ndarray) -> Any: ...


@dataclass(frozen=True)
class PredictionTerms:
    """What an agent's ``predicted_return`` at decision t claims to be, so that the harness can
    compute its realised counterpart from the episode's rewards r_t, r_{t+1}, ..., r_{T-1}:

        realised_t = sum_{k=0}^{L-1} discount^k r_{t+k},   L = T - t   if horizon is None or
                                                              bootstrap, else min(horizon, T - t)

    ``bootstrap`` means the prediction adds a value estimate for what lies beyond the horizon
    (SPLT, TT), so it claims the whole discounted future; without it, only the next ``horizon``
    rewards. The realised sum stops where the episode does (a crash, the goal or the time limit).
    """

    discount: float = 1.0          # in (0, 1]
    horizon: int | None = None     # decisions the prediction covers; None: to the episode's end
    bootstrap: bool = False

    def steps_covered(self, left: np.ndarray) -> np.ndarray:
        """L above, for decisions with ``left`` steps to the episode's end (integer array)."""
        return left if self.horizon is None or self.bootstrap else np.minimum(self.horizon, left)


UNDISCOUNTED = PredictionTerms()
MAX_TRACE_COLUMNS = 16
TRACE_NAME_CHARS = set("abcdefghijklmnopqrstuvwxyz0123456789_")


def prediction_terms(raw: Any) -> PredictionTerms:
    """An agent's declared ``prediction_terms`` (a PredictionTerms, a dict or None), checked;
    ValueError says what is wrong."""
    if raw is None:
        return UNDISCOUNTED
    if isinstance(raw, PredictionTerms):
        raw = {"discount": raw.discount, "horizon": raw.horizon, "bootstrap": raw.bootstrap}
    if not isinstance(raw, Mapping) or not set(raw) <= {"discount", "horizon", "bootstrap"}:
        raise ValueError("prediction_terms should be a PredictionTerms or a dict of discount, "
                         "horizon and bootstrap")
    discount, horizon = raw.get("discount", 1.0), raw.get("horizon")
    bootstrap = raw.get("bootstrap", False)
    if isinstance(discount, bool) or not isinstance(discount, int | float) or not (
            0.0 < float(discount) <= 1.0):
        raise ValueError(f"prediction_terms discount = {discount!r} should be in (0, 1]")
    if horizon is not None and (isinstance(horizon, bool) or not isinstance(
            horizon, int | np.integer) or not 1 <= horizon <= 1_000_000):
        raise ValueError(f"prediction_terms horizon = {horizon!r} should be None or an "
                         "integer in [1, 1000000]")
    if not isinstance(bootstrap, bool):
        raise ValueError(f"prediction_terms bootstrap = {bootstrap!r} should be true or false")
    return PredictionTerms(float(discount), None if horizon is None else int(horizon),
                           bootstrap)


def trace_name(name: Any) -> str:
    """A trace column's name, checked: 1-40 characters of a-z, 0-9 and _, starting a-z."""
    if not (isinstance(name, str) and 1 <= len(name) <= 40 and set(name) <= TRACE_NAME_CHARS
            and name[0].isalpha()):
        raise ValueError(f"trace name {str(name)[:50]!r} should be 1-40 characters of a-z, 0-9 "
                         "and _, starting with a letter")
    return name


@dataclass
class BatchAction:
    actions: np.ndarray                               # (N, action_dim)
    predicted_return: np.ndarray | None = None        # (N,), NaN where unknown
    failures: dict[int, str] = field(default_factory=dict)   # slot -> reason
    lost: set[int] = field(default_factory=set)       # slots to run again from reset
    trace: dict[str, np.ndarray] | None = None        # name -> (N,) per-decision facts, NaN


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


def split_output(out: Any) -> tuple[Any, float, dict[str, float]]:
    """``act``'s return value as (raw action, predicted return or NaN, trace)."""
    raw, info = (out if isinstance(out, tuple) and len(out) == 2
                 and isinstance(out[1], Mapping) else (out, {}))
    return raw, _number(info.get("predicted_return"), "predicted_return"), _trace(
        info.get("trace"))


def _number(value: Any, what: str) -> float:
    if value is None:
        return float("nan")
    if isinstance(value, bool):
        raise BadAction(f"{what} {value!r} is not a number")
    try:
        return float(value)
    except (TypeError, ValueError, OverflowError):
        raise BadAction(f"{what} {type(value).__name__} is not a number") from None


def _trace(trace: Any) -> dict[str, float]:
    if trace is None:
        return {}
    if not isinstance(trace, Mapping) or len(trace) > MAX_TRACE_COLUMNS:
        raise BadAction(f"trace should be a dict of at most {MAX_TRACE_COLUMNS} names -> numbers")
    try:
        return {trace_name(k): _number(v, f"trace value {k!r}") for k, v in trace.items()}
    except ValueError as e:
        raise BadAction(str(e)) from None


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
        self.prediction_terms: Any = None   # the first agent's (read by the harness at reset)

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
            if slot == 0 and agent is not None:
                self.prediction_terms = getattr(agent, "prediction_terms", None)
        return failures

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        n = len(self.agents)
        actions = np.zeros((n, self.action_dim))
        predicted = np.full(n, np.nan)
        trace: dict[str, np.ndarray] = {}
        failures: dict[int, str] = {}
        for slot in np.flatnonzero(live):
            self.before(int(slot))
            try:
                raw, predicted[slot], facts = split_output(self.agents[slot].act(
                    observations[slot].copy()))
                actions[slot] = coerce_action(raw, self.action_dim)
                for name, value in facts.items():
                    if name not in trace and len(trace) == MAX_TRACE_COLUMNS:
                        raise BadAction(f"more than {MAX_TRACE_COLUMNS} trace names")
                    trace.setdefault(name, np.full(n, np.nan))[slot] = value
            except BadAction as e:
                failures[int(slot)] = f"agent returned a bad action: {e}"
            except (Exception, SystemExit) as e:
                failures[int(slot)] = f"agent raised {describe_exception(e)}"
        return BatchAction(actions, predicted, failures, trace=trace or None)
