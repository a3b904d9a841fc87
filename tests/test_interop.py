"""Interop: JSON-safe env registration, Minari export, d3rlpy datasets and agents, TorchScript
agents, and third-party readers of the shards as they are."""

import json
from types import SimpleNamespace

import gymnasium as gym
import numpy as np
import pytest
import torch

import splt_bench  # noqa: F401  (registers the envs)
from splt_bench.agents.loader import is_user_agent
from splt_bench.core.errors import OptionsError
from splt_bench.data import load
from splt_bench.harness.score import score
from splt_bench.interop.d3rlpy import mdp_arrays
from splt_bench.interop.minari import env_spec
from splt_bench.tasks import list_tasks


@pytest.mark.parametrize("task", [s.id for s in list_tasks()])
def test_registered_envs_have_json_kwargs_and_recover_their_task(task):
    spec = next(s for s in list_tasks() if s.id == task)
    registered = gym.spec(spec.gym_id)
    assert json.loads(registered.to_json())["kwargs"] == {"task": task}
    env = gym.make(gym.envs.registration.EnvSpec.from_json(registered.to_json()))
    assert env.unwrapped.task.id == task          # the test town stays the test town
    env.close()


def test_env_spec_carries_the_datasets_task_options():
    fake = SimpleNamespace(task_id="nocrash-test-v1",
                           manifest={"generator": {"task_options": {"driver_imperfection": 1.0}}})
    spec = env_spec(fake)
    env = gym.make(gym.envs.registration.EnvSpec.from_json(spec.to_json()))
    assert env.unwrapped.task.id == "nocrash-test-v1"
    assert env.unwrapped.task.dial_value == 1.0
    env.close()


def test_mdp_arrays_keep_every_transition(small_dataset):
    ds = load(small_dataset)
    a = mdp_arrays(ds)
    term, trunc = ds.column("terminated"), ds.column("truncated")
    rows = len(term)
    assert trunc.sum() > 0 and term.sum() > 0         # both kinds of ending in the data
    assert len(a["observations"]) == rows + trunc.sum()
    assert a["timeouts"].sum() == trunc.sum() and a["terminals"].sum() == term.sum()
    # each padding row holds the truncated episode's final observation, with no reward
    pad = np.flatnonzero(a["timeouts"])
    last = np.flatnonzero(trunc)
    np.testing.assert_array_equal(a["observations"][pad], ds.column("next_observation")[last])
    assert (a["rewards"][pad] == 0).all()
    kept = np.ones(len(a["observations"]), bool)
    kept[pad] = False
    np.testing.assert_array_equal(a["observations"][kept], ds.column("observation"))


def test_d3rlpy_dataset_has_as_many_transitions_as_rows(small_dataset):
    pytest.importorskip("d3rlpy")
    from splt_bench.interop.d3rlpy import to_mdp_dataset

    ds = load(small_dataset)
    mdp = to_mdp_dataset(ds)
    assert mdp.transition_count == len(ds.column("reward"))
    assert len(mdp.episodes) == len(ds.episodes())


def test_minari_export_round_trip(small_dataset, tmp_path):
    minari = pytest.importorskip("minari")
    from splt_bench.interop.minari import export_minari

    ds = load(small_dataset)
    folder = export_minari(ds, "splt-bench/toy/small-v1", root=tmp_path)
    assert folder == tmp_path / "splt-bench/toy/small-v1"
    monkey = pytest.MonkeyPatch()
    monkey.setenv("MINARI_DATASETS_PATH", str(tmp_path))
    try:
        exported = minari.load_dataset("splt-bench/toy/small-v1")
        episodes = ds.episodes()
        assert exported.total_episodes == len(episodes)
        assert exported.total_steps == sum(len(e.rewards) for e in episodes)
        first = next(exported.iterate_episodes([0]))
        np.testing.assert_allclose(first.observations, episodes[0].observations)
        np.testing.assert_allclose(first.rewards, episodes[0].rewards)
        assert bool(first.terminations[-1]) == episodes[0].terminated
        env = exported.recover_environment()
        assert env.unwrapped.task.id == "brake-or-go-v1"
        env.close()
    finally:
        monkey.undo()
    with pytest.raises(OptionsError, match="already there"):
        export_minari(ds, "splt-bench/toy/small-v1", root=tmp_path)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".splt-bench-export")]


class _Brake(torch.nn.Module):
    def forward(self, obs: torch.Tensor) -> torch.Tensor:       # (N, 4) -> (N, 1)
        gap = obs[:, 2:3] - obs[:, 0:1]
        return torch.where(gap < 15.0, -torch.ones_like(gap), torch.ones_like(gap) * 0.3)


def test_torchscript_policy_scores_in_the_worker(tmp_path):
    path = tmp_path / "policy.pt"
    torch.jit.save(torch.jit.script(_Brake()), str(path))
    agent = f"torchscript:path={path}"
    assert is_user_agent(agent) and is_user_agent("d3rlpy:path=x.d3")
    results = score("brake-or-go-v1", agent, 4, progress=False)
    assert results["agent"]["source"] == "factory" and len(results["episodes"]) == 4
    assert results["summary"]["failures"]["count"] == 0
    with pytest.raises(Exception, match="no such TorchScript file"):
        score("brake-or-go-v1", f"torchscript:path={tmp_path / 'missing.pt'}", 1,
              progress=False)


@pytest.mark.slow
def test_d3rlpy_bc_trains_and_scores_through_the_adapter(small_dataset, tmp_path):
    d3rlpy = pytest.importorskip("d3rlpy")
    from splt_bench.interop.d3rlpy import to_mdp_dataset

    bc = d3rlpy.algos.BCConfig(batch_size=64).create(device=False)
    bc.fit(to_mdp_dataset(load(small_dataset)), n_steps=300, n_steps_per_epoch=300,
           show_progress=False, save_interval=10**6, experiment_name="bc",
           logger_adapter=d3rlpy.logging.NoopAdapterFactory())
    path = tmp_path / "bc.d3"
    bc.save(str(path))
    results = score("brake-or-go-v1", f"d3rlpy:path={path}", 5, progress=False)
    assert results["summary"]["failures"]["count"] == 0 and len(results["episodes"]) == 5


def test_third_party_readers_read_the_shards_as_they_are(small_dataset):
    import pyarrow.dataset as pads

    table = pads.dataset(str(small_dataset / "data"), format="parquet").to_table()
    assert table.num_rows == len(load(small_dataset).column("reward"))
    for name in ("polars", "duckdb"):
        pytest.importorskip(name)
    import duckdb
    import polars as pl

    frame = pl.read_parquet(str(small_dataset / "data" / "*.parquet"))
    assert frame.height == table.num_rows
    count = duckdb.sql(f"select count(*) from '{small_dataset}/data/*.parquet'").fetchall()[0][0]
    assert count == table.num_rows


def test_every_task_describes_its_features_and_episode_ends():
    for spec in list_tasks():
        assert all(f.meaning for f in spec.features), spec.id
        assert set(spec.episode_end) == {"terminated", "truncated"}, spec.id


def test_generated_folders_carry_a_card_that_names_every_column(small_dataset):
    import pyarrow.parquet as pq

    card = (small_dataset / "README.md").read_text()
    assert card.startswith("---\nconfigs:\n") and "path: data/train-*.parquet" in card
    ds = load(small_dataset)
    columns = pq.read_schema(small_dataset / ds.manifest["shards"][0]["path"]).names
    for name in columns + ds.episode_table.column_names:
        row = next(line for line in card.splitlines() if line.startswith(f"| `{name}` |"))
        assert not row.endswith("|  |"), row                 # a meaning for every column
    for feature in ds_spec(ds).features:
        assert feature.meaning in card
    assert "README.md" not in json.dumps(ds.manifest)      # not part of the published bytes


def ds_spec(ds):
    from splt_bench.tasks import get_spec

    return get_spec(ds.task_id)


def test_new_task_versions_put_feature_names_in_the_parquet_schema(toy_spec):
    from splt_bench.data import describe, schema

    n = 3
    columns = {"episode_id": np.zeros(n, int), "step": np.arange(n),
               "observation": np.zeros((n, 4)), "action": np.zeros((n, 1)),
               "reward": np.zeros(n), "terminated": np.zeros(n, bool),
               "truncated": np.zeros(n, bool), "next_observation": np.zeros((n, 4))}
    table = schema.transitions_table(columns, {}, describe.field_metadata(toy_spec))
    meta = table.schema.field("observation").metadata
    names = [f["name"] for f in json.loads(meta[b"features"])]
    assert names == [f.name for f in toy_spec.features]
    assert table.schema.field("reward").metadata[b"meaning"]


def test_hugging_face_datasets_reads_the_folder_with_its_splits(small_dataset, tmp_path):
    datasets = pytest.importorskip("datasets")
    if not hasattr(datasets, "load_dataset"):          # the repo's datasets/ folder, not HF's
        pytest.skip("Hugging Face datasets is not installed")
    train = datasets.load_dataset(str(small_dataset), split="train", cache_dir=str(tmp_path))
    assert train.num_rows == len(load(small_dataset).column("reward"))
    episodes = datasets.load_dataset(str(small_dataset), "episodes", split="train",
                                     cache_dir=str(tmp_path))
    assert episodes.num_rows == len(load(small_dataset).episodes())
