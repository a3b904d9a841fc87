"""Where fan-out work runs: ``local`` (processes on this machine) or ``ray[:ADDRESS]`` (Ray Core
tasks on a local Ray instance, or on the cluster at ADDRESS).

A work item is a module-level function applied to picklable arguments; it must depend on nothing
but them (seeds travel in the arguments), so the output never depends on the executor.
:func:`ordered_map` keeps at most ``in_flight`` items running and yields their results in
submission order, so a consumer writes its files in the same order everywhere. A worker that
finishes takes the next item at once, even while an earlier item still runs (up to
``LOOKAHEAD`` items per worker are started or finished ahead of the one yielded next), so one
long item (a TT cell of a sweep) does not leave the other workers idle.

Ray moves arguments and results between its processes with its own serialisation (pickle);
that is the cluster's internal transport between processes the user started, not a file the
suite reads. Every file the suite reads is still checked as before.
"""

from __future__ import annotations

import multiprocessing as mp
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from typing import Any

from splt_bench.core.errors import OptionsError, SpltBenchError

LOOKAHEAD = 4          # items per worker started or finished ahead of the next one yielded
_END = object()
RAY_HINT = "pip install 'splt-bench[ray]' (Ray Core, pinned)"


@dataclass(frozen=True)
class Executor:
    """``kind`` is ``local`` or ``ray``; ``address`` a Ray cluster (``None``: start a local
    instance, or join the one ``RAY_ADDRESS`` names)."""

    kind: str = "local"
    address: str | None = None

    @property
    def is_local(self) -> bool:
        return self.kind == "local"

    def __str__(self) -> str:
        return self.kind + (f":{self.address}" if self.address else "")


LOCAL = Executor()


def parse_executor(text: str | None) -> Executor:
    """``local``, ``ray`` or ``ray:ADDRESS`` (e.g. ``ray:auto``, ``ray:10.0.0.5:6379``)."""
    text = (text or "local").strip()
    if text == "local":
        return LOCAL
    if text == "ray":
        return Executor("ray")
    if text.startswith("ray:") and text[4:].strip():
        return Executor("ray", text[4:].strip())
    raise OptionsError(f"--executor = {text!r} should be local, ray or ray:ADDRESS")


def ordered_map(executor: Executor, fn: Callable[..., Any], items: Iterable[tuple],
                in_flight: int) -> Iterator[Any]:
    """``fn(*item)`` for each item, at most ``in_flight`` at once, yielded in item order.
    Local with ``in_flight <= 1`` runs in this process; local above that, in spawned processes."""
    if in_flight < 1:
        raise OptionsError(f"--workers = {in_flight} should be >= 1")
    if executor.is_local:
        if in_flight == 1:
            return (fn(*item) for item in items)
        return _pool_map(fn, items, in_flight)
    return _ray_map(executor, fn, items, in_flight)


def _pool_map(fn, items, in_flight: int) -> Iterator[Any]:
    # the pool runs ``in_flight`` items at once and gives a free worker the next queued one
    with mp.get_context("spawn").Pool(in_flight) as pool:
        yield from _window((pool.apply_async(fn, item) for item in items),
                           LOOKAHEAD * in_flight, lambda job: job.get())


def _window(jobs: Iterator[Any], ahead: int, get: Callable[[Any], Any]) -> Iterator[Any]:
    """Keep ``ahead`` jobs submitted; yield each result in submission order."""
    pending: deque = deque()
    for job in jobs:
        pending.append(job)
        if len(pending) >= ahead:
            yield get(pending.popleft())
    while pending:
        yield get(pending.popleft())


def ray_module():
    """The ``ray`` package, or one line saying how to install it."""
    try:
        import ray
    except ImportError:
        raise SpltBenchError(f"--executor ray needs Ray: {RAY_HINT}") from None
    return ray


def connect(executor: Executor):
    """Join (or start) the executor's Ray instance once per process; returns ``ray``."""
    ray = ray_module()
    if not ray.is_initialized():
        try:
            ray.init(address=executor.address, include_dashboard=False, log_to_driver=True,
                     logging_level="WARNING", configure_logging=True)
        except ConnectionError as e:
            raise SpltBenchError(f"--executor {executor}: cannot reach the Ray cluster "
                                 f"({str(e).splitlines()[0] if str(e) else type(e).__name__})"
                                 ) from None
    return ray


def _ray_map(executor: Executor, fn, items, in_flight: int) -> Iterator[Any]:
    """Ray runs whatever is submitted, so this loop keeps ``in_flight`` tasks running itself:
    it submits the next item whenever a task finishes, in any order, and yields in order."""
    ray = connect(executor)
    remote = ray.remote(num_cpus=1, max_retries=0)(fn)
    queue = iter(items)
    pending: deque = deque()            # submitted, in submission order, not yet yielded
    running: list = []                  # submitted and not known to be finished
    try:
        while True:
            while len(running) < in_flight and len(pending) < LOOKAHEAD * in_flight:
                item = next(queue, _END)
                if item is _END:
                    break
                ref = remote.remote(*item)
                pending.append(ref)
                running.append(ref)
            if not pending:
                return
            if pending[0] in running:
                _, running = ray.wait(running, num_returns=1)
                continue
            yield _ray_get(ray, pending.popleft())
    finally:                            # an error or an abandoned map stops the tasks left
        for ref in pending:
            ray.cancel(ref)


def _ray_get(ray, ref):
    """The task's value; where it raised one of ours, that error itself (one line)."""
    try:
        return ray.get(ref)
    except ray.exceptions.RayTaskError as e:
        if isinstance(getattr(e, "cause", None), SpltBenchError):
            raise e.cause from None
        raise
