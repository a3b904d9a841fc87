"""The batched NoCrash task: each slot's simulation runs in its own worker process.

libsumo allows one simulation per process, so :class:`NoCrashVec` steps ``num_envs`` worker
processes in lockstep over pipes (all step commands are sent before any reply is read, so the
workers run in parallel). Workers are kept in a per-process pool and reused by later vecs. A
worker that raises, dies or does not answer within ``WORKER_TIMEOUT_S`` fails its episode with
the reason (``StepBatch.failures``) and is replaced by a fresh one. :class:`NoCrashEnv` is the
single Gymnasium env (slot 0 of the vector form).

``NoCrashVec(spec, 1, in_process=True)`` runs its one simulation in the calling process instead
(the same requests, answered by the same code, without the pipes): dataset generation uses it,
one episode at a time, in processes of its own. A SUMO crash then ends the calling process,
so scoring, where an episode whose simulator dies is run again, keeps the worker processes.
"""

from __future__ import annotations

import atexit
import contextlib
import os
import subprocess
import sys
from collections.abc import Sequence
from multiprocessing.connection import Connection
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from splt_bench.core.errors import OptionsError
from splt_bench.tasks.base import StepBatch, StepBuilder, TaskEnv
from splt_bench.tasks.spec import TaskSpec

WORKER_TIMEOUT_S = 120.0
INFRACTIONS = ("red_light", "lane_invasion", "blocked")


def observation_space(spec: TaskSpec) -> gym.spaces.Box:
    p = spec.params
    r = p["sensing_range_m"]
    low = np.array([-np.pi, -np.inf, 0.0, 0.0, 0.0, 0.0], np.float32)
    high = np.array([np.pi, np.inf, np.inf, r, np.inf, r], np.float32)
    return gym.spaces.Box(low, high, dtype=np.float32)


def action_space(spec: TaskSpec) -> gym.spaces.Box:
    return gym.spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)


def route_of(spec: TaskSpec, seed: int, options: dict[str, Any] | None) -> int:
    """The route of an episode: ``options["route"]``, else the seed mod the route count."""
    from splt_bench.tasks.nocrash.town import load_town

    n = len(load_town(spec.params["town"]).routes)
    options = options or {}
    unknown = set(options) - {"route"}
    if unknown:
        raise OptionsError(f"{spec.id}: unknown reset option '{sorted(unknown)[0]}' "
                           "(known: route)")
    route = options.get("route", seed % n)
    if not isinstance(route, int | np.integer) or not 0 <= route < n:
        raise OptionsError(f"{spec.id}: reset option 'route' = {route!r} should be an "
                           f"integer in [0, {n})")
    return int(route)


def eval_options(spec: TaskSpec, seed: int) -> dict[str, Any]:
    """Evaluation seed i drives route i mod 25 (100 seeds = 25 routes x 4 runs)."""
    return {"route": route_of(spec, seed, None)}


def eval_route_length(spec: TaskSpec, seed: int) -> float:
    """The length of the route that evaluation seed ``seed`` drives (no simulator needed)."""
    from splt_bench.tasks.nocrash.town import load_town

    return load_town(spec.params["town"]).routes[route_of(spec, seed, None)].length_m


class _Simulation:
    """The worker's state: one simulation, rebuilt when the task changes; answers requests."""

    def __init__(self) -> None:
        self.sim = None

    def answer(self, msg: tuple) -> tuple:
        from splt_bench.tasks.nocrash.sim import NoCrashSim
        from splt_bench.tasks.registry import get_spec

        try:
            if msg[0] == "reset":
                _, task_id, options, seed, route = msg
                spec = get_spec(task_id).with_options(options)
                if self.sim is None or self.sim.spec != spec:
                    self.close()
                    self.sim = NoCrashSim(spec)
                obs = self.sim.reset(seed, route)
                return ("ok", obs, self.sim.route.length_m)
            if msg[0] == "step":
                return ("ok", self.sim.step(msg[1]))
            if msg[0] == "render":
                return ("ok", self.sim.frame())
            return ("error", f"unknown request {msg[0]!r}")
        except Exception as e:
            return ("error", f"{type(e).__name__}: {e}")

    def close(self) -> None:
        if self.sim is not None:
            self.sim.close()
            self.sim = None


def serve(inbox: Connection, outbox: Connection) -> None:
    """Worker loop: answer requests until "close" or the pipe closes."""
    state = _Simulation()
    while True:
        try:
            msg = inbox.recv()
        except EOFError:
            break
        if msg[0] == "close":
            break
        outbox.send(state.answer(msg))
    state.close()


class _InProcess:
    """The worker protocol answered in this process (libsumo: one simulation per process)."""

    def __init__(self) -> None:
        self.state, self.reply = _Simulation(), ("dead", "no request sent")

    def alive(self) -> bool:
        return True

    def send(self, *msg) -> None:
        self.reply = self.state.answer(msg)

    def receive(self, timeout: float) -> tuple:
        return self.reply

    def kill(self) -> None:
        self.state.close()


_LOCAL: list[_InProcess] = []     # this process's one in-process simulation, reused


class _Worker:
    """``python -m splt_bench.tasks.nocrash.vec IN OUT``: a fresh interpreter (never a fork of
    one that may hold a simulation, and never a re-import of the caller's main script)."""

    def __init__(self) -> None:
        down_r, down_w = os.pipe()
        up_r, up_w = os.pipe()
        self.process = subprocess.Popen(
            [sys.executable, "-m", "splt_bench.tasks.nocrash.vec", str(down_r), str(up_w)],
            pass_fds=(down_r, up_w), stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL)
        os.close(down_r)
        os.close(up_w)
        self.outbox = Connection(down_w, readable=False)
        self.inbox = Connection(up_r, writable=False)

    def alive(self) -> bool:
        return self.process.poll() is None

    def send(self, *msg) -> None:
        with contextlib.suppress(OSError):     # a dead worker: receive() reports it
            self.outbox.send(msg)

    def receive(self, timeout: float) -> tuple:
        """The reply, or ("dead", reason) when the worker died or hung."""
        try:
            if not self.inbox.poll(timeout):
                return ("dead", f"simulator worker hung (no reply in {timeout:.0f} s)")
            return self.inbox.recv()
        except (EOFError, OSError):
            return ("dead", f"simulator worker died (exit code {self.process.poll()})")

    def kill(self) -> None:
        if self.alive():
            self.process.kill()
        self.process.wait(5)
        self.outbox.close()
        self.inbox.close()


_POOL: list[_Worker] = []


def _take() -> _Worker:
    while _POOL:
        worker = _POOL.pop()
        if worker.alive():
            return worker
        worker.kill()
    return _Worker()


@atexit.register
def _shutdown() -> None:
    while _POOL:
        worker = _POOL.pop()
        worker.send("close")
        worker.kill()
    while _LOCAL:
        _LOCAL.pop().kill()


class NoCrashVec:
    """``num_envs`` NoCrash episodes in lockstep, one worker process each."""

    # the runner batches at most this many: more workers than cores still pays, because a
    # batched agent decides for all of them in one call (SPLT on 25 test-town episodes: 8 at
    # once 268 s, 25 at once 209 s, the same decisions; benchmarks/score-nocrash-splt-cap.json).
    # 25 runs a 100-episode table in 4 full waves.
    max_envs: ClassVar[int] = 25

    def __init__(self, spec: TaskSpec, num_envs: int, in_process: bool = False) -> None:
        if in_process and num_envs != 1:
            raise ValueError(f"an in-process NoCrash vec runs 1 simulation, not {num_envs}")
        self.spec, self.num_envs, self.in_process = spec, num_envs, in_process
        self.observation_space = observation_space(spec)
        self.action_space = action_space(spec)
        self.workers: list[_Worker | None] = [None] * num_envs
        self.done = np.ones(num_envs, bool)
        self.obs = np.zeros((num_envs, spec.obs_dim), np.float32)
        self.route_length = np.zeros(num_envs)
        self.failed: dict[int, str] = {}
        self.routes: list[int] = []

    def _worker(self, slot: int) -> _Worker:
        if self.workers[slot] is None:
            if self.in_process:
                _LOCAL[:] = _LOCAL or [_InProcess()]
                self.workers[slot] = _LOCAL[0]
            else:
                self.workers[slot] = _take()
        return self.workers[slot]

    def _fail(self, slot: int, reason: str, dead: bool) -> None:
        self.failed[slot], self.done[slot] = reason, True
        if dead:
            self.workers[slot].kill()
            self.workers[slot] = None

    def reset(self, seeds: Sequence[int],
              options: Sequence[dict[str, Any] | None] | None = None) -> np.ndarray:
        if len(seeds) != self.num_envs:
            raise ValueError(f"reset got {len(seeds)} seeds for {self.num_envs} slots")
        options = list(options) if options is not None else [None] * self.num_envs
        routes = [route_of(self.spec, int(s), o) for s, o in zip(seeds, options, strict=True)]
        self.failed, self.routes = {}, routes
        for slot, (seed, route) in enumerate(zip(seeds, routes, strict=True)):
            self._worker(slot).send("reset", self.spec.id, dict(self.spec.options), int(seed),
                                    route)
        for slot in range(self.num_envs):
            reply = self.workers[slot].receive(WORKER_TIMEOUT_S)
            if reply[0] == "ok":
                self.obs[slot], self.route_length[slot] = reply[1], reply[2]
                self.done[slot] = False
            else:
                self._fail(slot, f"simulator failed at reset: {reply[1]}", reply[0] == "dead")
        return self.obs.copy()

    def step(self, actions: np.ndarray) -> StepBatch:
        out = StepBuilder(self.num_envs, INFRACTIONS)
        failures: dict[int, str] = {}
        live = np.flatnonzero(~self.done)
        for slot in live:
            self.workers[slot].send("step", np.asarray(actions[slot], np.float64))
        for slot in live:
            reply = self.workers[slot].receive(WORKER_TIMEOUT_S)
            if reply[0] != "ok":
                self._fail(slot, f"simulator failed: {reply[1]}", reply[0] == "dead")
                failures[slot] = self.failed[slot]
                continue
            self.done[slot] = out.add(slot, reply[1], self.obs)
        for slot, reason in self.failed.items():
            failures.setdefault(slot, reason)
        return out.batch(self.obs, self.route_length.copy(),
                         {"route_length_m": self.route_length.copy()}, failures)

    def render(self, slot: int) -> np.ndarray | None:
        """Slot's top-down frame (None once its simulator has failed)."""
        worker = self.workers[slot]
        if worker is None or slot in self.failed:
            return None
        worker.send("render")
        reply = worker.receive(WORKER_TIMEOUT_S)
        return reply[1] if reply[0] == "ok" else None

    def describe(self, slot: int) -> dict[str, Any]:
        """Slot's route, for the single env's reset info."""
        from splt_bench.tasks.nocrash.town import load_town

        route = load_town(self.spec.params["town"]).routes[self.routes[slot]]
        return {"route": route.id, "route_length_m": route.length_m}

    def close(self) -> None:
        for slot, worker in enumerate(self.workers):
            if isinstance(worker, _InProcess):
                pass                      # kept for this process's next in-process vec
            elif worker is not None and worker.alive():
                _POOL.append(worker)
            elif worker is not None:
                worker.kill()
            self.workers[slot] = None


class NoCrashEnv(TaskEnv):
    """Single-episode Gymnasium form (its simulation runs in a worker process, as in the vector
    form). ``reset(seed=s, options={"route": k})``; without a route, route ``s mod 25``."""

    default_task = "nocrash-train-v1"
    make_vec = NoCrashVec


if __name__ == "__main__":
    serve(Connection(int(sys.argv[1]), writable=False), Connection(int(sys.argv[2]),
                                                                   readable=False))
