"""THE episode runner: dataset generation and scoring both run episodes through here.

Episodes run in batches on a :class:`~splt_bench.tasks.vector.VecTask`. The runner checks every
action (shape, finiteness; out-of-space actions are clipped and counted), turns an agent or
simulator failure into a failed episode with its reason, accumulates the per-episode sums the
metrics need, and optionally records full trajectories for the dataset writer.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from splt_bench.harness.agents import BatchAgent, describe_exception
from splt_bench.tasks.registry import make_vec, max_envs
from splt_bench.tasks.spec import TaskSpec


@dataclass
class Trajectory:
    observations: np.ndarray        # (T + 1, obs_dim) float32: reset obs through final obs
    actions: np.ndarray             # (T, action_dim) float32, as applied (after clipping)
    rewards: np.ndarray             # (T,) float32
    terminated: bool
    truncated: bool
    events: dict[str, np.ndarray]   # per-step event columns, (T,)


@dataclass
class EpisodeRecord:
    """Raw sums of one episode; :mod:`splt_bench.harness.metrics` derives the metrics."""

    seed: int
    length: int
    ret: float
    terminated: bool
    truncated: bool
    distance_m: float
    progress_m: float
    collisions: int
    infractions: dict[str, int]
    goal_reached: bool | None
    clipped_actions: int
    predicted_return: float | None
    failure: str | None
    trajectory: Trajectory | None = None
    extras: dict[str, Any] = field(default_factory=dict)


def run_episodes(spec: TaskSpec, agent: BatchAgent, seeds: Sequence[int],
                 options: Sequence[dict[str, Any] | None] | None = None, *,
                 batch_size: int = 1024, record: bool = False,
                 on_done: Callable[[int], None] | None = None) -> list[EpisodeRecord]:
    """Run one episode per seed (in order) and return their records in the same order.

    ``options[k]`` is passed to the reset of episode k. ``on_done(n)`` is called whenever
    ``n`` more episodes have ended (progress bars).
    """
    options = list(options) if options is not None else [None] * len(seeds)
    cap = max_envs(spec)
    batch_size = min(batch_size, cap) if cap else batch_size
    records: list[EpisodeRecord] = []
    for start in range(0, len(seeds), batch_size):
        chunk = [int(s) for s in seeds[start:start + batch_size]]
        records += _run_batch(spec, agent, chunk, options[start:start + batch_size], record,
                              on_done or (lambda n: None))
    return records


def _run_batch(spec: TaskSpec, agent: BatchAgent, seeds: list[int],
               options: list[dict[str, Any] | None], record: bool,
               on_done: Callable[[int], None]) -> list[EpisodeRecord]:
    n, t_max = len(seeds), spec.max_steps
    vec = make_vec(spec.id, n)
    try:
        obs = vec.reset(seeds, options)
        low, high = vec.action_space.low.astype(np.float64), vec.action_space.high.astype(
            np.float64)
        failure: list[str | None] = [None] * n
        try:
            for slot, reason in (agent.reset_batch(spec, seeds) or {}).items():
                failure[slot] = reason
        except Exception as e:
            failure = [f"agent reset failed: {describe_exception(e)}"] * n
        live = np.array([f is None for f in failure])
        on_done(int((~live).sum()))
        length = np.zeros(n, np.int64)
        ret, distance, progress = np.zeros(n), np.zeros(n), np.zeros(n)
        collisions, clipped = np.zeros(n, np.int64), np.zeros(n, np.int64)
        infractions: dict[str, np.ndarray] = {}
        goal = np.zeros(n, bool)
        has_goal = False
        route_length: np.ndarray | None = None
        terminated, truncated = np.zeros(n, bool), np.zeros(n, bool)
        predicted = np.full(n, np.nan)
        if record:
            obs_buf = np.zeros((n, t_max + 1, obs.shape[1]), np.float32)
            act_buf = np.zeros((n, t_max, spec.action_dim), np.float32)
            rew_buf = np.zeros((n, t_max), np.float32)
            ev_buf: dict[str, np.ndarray] = {}
            obs_buf[:, 0] = obs
        observe = getattr(agent, "observe_batch", None)   # agents that track rewards (DT)
        for t in range(t_max):
            if not live.any():
                break
            was_live = live.copy()
            try:
                out = agent.act_batch(obs, live.copy())
                actions = np.asarray(out.actions, np.float64)
                if actions.shape != (n, spec.action_dim):
                    raise ValueError(f"batched agent returned actions of shape {actions.shape}, "
                                     f"expected {(n, spec.action_dim)}")
            except Exception as e:
                for slot in np.flatnonzero(live):
                    failure[slot] = f"agent raised {describe_exception(e)} at step {t}"
                on_done(int(live.sum()))
                live[:] = False
                break
            for slot, reason in out.failures.items():
                if live[slot]:
                    failure[slot], live[slot] = f"{reason} at step {t}", False
            bad = live & ~np.all(np.isfinite(actions), axis=1)
            for slot in np.flatnonzero(bad):
                failure[slot] = (f"agent returned a bad action: action is not finite: "
                                 f"{actions[slot].tolist()} at step {t}")
            live &= ~bad
            if t == 0 and out.predicted_return is not None:
                predicted = np.asarray(out.predicted_return, np.float64).copy()
            actions = np.where(live[:, None], actions, 0.0)
            outside = np.any((actions < low) | (actions > high), axis=1)
            clipped += live & outside
            actions = np.clip(actions, low, high)
            step = vec.step(actions)
            if observe is not None:
                observe(step.reward, live.copy())
            for slot, reason in step.failures.items():
                if live[slot]:
                    failure[slot], live[slot] = f"{reason} at step {t}", False
            ev = step.events
            length += live
            ret += np.where(live, step.reward, 0.0)
            distance += np.where(live, ev.distance_m, 0.0)
            progress += np.where(live, ev.progress_m, 0.0)
            collisions += np.where(live, ev.collisions, 0)
            for kind, count in ev.infractions.items():
                infractions.setdefault(kind, np.zeros(n, np.int64))
                infractions[kind] += np.where(live, count, 0)
            if ev.route_length_m is not None:
                route_length = ev.route_length_m
            if ev.goal_reached is not None:
                has_goal = True
                goal |= live & ev.goal_reached
            terminated |= live & step.terminated
            truncated |= live & step.truncated
            if record:
                rows = np.flatnonzero(live)
                obs_buf[rows, t + 1] = step.observation[rows]
                act_buf[rows, t] = actions[rows]
                rew_buf[rows, t] = step.reward[rows]
                for name, column in _event_columns(ev).items():
                    ev_buf.setdefault(name, np.zeros((n, t_max), column.dtype))
                    ev_buf[name][rows, t] = column[rows]
            live &= ~(step.terminated | step.truncated)
            on_done(int((was_live & ~live).sum()))
            obs = step.observation
    finally:
        vec.close()

    records = []
    for k in range(n):
        traj = None
        if record and failure[k] is None:
            T = int(length[k])
            traj = Trajectory(obs_buf[k, :T + 1], act_buf[k, :T], rew_buf[k, :T],
                              bool(terminated[k]), bool(truncated[k]),
                              {name: col[k, :T] for name, col in ev_buf.items()})
        records.append(EpisodeRecord(
            seed=seeds[k], length=int(length[k]), ret=float(ret[k]),
            terminated=bool(terminated[k]), truncated=bool(truncated[k]),
            distance_m=float(distance[k]), progress_m=float(progress[k]),
            collisions=int(collisions[k]),
            infractions={kind: int(c[k]) for kind, c in sorted(infractions.items())},
            goal_reached=bool(goal[k]) if has_goal else None,
            clipped_actions=int(clipped[k]),
            predicted_return=None if np.isnan(predicted[k]) else float(predicted[k]),
            failure=failure[k], trajectory=traj,
            extras={} if route_length is None else {"route_length_m": float(route_length[k])}))
    return records


def _event_columns(ev) -> dict[str, np.ndarray]:
    columns = {"distance_m": ev.distance_m.astype(np.float32),
               "speed": ev.speed.astype(np.float32),
               "collision": ev.collisions.astype(np.int32)}
    for kind, count in sorted(ev.infractions.items()):
        columns[f"infraction_{kind}"] = count.astype(np.int32)
    return columns
