"""Where fan-out work runs: ``local`` (processes on this machine) or ``ray[:ADDRESS]`` (Ray Core
tasks on a local Ray instance, or on the cluster at ADDRESS).

A work item is a module-level function applied to picklable arguments; it must depend on nothing
but them (seeds travel in the arguments), so the output never depends on the executor.
:func:`ordered_map` keeps at most ``in_flight`` items running and yields their results in
submission order, so a consumer writes its files in the same order everywhere.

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
    with mp.get_context("spawn").Pool(in_flight) as pool:
        yield from _window((pool.apply_async(fn, item) for item in items), in_flight,
                           lambda job: job.get())


def _window(jobs: Iterator[Any], in_flight: int, get: Callable[[Any], Any]) -> Iterator[Any]:
    """Keep ``in_flight`` jobs submitted; yield each result in submission order."""
    pending: deque = deque()
    for job in jobs:
        pending.append(job)
        if len(pending) >= in_flight:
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
    ray = connect(executor)
    remote = ray.remote(num_cpus=1, max_retries=0)(fn)
    yield from _window((remote.remote(*item) for item in items), in_flight,
                       lambda ref: _ray_get(ray, ref))


def _ray_get(ray, ref):
    """The task's value; where it raised one of ours, that error itself (one line)."""
    try:
        return ray.get(ref)
    except ray.exceptions.RayTaskError as e:
        if isinstance(getattr(e, "cause", None), SpltBenchError):
            raise e.cause from None
        raise
