"""The executor changes where work runs, never what it produces: a toy dataset generated, and an
agent scored, by local processes and by Ray tasks on a local Ray instance, byte for byte."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from splt_bench.core.errors import OptionsError
from splt_bench.core.executor import LOCAL, Executor, ordered_map, parse_executor
from splt_bench.data import load
from splt_bench.data.generate import generate
from splt_bench.harness.score import score

TOY = "brake-or-go-v1"
RAY = Executor("ray")
ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def ray_instance():
    """One local Ray instance of two CPUs for the module (the executor joins it)."""
    import ray

    ray.init(num_cpus=2, include_dashboard=False, logging_level="WARNING")
    yield ray
    ray.shutdown()


def test_parse_executor():
    assert parse_executor(None) == LOCAL and parse_executor("local") == LOCAL
    assert parse_executor("ray") == Executor("ray")
    assert parse_executor("ray:10.0.0.5:6379") == Executor("ray", "10.0.0.5:6379")
    for bad in ("ray:", "dask", "Local"):
        with pytest.raises(OptionsError, match="--executor"):
            parse_executor(bad)


def test_ordered_map_keeps_order_locally():
    items = [(f"ray:host{i}",) for i in range(7)]
    got = list(ordered_map(LOCAL, parse_executor, items, 3))
    assert [e.address for e in got] == [f"host{i}" for i in range(7)]


def _item(folder: str, name: str, wait_for: int) -> object:
    """A work item: marks ``name`` done; or (``wait_for`` > 0) waits up to 60 s for that many
    other items' marks and returns how many it saw."""
    import time

    marks = Path(folder)
    if not wait_for:
        (marks / name).write_text(name)
        return name
    deadline = time.monotonic() + 60
    while len(list(marks.iterdir())) < wait_for and time.monotonic() < deadline:
        time.sleep(0.05)
    return len(list(marks.iterdir()))


@pytest.mark.parametrize("executor", [LOCAL, RAY], ids=["local", "ray"])
def test_a_long_item_does_not_hold_up_the_other_workers(tmp_path, request, executor):
    """With two workers, the second runs the three items after a long first one while that one
    still runs (it waits for their marks); results still come back in submission order."""
    if executor == RAY:
        import sys

        from ray import cloudpickle

        request.getfixturevalue("ray_instance")
        # Ray's workers cannot import this test module: send its functions by value
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
    items = [(str(tmp_path), "long", 3)] + [(str(tmp_path), n, 0) for n in "abc"]
    assert list(ordered_map(executor, _item, items, 2)) == [3, "a", "b", "c"]


def _shards(path):
    manifest = json.loads((path / "manifest.json").read_text())
    return manifest, [s["sha256"] for s in manifest["shards"]]


def test_generate_and_score_are_the_same_on_ray(tmp_path, ray_instance):
    local, remote = tmp_path / "local", tmp_path / "ray"
    generate(TOY, 2000, 7, local, workers=2, episodes_per_shard=12, progress=False)
    generate(TOY, 2000, 7, remote, workers=2, episodes_per_shard=12, progress=False,
             executor=RAY)
    (m_local, s_local), (m_ray, s_ray) = _shards(local), _shards(remote)
    assert len(s_local) >= 4 and s_local == s_ray
    assert m_local == m_ray                         # the manifest too (it names no executor)
    assert load(remote).sha256 == load(local).sha256

    agent = str(ROOT / "leaderboard/checkpoints/brake-or-go-v1/bc-toy-s0")   # a committed BC
    # 9 seeds in 3 chunks of 3: in this process (batches of 3), 3 local processes, 3 Ray tasks
    here = score(TOY, agent, episodes=9, progress=False, batch_size=3)
    procs = score(TOY, agent, episodes=9, progress=False, workers=3)
    tasks = score(TOY, agent, episodes=9, progress=False, workers=3, executor=RAY)
    assert [e["seed"] for e in tasks["episodes"]] == list(range(9))
    assert here["episodes"] == procs["episodes"] == tasks["episodes"]
    assert procs["summary"] == tasks["summary"]
    # a batched network's float32 sums depend on the batch's size, so one batch of 9 may differ
    # in the last digits (here about 1e-8 of the return), never more
    one = score(TOY, agent, episodes=9, progress=False)
    assert [e["return"] for e in one["episodes"]] == pytest.approx(
        [e["return"] for e in tasks["episodes"]], rel=1e-6)


def test_a_worker_error_comes_back_as_one_line(ray_instance):
    with pytest.raises(OptionsError, match="--executor = 'nope'"):
        list(ordered_map(RAY, parse_executor, [("ray",), ("nope",)], 2))


def test_fan_out_refuses_what_it_cannot_send(tmp_path):
    with pytest.raises(OptionsError, match="--video"):
        score(TOY, "random", episodes=2, out=tmp_path / "r.json", progress=False, workers=2,
              video=1)
    with pytest.raises(OptionsError, match="--workers"):
        score(TOY, "random", episodes=2, progress=False, workers=0)
