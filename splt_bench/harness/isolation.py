"""User agents in a worker process: a hang, an exit or a crash fails one episode, not the run.

``splt-bench score`` runs ``module:factory`` and checkpoint agents in a child process (its own
session, so Ctrl-C reaches only the harness) behind :class:`IsolatedAgent`, a
:class:`~splt_bench.core.agents.BatchAgent` proxy. The harness waits for each answer with a deadline
that it enforces itself, so a step that keeps the GIL, hangs in ``__array__`` or never returns
is killed all the same; ``sys.exit``, ``os._exit``, a segfault or the memory limit end the worker.

Who pays for a dead worker: for a one-episode-at-a-time agent the worker says which episode slot
it is calling into before each call, so that episode fails with the reason and the other episodes
of the batch are *lost* (run again from reset in a fresh worker, see :mod:`splt_bench.rollout`).
A batched agent is one object acting for all its episodes: a hang or a crash fails every live
episode. Its deadline is ``step_timeout x live episodes`` per call.

Messages are length-prefixed frames of JSON plus raw array bytes, never pickles: the harness does
not run anything the agent's process sends. Only plain numeric arrays are accepted back.
"""

from __future__ import annotations

import atexit
import contextlib
import dataclasses
import json
import os
import resource
import select
import signal
import struct
import subprocess
import sys
import time
from typing import Any

import numpy as np

from splt_bench.agents.loader import LoadedAgent, is_user_agent, parse_agent
from splt_bench.agents.loader import load_agent as build_agent
from splt_bench.core.agents import (
    BatchAction,
    PerEpisodeAgents,
    PredictionTerms,
    describe_exception,
)
from splt_bench.core.errors import SpltBenchError
from splt_bench.core.memory import keep_freed_memory
from splt_bench.tasks.spec import TaskSpec

LOAD_GRACE_S = 60.0     # loading may take this much beyond --step-timeout (torch, a checkpoint)
MAX_FRAME = 1 << 30
_DTYPES = {"<f8", "<f4", "|b1", "<i8", "<i4"}
_LIVE: set[subprocess.Popen] = set()


class WorkerGone(Exception):
    """The worker died, hung past its deadline or broke the protocol."""


# -- framing ------------------------------------------------------------------------------------

def encode(msg: dict[str, Any]) -> bytes:
    blobs: list[bytes] = []
    offset = 0

    def conv(v: Any) -> Any:
        nonlocal offset
        if isinstance(v, np.ndarray):
            data = np.ascontiguousarray(v).tobytes()
            ref = {"__array__": [v.dtype.str, list(v.shape), offset, len(data)]}
            blobs.append(data)
            offset += len(data)
            return ref
        if isinstance(v, dict):
            return {str(k): conv(x) for k, x in v.items()}
        if isinstance(v, list | tuple):
            return [conv(x) for x in v]
        return v

    header = json.dumps(conv(msg), allow_nan=True).encode()
    body = struct.pack(">I", len(header)) + header + b"".join(blobs)
    return struct.pack(">Q", len(body)) + body


def decode(body: bytes) -> dict[str, Any]:
    (n,) = struct.unpack(">I", body[:4])
    header, blob = json.loads(body[4:4 + n]), body[4 + n:]

    def conv(v: Any) -> Any:
        if isinstance(v, dict):
            if set(v) == {"__array__"}:
                dtype, shape, offset, size = v["__array__"]
                if dtype not in _DTYPES or offset + size > len(blob):
                    raise ValueError(f"array of dtype {dtype!r} is not accepted")
                arr = np.frombuffer(blob[offset:offset + size], np.dtype(dtype))
                return arr.reshape([int(s) for s in shape]).copy()
            return {k: conv(x) for k, x in v.items()}
        if isinstance(v, list):
            return [conv(x) for x in v]
        return v

    out = conv(header)
    if not isinstance(out, dict):
        raise ValueError("a message is not an object")
    return out


def _write(fd: int, msg: dict[str, Any]) -> None:
    data = memoryview(encode(msg))
    while data:
        data = data[os.write(fd, data):]


def _read_exact(fd: int, n: int, deadline: float | None) -> bytes:
    parts, got = [], 0
    while got < n:
        if deadline is not None:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([fd], [], [], left)[0]:
                raise TimeoutError
        chunk = os.read(fd, min(n - got, 1 << 20))
        if not chunk:
            raise EOFError
        parts.append(chunk)
        got += len(chunk)
    return b"".join(parts)


def _read(fd: int, deadline: float | None) -> dict[str, Any]:
    (n,) = struct.unpack(">Q", _read_exact(fd, 8, deadline))
    if n > MAX_FRAME:
        raise ValueError(f"a message of {n} bytes")
    return decode(_read_exact(fd, n, deadline))


# -- the harness side ---------------------------------------------------------------------------

def _kill_all() -> None:
    for proc in list(_LIVE):
        proc.kill()


atexit.register(_kill_all)


def default_memory_limit_gb() -> float:
    pages, size = os.sysconf("SC_PHYS_PAGES"), os.sysconf("SC_PAGE_SIZE")
    return round(0.75 * pages * size / 2**30, 1)


class _Worker:
    def __init__(self, text: str, spec: TaskSpec, memory_gb: float, threads: int,
                 load_timeout: float) -> None:
        r_in, w_in = os.pipe()      # harness -> worker
        r_out, w_out = os.pipe()    # worker -> harness
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "splt_bench.harness.isolation", str(r_in), str(w_out)],
            pass_fds=(r_in, w_out), start_new_session=True, stdin=subprocess.DEVNULL)
        os.close(r_in)
        os.close(w_out)
        self.tx, self.rx = w_in, r_out
        _LIVE.add(self.proc)
        self.meta = self.call({"op": "load", "text": text, "task": spec.id, "threads": threads,
                               "memory_gb": memory_gb, "sys_path": list(sys.path)},
                              load_timeout)[0]

    def call(self, msg: dict[str, Any], timeout: float | None, per_slot: float | None = None
             ) -> tuple[dict[str, Any], int | None]:
        """Send one request; return (reply, last slot announced). A slot frame moves the deadline
        to ``per_slot`` seconds from then."""
        slot: int | None = None
        try:
            _write(self.tx, msg)
            deadline = None if timeout is None else time.monotonic() + timeout
            while True:
                reply = _read(self.rx, deadline)
                if "slot" in reply and len(reply) == 1:
                    slot = int(reply["slot"])
                    if per_slot is not None:
                        deadline = time.monotonic() + per_slot
                    continue
                if "error" in reply:
                    raise WorkerError(str(reply["error"])[:300], slot)
                return reply, slot
        except WorkerError:
            raise
        except TimeoutError:
            self.kill()
            waited = timeout if per_slot is None else per_slot
            raise WorkerGone(f"agent timed out: no answer in {waited:g} s") from None
        except (EOFError, BrokenPipeError, OSError):
            raise WorkerGone(self._death()) from None
        except (ValueError, KeyError, TypeError, struct.error) as e:
            self.kill()
            raise WorkerGone(f"agent worker sent an invalid message ({e})") from None
        finally:
            self.last_slot = slot

    def _death(self) -> str:
        try:
            code = self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.kill()
            return "agent worker stopped answering"
        self.close()
        if code < 0:
            name = signal.Signals(-code).name
            return f"agent worker killed by {name}"
        return f"agent worker exited with code {code}"

    def kill(self) -> None:
        self.proc.kill()
        self.proc.wait()
        self.close()

    def close(self) -> None:
        _LIVE.discard(self.proc)
        for fd in (self.tx, self.rx):
            with contextlib.suppress(OSError):
                os.close(fd)
        self.tx = self.rx = -1


class WorkerError(Exception):
    """The agent raised inside the worker (the worker is still fine)."""

    def __init__(self, message: str, slot: int | None) -> None:
        super().__init__(message)
        self.slot = slot


class IsolatedAgent:
    """A :class:`~splt_bench.core.agents.BatchAgent` whose agent lives in a worker process."""

    batched = True

    def __init__(self, text: str, spec: TaskSpec, step_timeout: float,
                 memory_gb: float | None = None, threads: int = 1) -> None:
        self.text, self.spec, self.step_timeout = text, spec, step_timeout
        self.memory_gb = memory_gb or default_memory_limit_gb()
        self.threads = threads
        self.worker: _Worker | None = self._start()
        self.meta = self.worker.meta["meta"]
        self.per_episode = bool(self.worker.meta["per_episode"])
        self.lost_at_reset: set[int] = set()
        self.pending: list[dict[str, Any]] = []
        self.n = 0
        self.prediction_terms: Any = None   # as the worker's agent declares it (checked later)

    def _start(self) -> _Worker:
        from splt_bench.core.errors import AgentSpecError

        try:
            return _Worker(self.text, self.spec, self.memory_gb, self.threads,
                           LOAD_GRACE_S + self.step_timeout)
        except WorkerError as e:
            raise AgentSpecError(str(e)) from None
        except WorkerGone as e:
            raise AgentSpecError(f"agent '{self.text}': could not be loaded ({e})") from None

    def _gone(self, reason: str, slot: int | None, live: list[int]) -> tuple[dict[int, str],
                                                                              set[int]]:
        """Failures and lost slots after the worker went away while serving ``live``."""
        self.worker = None
        if self.per_episode and slot is not None and slot in live:
            return {slot: reason}, {s for s in live if s != slot}
        return dict.fromkeys(live, reason), set()

    def reset_batch(self, task: TaskSpec, seeds) -> dict[int, str]:
        self.n, self.pending, self.lost_at_reset = len(seeds), [], set()
        if self.worker is None:
            self.worker = self._start()
        try:
            reply, _ = self.worker.call({"op": "reset", "seeds": [int(s) for s in seeds]},
                                        self.step_timeout * max(1, len(seeds)),
                                        self.step_timeout if self.per_episode else None)
        except WorkerError as e:
            return dict.fromkeys(range(self.n), str(e))
        except WorkerGone as e:
            failures, self.lost_at_reset = self._gone(str(e), self.worker.last_slot if
                                                      self.worker else None,
                                                      list(range(self.n)))
            return failures
        self.prediction_terms = reply.get("prediction_terms")
        return {int(k): str(v) for k, v in dict(reply.get("failures", {})).items()}

    def observe_batch(self, rewards: np.ndarray, live: np.ndarray) -> None:
        if self.worker is not None and self.worker.meta["observe"]:
            self.pending.append({"rewards": np.asarray(rewards, np.float64),
                                 "live": np.asarray(live, bool)})

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        live_slots = [int(s) for s in np.flatnonzero(live)]
        blank = np.zeros((self.n, self.spec.action_dim))
        if self.worker is None:
            return BatchAction(blank, failures=dict.fromkeys(live_slots, "agent worker is gone"))
        worker = self.worker
        msg = {"op": "act", "obs": np.asarray(observations, np.float64),
               "live": np.asarray(live, bool), "observe": self.pending}
        self.pending = []
        try:
            reply, _ = worker.call(msg, self.step_timeout * max(1, len(live_slots)),
                                   self.step_timeout if self.per_episode else None)
            actions = np.asarray(reply["actions"], np.float64)
            predicted = reply.get("predicted")
            trace = reply.get("trace")
            failures = {int(k): str(v)[:300] for k, v in dict(reply.get("failures", {})).items()}
        except WorkerError as e:
            return BatchAction(blank, failures=dict.fromkeys(live_slots, f"agent raised {e}"))
        except WorkerGone as e:
            failures, lost = self._gone(str(e), worker.last_slot, live_slots)
            return BatchAction(blank, failures=failures, lost=lost)
        return BatchAction(actions, None if predicted is None else np.asarray(predicted,
                                                                                 np.float64),
                           failures, trace=trace)

    def close(self) -> None:
        if self.worker is not None:
            self.worker.kill()
            self.worker = None


# -- the worker side ----------------------------------------------------------------------------

def serve(rx: int, tx: int) -> None:
    keep_freed_memory()              # the agent's large tensors reuse freed memory
    agent: Any = None
    spec: TaskSpec | None = None
    while True:
        try:
            msg = _read(rx, None)
        except EOFError:
            return
        try:
            op = msg["op"]
            if op == "load":
                agent, spec, reply = _load(msg, tx)
            elif op == "reset":
                reply = {"failures": agent.reset_batch(spec, msg["seeds"]) or {},
                         "prediction_terms": _terms(getattr(agent, "prediction_terms", None))}
            elif op == "act":
                for obs in msg["observe"]:
                    agent.observe_batch(obs["rewards"], obs["live"])
                out = agent.act_batch(msg["obs"], msg["live"])
                predicted = out.predicted_return
                reply = {"actions": np.asarray(out.actions, np.float64),
                         "predicted": None if predicted is None else np.asarray(predicted,
                                                                                np.float64),
                         "failures": {str(k): v for k, v in out.failures.items()},
                         "trace": None if out.trace is None else {
                             str(k): np.asarray(v, np.float64) for k, v in out.trace.items()}}
            else:
                reply = {"error": f"unknown request {op!r}"}
        except SpltBenchError as e:
            reply = {"error": str(e)}
        except (Exception, SystemExit) as e:
            reply = {"error": describe_exception(e)}
        _write(tx, reply)


def _terms(terms: Any) -> Any:
    """Prediction terms as plain data for the pipe (checked on the harness's side)."""
    if isinstance(terms, PredictionTerms):
        return dataclasses.asdict(terms)
    if isinstance(terms, dict):
        plain = (bool, int, float, type(None))
        return {str(k)[:40]: v.item() if isinstance(v, np.generic) else v if isinstance(
            v, plain) else repr(v)[:50] for k, v in list(terms.items())[:8]}
    return None if terms is None else repr(terms)[:100]


def load_agent(text: str, spec: TaskSpec, step_timeout: float = 30.0, isolate: bool = True,
               memory_gb: float | None = None, threads: int = 1) -> LoadedAgent:
    """The harness's agent loader: built-ins in this process; user agents (checkpoints,
    factories) in a worker process unless ``isolate`` is False. Agent strings are parsed and
    checked here first, so a bad one fails with its one-line error before a worker starts."""
    if not isolate or not is_user_agent(text):
        return build_agent(text, spec)
    parse_agent(text)
    agent = IsolatedAgent(text, spec, step_timeout, memory_gb, threads)
    m = agent.meta
    return LoadedAgent(agent, text, m["source"], m["name"], m["params"], m["label"],
                       m["config"], m["dataset"], m["training_seed"])


def _load(msg: dict[str, Any], tx: int) -> tuple[Any, TaskSpec, dict[str, Any]]:
    from splt_bench.tasks.registry import get_spec

    limit = int(float(msg["memory_gb"]) * 2**30)
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    threads = int(msg["threads"])
    os.environ.setdefault("OMP_NUM_THREADS", str(threads))
    sys.path[:0] = [p for p in msg["sys_path"] if isinstance(p, str) and p not in sys.path]
    spec = get_spec(msg["task"])
    loaded = build_agent(msg["text"], spec)
    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(threads)
    agent = loaded.agent
    if isinstance(agent, PerEpisodeAgents):
        agent.before = lambda slot: _write(tx, {"slot": int(slot)})
    meta = {"spec": loaded.spec, "source": loaded.source, "name": loaded.name,
            "params": loaded.params, "label": loaded.label, "config": loaded.config,
            "dataset": loaded.dataset, "training_seed": loaded.training_seed}
    return agent, spec, {"meta": meta, "per_episode": isinstance(agent, PerEpisodeAgents),
                         "observe": callable(getattr(agent, "observe_batch", None))}


if __name__ == "__main__":
    serve(int(sys.argv[1]), int(sys.argv[2]))
