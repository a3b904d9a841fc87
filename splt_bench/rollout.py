"""THE episode runner: dataset generation and scoring both run episodes through here.

Episodes run in batches on a :class:`~splt_bench.tasks.base.VecTask`. The runner checks every
action (shape, finiteness; out-of-space actions are clipped and counted) and every batched
agent's output, turns an agent or simulator failure into a failed episode with its reason and
step, records each episode's raw facts (length, km, route progress, events with their step,
reward sum) and optionally full trajectories for the dataset writer. Metrics are derived from the
raw facts elsewhere (:mod:`splt_bench.harness.metrics`), never here.

An agent may report slots as *lost* (its worker process died because of another episode): those
episodes are not failed but run again from their reset in a later batch, so one episode's crash
never costs another episode its result.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from splt_bench.core.agents import (
    MAX_TRACE_COLUMNS,
    UNDISCOUNTED,
    BatchAction,
    BatchAgent,
    PredictionTerms,
    describe_exception,
    nonfinite,
    prediction_terms,
    trace_name,
)
from splt_bench.tasks.registry import make_vec, max_envs
from splt_bench.tasks.spec import TaskSpec

COLLISION = "collision"   # the event type of a vehicle collision


@dataclass
class Trajectory:
    observations: np.ndarray        # (T + 1, obs_dim) float32: reset obs through final obs
    actions: np.ndarray             # (T, action_dim) float32, as applied (after clipping)
    rewards: np.ndarray             # (T,) float32
    terminated: bool
    truncated: bool
    events: dict[str, np.ndarray]   # per-step event columns, (T,)


@dataclass(frozen=True)
class Failure:
    """Why an episode ended early through no event of the task: the agent or the simulator."""

    reason: str       # e.g. "agent raised ValueError: ..." (no step in the text)
    step: int         # the decision at which it happened (0 = reset or first action)
    source: str       # "agent" or "simulator"


@dataclass
class EpisodeRecord:
    """The raw facts of one episode; :mod:`splt_bench.harness.metrics` derives the metrics."""

    seed: int
    length: int                         # steps applied
    ret: float                          # sum of the task's rewards over those steps
    terminated: bool
    truncated: bool
    distance_m: float
    progress_m: float
    route_length_m: float
    goal_reached: bool | None           # None: the task has no goal
    events: list[tuple[str, int]]       # (type, step), one per counted event, in step order
    clipped_actions: int
    predicted_return: float | None      # the agent's own estimate at the first step
    failure: Failure | None
    trajectory: Trajectory | None = None
    rewards: np.ndarray | None = None   # (length,) the task's reward at each step
    predictions: np.ndarray | None = None   # (length,) predicted_return per decision, NaN
    trace: dict[str, np.ndarray] = field(default_factory=dict)   # name -> (length,), NaN
    prediction_terms: PredictionTerms | None = None   # what the predictions claim to be
    faults: dict[int, str] = field(default_factory=dict)   # collision step -> who caused it

    @property
    def collisions(self) -> int:
        return sum(1 for kind, _ in self.events if kind == COLLISION)

    @property
    def infractions(self) -> dict[str, int]:
        counts: dict[str, int] = {}
        for kind, _ in self.events:
            if kind != COLLISION:
                counts[kind] = counts.get(kind, 0) + 1
        return dict(sorted(counts.items()))

    @property
    def route_completion(self) -> float:
        return route_completion(self.progress_m, self.route_length_m, self.goal_reached)

    @property
    def success(self) -> bool:
        return success(self.failure is not None, self.collisions, self.goal_reached)

    def realised(self, terms: PredictionTerms | None = None) -> np.ndarray:
        """(length,) the realised counterpart of each decision's prediction on ``terms`` (the
        agent's own by default); zeros for an episode without per-step rewards."""
        rewards = self.rewards if self.rewards is not None else np.zeros(self.length)
        return realised_returns(np.asarray(rewards, np.float64),
                                terms or self.prediction_terms or UNDISCOUNTED)

    def decisions(self) -> dict[str, Any]:
        """``prediction`` and ``trace`` of :func:`decision_facts` (empty without per-step data)."""
        if self.rewards is None or self.predictions is None:
            return {"prediction": None, "trace": {}}
        return decision_facts(self.realised(), self.predictions, self.trace)

    def raw(self) -> dict[str, Any]:
        """The episode's raw facts as stored in a results file."""
        return {"seed": self.seed, "length": self.length, "reward_sum": self.ret,
                "terminated": self.terminated, "truncated": self.truncated,
                "km": self.distance_m / 1000.0, "progress_m": self.progress_m,
                "route_length_m": self.route_length_m, "goal_reached": self.goal_reached,
                "events": [{"type": kind, "step": step,
                            **({"fault": self.faults[step]} if kind == COLLISION
                               and step in self.faults else {})}
                           for kind, step in self.events],
                "clipped_actions": self.clipped_actions,
                "predicted_return": self.predicted_return,
                **self.decisions(),
                "failure": None if self.failure is None else {
                    "reason": self.failure.reason, "step": self.failure.step,
                    "source": self.failure.source}}


def realised_returns(rewards: np.ndarray, terms: PredictionTerms) -> np.ndarray:
    """(T,) rewards -> (T,) the realised counterpart of a prediction at each decision t:
    sum_{k<L} discount^k r_{t+k}, L = :meth:`PredictionTerms.steps_covered` (T - t)."""
    T = len(rewards)
    to_go = np.zeros(T + 1)              # discounted return from t to the end
    for t in range(T - 1, -1, -1):
        to_go[t] = rewards[t] + terms.discount * to_go[t + 1]
    steps = terms.steps_covered(T - np.arange(T))      # L per decision
    return to_go[:T] - terms.discount ** steps * to_go[np.arange(T) + steps]


def decision_facts(realised: np.ndarray, predictions: np.ndarray, trace: dict[str, np.ndarray]
                   ) -> dict[str, Any]:
    """An episode's per-decision raw facts for a results file: ``prediction`` (decisions with a
    prediction, mean predicted, mean ``realised``; None without any) and ``trace`` (per name:
    decisions reported and mean)."""
    known = np.isfinite(predictions)
    prediction = None
    if known.any():
        prediction = {"decisions": int(known.sum()),
                      "predicted_mean": float(predictions[known].mean()),
                      "realised_mean": float(realised[known].mean())}
    facts = {}
    for name, column in sorted(trace.items()):
        ok = np.isfinite(column)
        if ok.any():
            facts[name] = {"decisions": int(ok.sum()), "mean": float(column[ok].mean())}
    return {"prediction": prediction, "trace": facts}


def success(failed: bool, collisions: int, goal_reached: bool | None) -> bool:
    """THE success rule: no failure, no collision, and the goal reached where there is one."""
    return not failed and collisions == 0 and goal_reached in (None, True)


def route_completion(progress_m: float, route_length_m: float, goal_reached: bool | None) -> float:
    """Route progress in percent of the route length, 100 once the goal is reached."""
    if goal_reached:
        return 100.0
    if not route_length_m > 0:      # a simulator that died before it reported its route
        return 0.0
    return float(min(100.0, max(0.0, 100.0 * progress_m / route_length_m)))


def episodes_at_once(spec: TaskSpec, batch_size: int) -> int:
    """How many episodes :func:`run_episodes` runs at once for ``batch_size``: the task's vec
    bounds it where it runs each episode in a worker process (``max_envs``)."""
    cap = max_envs(spec)
    return min(batch_size, cap) if cap else batch_size


def run_episodes(spec: TaskSpec, agent: BatchAgent, seeds: Sequence[int],
                 options: Sequence[dict[str, Any] | None] | None = None, *,
                 batch_size: int = 1024, record: bool = False,
                 on_done: Callable[[int], None] | None = None,
                 on_record: Callable[[int, EpisodeRecord], None] | None = None,
                 film: Sequence[int] = (),
                 on_frame: Callable[[int, int, np.ndarray], None] | None = None,
                 in_process: bool = False) -> list[EpisodeRecord]:
    """Run one episode per seed and return their records in the order of ``seeds``.

    ``options[k]`` is passed to the reset of episode k. ``on_done(n)`` is called whenever ``n``
    more episodes have ended (progress bars); ``on_record(k, record)`` as soon as episode k has
    its record, so a caller keeps the finished episodes if the run is interrupted. Episodes
    listed in ``film`` are rendered after their reset and after each step:
    ``on_frame(k, t, frame)`` with t = 0 at the reset (an episode run again restarts at 0).
    ``in_process``: a task whose simulations run one per worker process (SUMO) runs its
    episodes one at a time in this process instead (the records are the same).
    """
    if batch_size < 1:
        raise ValueError(f"batch_size = {batch_size} should be at least 1")
    options = list(options) if options is not None else [None] * len(seeds)
    film = set(film)
    batch_size = 1 if in_process and max_envs(spec) else episodes_at_once(spec, batch_size)
    records: dict[int, EpisodeRecord] = {}
    todo = list(range(len(seeds)))
    while todo:
        chunk, todo = todo[:batch_size], todo[batch_size:]
        filmed = {slot: k for slot, k in enumerate(chunk) if k in film} if on_frame else {}
        done, lost = _run_batch(spec, agent, [int(seeds[k]) for k in chunk],
                                [options[k] for k in chunk], record, on_done or (lambda n: None),
                                filmed, on_frame, in_process)
        for slot, rec in done.items():
            records[chunk[slot]] = rec
            if on_record is not None:
                on_record(chunk[slot], rec)
        todo = [chunk[slot] for slot in lost] + todo   # lost episodes run again, from reset
    return [records[k] for k in range(len(seeds))]


def check_batch_action(out: Any, n: int, action_dim: int) -> BatchAction:
    """A batched agent's output, or ValueError saying what is wrong with it."""
    if not isinstance(out, BatchAction):
        raise ValueError(f"act_batch returned {type(out).__name__}, expected a BatchAction")
    actions = np.asarray(out.actions)
    if actions.shape != (n, action_dim) or not np.issubdtype(actions.dtype, np.number):
        raise ValueError(f"actions of shape {actions.shape} and dtype {actions.dtype}, expected "
                         f"{(n, action_dim)} floats")
    predicted = None
    if out.predicted_return is not None:
        predicted = np.asarray(out.predicted_return)
        if predicted.shape != (n,) or not np.issubdtype(predicted.dtype, np.number):
            raise ValueError(f"predicted_return of shape {predicted.shape}, expected ({n},)")
        predicted = predicted.astype(np.float64)
    trace = None
    if out.trace is not None:
        if not isinstance(out.trace, dict) or len(out.trace) > MAX_TRACE_COLUMNS:
            raise ValueError(f"trace is not a dict of at most {MAX_TRACE_COLUMNS} names -> "
                             "arrays")
        trace = {}
        for name, column in out.trace.items():
            column = np.asarray(column)
            if column.shape != (n,) or not np.issubdtype(column.dtype, np.number):
                raise ValueError(f"trace {str(name)[:40]!r} of shape {column.shape}, expected "
                                 f"({n},) numbers")
            trace[trace_name(name)] = column.astype(np.float64)
    if not isinstance(out.failures, dict):
        raise ValueError("failures is not a dict of slot -> reason")
    for slot, reason in out.failures.items():
        if not (isinstance(slot, int | np.integer) and 0 <= slot < n and isinstance(reason, str)):
            raise ValueError(f"failure {slot!r}: {reason!r} is not a slot in [0, {n}) with a "
                             "reason")
    lost = set(out.lost)
    if not all(isinstance(s, int | np.integer) and 0 <= s < n for s in lost):
        raise ValueError(f"lost slots {sorted(map(repr, lost))} are not all in [0, {n})")
    return BatchAction(actions.astype(np.float64), predicted,
                       {int(k): v for k, v in out.failures.items()}, {int(s) for s in lost},
                       trace)


class _Accumulator:
    """The episode accumulator: each slot's facts while its batch runs (``add`` per step,
    ``fail``/``lose`` per slot), turned into :class:`EpisodeRecord` by ``records``."""

    def __init__(self, spec: TaskSpec, seeds: list[int], record: bool, obs: np.ndarray) -> None:
        n, t_max = len(seeds), spec.max_steps
        self.spec, self.seeds, self.record = spec, seeds, record
        self.live = np.ones(n, bool)
        self.lost: set[int] = set()
        self.failure: list[Failure | None] = [None] * n
        self.length = np.zeros(n, np.int64)
        self.ret, self.distance, self.progress = np.zeros(n), np.zeros(n), np.zeros(n)
        self.route_length = np.full(n, spec.route_length_m)
        self.clipped = np.zeros(n, np.int64)
        self.events: list[list[tuple[str, int]]] = [[] for _ in range(n)]
        self.faults: list[dict[int, str]] = [{} for _ in range(n)]
        self.goal = np.zeros(n, bool)
        self.has_goal = False
        self.terminated, self.truncated = np.zeros(n, bool), np.zeros(n, bool)
        self.rewards = np.zeros((n, t_max))
        self.predictions = np.full((n, t_max), np.nan)
        self.trace: dict[str, np.ndarray] = {}
        self.terms: PredictionTerms | None = None     # the agent's, checked at reset
        if record:
            self.obs_buf = np.zeros((n, t_max + 1, obs.shape[1]), np.float32)
            self.act_buf = np.zeros((n, t_max, spec.action_dim), np.float32)
            self.rew_buf = np.zeros((n, t_max), np.float32)
            self.ev_buf: dict[str, np.ndarray] = {}
            self.obs_buf[:, 0] = obs

    def fail(self, slot: int, reason: str, step: int, source: str = "agent") -> None:
        if self.live[slot]:
            self.failure[slot], self.live[slot] = Failure(reason, step, source), False

    def ended(self, was_live: np.ndarray) -> int:
        """Episodes that ended since ``was_live`` (lost ones end later, when they run again)."""
        ended = was_live & ~self.live
        if self.lost:
            ended[list(self.lost)] = False
        return int(np.count_nonzero(ended))

    def lose(self, slot: int) -> None:
        if self.live[slot]:
            self.lost.add(slot)
            self.live[slot] = False

    def add(self, t: int, step, actions: np.ndarray) -> None:
        # called once per step, often for one episode (generation): few numpy calls, and the
        # event loops only where something happened
        live, ev = self.live, step.events
        reward = np.where(live, step.reward, 0.0)
        self.length += live
        self.ret += reward
        self.rewards[:, t] = reward
        self.distance += np.where(live, ev.distance_m, 0.0)
        self.progress += np.where(live, ev.progress_m, 0.0)
        for kind, count in ((COLLISION, ev.collisions), *sorted(ev.infractions.items())):
            if not np.count_nonzero(count):
                continue
            for slot in np.flatnonzero(live & (np.asarray(count) > 0)):
                self.events[slot] += [(kind, t)] * int(count[slot])
                if kind == COLLISION and ev.fault is not None and ev.fault[slot]:
                    self.faults[slot][t] = str(ev.fault[slot])
        if ev.route_length_m is not None:
            self.route_length = np.where(live, ev.route_length_m, self.route_length)
        if ev.goal_reached is not None:
            self.has_goal = True
            self.goal |= live & ev.goal_reached
        self.terminated |= live & step.terminated
        self.truncated |= live & step.truncated
        if self.record:
            rows = slice(None) if np.count_nonzero(live) == len(live) else np.flatnonzero(live)
            self.obs_buf[rows, t + 1] = step.observation[rows]
            self.act_buf[rows, t] = actions[rows]
            self.rew_buf[rows, t] = step.reward[rows]
            for name, column, dtype in _event_columns(ev):
                buf = self.ev_buf.get(name)
                if buf is None:
                    buf = self.ev_buf[name] = np.zeros((len(live), self.spec.max_steps), dtype)
                buf[rows, t] = column[rows]             # cast to the column's dtype

    def records(self) -> dict[int, EpisodeRecord]:
        out = {}
        for k in range(len(self.seeds)):
            if k in self.lost:
                continue
            traj, T = None, int(self.length[k])
            if self.record and self.failure[k] is None:
                traj = Trajectory(self.obs_buf[k, :T + 1], self.act_buf[k, :T],
                                  self.rew_buf[k, :T], bool(self.terminated[k]),
                                  bool(self.truncated[k]),
                                  {name: col[k, :T] for name, col in self.ev_buf.items()})
            first = self.predictions[k, 0] if T else np.nan
            out[k] = EpisodeRecord(
                seed=self.seeds[k], length=T, ret=float(self.ret[k]),
                terminated=bool(self.terminated[k]), truncated=bool(self.truncated[k]),
                distance_m=float(self.distance[k]), progress_m=float(self.progress[k]),
                route_length_m=float(self.route_length[k]),
                goal_reached=bool(self.goal[k]) if self.has_goal else None,
                events=self.events[k], clipped_actions=int(self.clipped[k]),
                predicted_return=None if np.isnan(first) else float(first),
                failure=self.failure[k], trajectory=traj, rewards=self.rewards[k, :T].copy(),
                predictions=self.predictions[k, :T].copy(),
                trace={name: col[k, :T].copy() for name, col in self.trace.items()},
                prediction_terms=self.terms, faults=self.faults[k])
        return out


def _run_batch(spec: TaskSpec, agent: BatchAgent, seeds: list[int],
               options: list[dict[str, Any] | None], record: bool,
               on_done: Callable[[int], None], film: dict[int, int] | None = None,
               on_frame: Callable[[int, int, np.ndarray], None] | None = None,
               in_process: bool = False) -> tuple[dict[int, EpisodeRecord], set[int]]:
    """``film`` maps the slots to render to their episode index for ``on_frame``."""
    n = len(seeds)
    vec = make_vec(spec, n, in_process)

    def shoot(live: np.ndarray, t: int) -> None:
        for slot, k in (film or {}).items():
            image = vec.render(slot) if live[slot] else None
            if image is not None:
                on_frame(k, t, image)

    try:
        obs = vec.reset(seeds, options)
        low = vec.action_space.low.astype(np.float64)
        high = vec.action_space.high.astype(np.float64)
        b = _Accumulator(spec, seeds, record, obs)
        _reset_agent(b, agent)
        shoot(b.live, 0)
        on_done(b.ended(np.ones(n, bool)))
        observe = getattr(agent, "observe_batch", None)   # agents that track rewards (DT)
        truth = _privileged(agent, vec)
        for t in range(spec.max_steps):
            if not np.count_nonzero(b.live):
                break
            was_live = b.live.copy()
            if truth is not None:
                truth(vec.privileged_state())
            actions = _act(b, agent, obs, t)
            if actions is None:                           # the agent raised: all slots failed
                on_done(b.ended(was_live))
                break
            outside = (actions < low) | (actions > high)
            if outside.any():
                b.clipped += b.live & outside.any(axis=1)
            applied = np.minimum(np.maximum(actions, low), high)     # np.clip, fewer calls
            step = vec.step(applied)
            if observe is not None:
                observe(step.reward, b.live.copy())
            for slot, reason in step.failures.items():
                b.fail(slot, reason, t, "simulator")
            b.add(t, step, applied)
            shoot(b.live, t + 1)          # stepped and not failed (the end step included)
            b.live &= ~(step.terminated | step.truncated)
            obs = step.observation
            on_done(b.ended(was_live))
    finally:
        vec.close()
    return b.records(), b.lost


def _privileged(agent: BatchAgent, vec) -> Callable[[np.ndarray], None] | None:
    """The privileged autopilots' view of the simulator's truth: an oracle of this package
    (``privileged = True``, defined in :mod:`splt_bench.oracles`) on a task whose vector form
    reports ``privileged_state()`` gets it before each decision through ``see_privileged``.
    No other agent does, so a scored agent only ever sees its observations."""
    if getattr(agent, "privileged", False) is not True or not hasattr(vec, "privileged_state"):
        return None
    if not type(agent).__module__.startswith("splt_bench.oracles."):
        return None
    return agent.see_privileged


def _reset_agent(b: _Accumulator, agent: BatchAgent) -> None:
    """Reset the agent on the batch's seeds; its reported failures and lost slots end there."""
    try:
        reset = agent.reset_batch(b.spec, b.seeds) or {}
        for slot, reason in dict(reset).items():
            b.fail(int(slot), f"agent reset failed: {reason}", 0)
        for slot in getattr(agent, "lost_at_reset", ()):
            b.lose(int(slot))
        b.terms = prediction_terms(getattr(agent, "prediction_terms", None))
    except Exception as e:
        for slot in range(len(b.seeds)):
            b.fail(slot, f"agent reset failed: {describe_exception(e)}", 0)


def _act(b: _Accumulator, agent: BatchAgent, obs: np.ndarray, t: int) -> np.ndarray | None:
    """Step t's checked actions (zero where not live), or None when the agent itself raised."""
    try:
        out = check_batch_action(agent.act_batch(obs, b.live.copy()), len(b.seeds),
                                 b.spec.action_dim)
    except Exception as e:
        for slot in np.flatnonzero(b.live):
            b.fail(slot, f"agent raised {describe_exception(e)}", t)
        return None
    for slot in out.lost:
        b.lose(slot)
    for slot, reason in out.failures.items():
        b.fail(slot, reason, t)
    finite = np.isfinite(out.actions).all(axis=1)
    if not finite.all():
        for slot in np.flatnonzero(b.live & ~finite):
            b.fail(slot, f"agent returned a bad action: {nonfinite(out.actions[slot])}", t)
    if out.predicted_return is not None:
        p = out.predicted_return
        for slot in np.flatnonzero(b.live & np.isinf(p)):
            b.fail(slot, f"agent returned a bad predicted_return: {p[slot]}", t)
        b.predictions[:, t] = np.where(b.live, p, np.nan)
    for name, column in (out.trace or {}).items():
        for slot in np.flatnonzero(b.live & np.isinf(column)):
            b.fail(slot, f"agent returned a bad trace value {name}: {column[slot]}", t)
        if name not in b.trace:
            b.trace[name] = np.full(b.predictions.shape, np.nan)
        b.trace[name][:, t] = np.where(b.live, column, np.nan)
    return np.where(b.live[:, None], out.actions, 0.0)


def _event_columns(ev) -> list[tuple[str, np.ndarray, type]]:
    """(name, values, dtype of the recorded column) of each per-step event column."""
    columns = [("distance_m", ev.distance_m, np.float32), ("speed", ev.speed, np.float32),
               ("collision", ev.collisions, np.int32)]
    for kind, count in sorted(ev.infractions.items()):
        columns.append((f"infraction_{kind}", count, np.int32))
    return columns
