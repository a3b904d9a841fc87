"""MuJoCo control tasks: specs without a route, seeded rollouts, oracles, data, metrics."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch
from safetensors.torch import save_file

from splt_bench.core.errors import OptionsError, SpecError
from splt_bench.harness.metrics import derive_episode, summarize
from splt_bench.oracles import mujoco as oracle
from splt_bench.tasks import get_spec
from splt_bench.tasks.registry import make_vec
from splt_bench.tasks.spec import load_spec

TASKS = ("halfcheetah-v1", "hopper-v1", "hopper-v2", "walker2d-v1")


def fake_actors(root: Path, task: str, scale: dict[str, float]) -> None:
    """Actor files for the task's levels: small random ReLU nets (not trained oracles)."""
    spec = get_spec(task)
    gen = torch.Generator().manual_seed(0)
    for level, s in scale.items():
        net = oracle.Actor(spec.obs_dim, spec.action_dim, 32)
        state = {k: s * torch.randn(v.shape, generator=gen) for k, v in net.state_dict().items()}
        path = oracle.actor_path(spec, level, root)
        path.parent.mkdir(parents=True, exist_ok=True)
        save_file(state, str(path))


@pytest.fixture
def weights(tmp_path, monkeypatch):
    monkeypatch.setattr(oracle, "WEIGHTS", tmp_path / "oracles")
    oracle._actor.cache_clear()
    yield tmp_path / "oracles"
    oracle._actor.cache_clear()


@pytest.mark.parametrize("task", TASKS)
def test_control_specs_have_no_route_and_no_dial(task):
    spec = get_spec(task)
    assert spec.is_control and spec.dial is None and spec.route_length_m == 0.0
    assert len(spec.features) == spec.obs_dim
    assert spec.with_recipe("medium-expert").dataset.params["expert_share"] == 0.5
    with pytest.raises(OptionsError, match="unknown dataset recipe 'replay'"):
        spec.with_recipe("replay")


def test_a_control_spec_with_a_dial_is_refused(tmp_path):
    text = get_spec("hopper-v1").path.read_text() + (
        '\n[dial]\nname = "noise"\ndefault = 0.5\nmeaning = "x"\n')
    path = tmp_path / "hopper-v1.toml"
    path.write_text(text)
    with pytest.raises(SpecError, match="declares no \\[dial\\]"):
        load_spec(path)


def test_a_seeded_rollout_repeats_and_reports_forward_motion():
    spec = get_spec("halfcheetah-v1")
    runs = []
    for _ in range(2):
        vec = make_vec(spec, 2)
        obs = [vec.reset([5, 6])]
        for t in range(20):
            batch = vec.step(np.full((2, spec.action_dim), 0.5 * np.sin(t)))
            obs.append(batch.observation)
        vec.close()
        runs.append(np.stack(obs))
    np.testing.assert_array_equal(runs[0], runs[1])
    assert not np.array_equal(runs[0][:, 0], runs[0][:, 1])       # seeds differ
    assert batch.events.progress_m.tolist() == [0.0, 0.0]         # no route
    assert (batch.events.distance_m >= 0).all() and batch.events.collisions.sum() == 0


def test_the_normalised_score_is_d4rls_on_a_hand_built_episode():
    spec = get_spec("hopper-v1")
    raw = {"seed": 0, "length": 1000, "reward_sum": 3234.3, "terminated": False,
           "truncated": True, "km": 1.0, "progress_m": 0.0, "route_length_m": 0.0,
           "goal_reached": None, "events": [], "clipped_actions": 0, "predicted_return": None,
           "prediction": None, "trace": {}, "failure": None}
    top = derive_episode(raw, spec)
    assert top["normalized_score"] == pytest.approx(100.0)
    bottom = derive_episode({**raw, "reward_sum": -20.272305}, spec)
    assert bottom["normalized_score"] == pytest.approx(0.0, abs=1e-9)
    summary = summarize([{**raw, **top}, {**raw, **bottom}])
    assert summary["normalized_score"]["mean"] == pytest.approx(50.0)
    assert "normalized_score" not in derive_episode(raw, get_spec("brake-or-go-v1"))


def test_the_oracle_refuses_a_bad_actor_file_in_one_line(weights):
    spec = get_spec("hopper-v1")
    path = oracle.actor_path(spec, "medium")
    path.parent.mkdir(parents=True)
    path.write_bytes(b"not safetensors")
    with pytest.raises(SpecError, match="cannot read the oracle's actor") as e:
        oracle.autopilot(spec)
    assert "\n" not in str(e.value)
    save_file({"mu.weight": torch.zeros(3, 8)}, str(path))
    oracle._actor.cache_clear()
    with pytest.raises(SpecError, match="not a SAC actor"):
        oracle.autopilot(spec)


def test_a_medium_expert_dataset_mixes_both_oracles_and_records_them(weights, tmp_path):
    from splt_bench.data import load
    from splt_bench.data.generate import generate

    fake_actors(weights, "hopper-v1", {"medium": 0.3, "expert": 1.0})
    out = tmp_path / "me"
    manifest = generate("hopper-v1", 600, 0, out, episodes_per_shard=8, progress=False,
                        recipe="medium-expert")
    assert manifest["dataset_id"] == "hopper-v1/medium-expert-v1"
    assert "--recipe medium-expert" in manifest["command"]
    assert set(manifest["generator"]["oracle_weights"]) == {"medium", "expert"}
    assert {"random_return", "expert_return"} <= set(manifest["reference"])
    oracles = set(load(out).episode_table.column("oracle").to_pylist())
    assert oracles == {"sac-medium", "sac-expert"}
    assert "## Reference returns" in (out / "README.md").read_text()
    again = generate("hopper-v1", 600, 0, tmp_path / "again", episodes_per_shard=8,
                     progress=False, recipe="medium-expert")
    assert again["shards"] == manifest["shards"]

    # scored with the dataset named, a run lands in that dataset's own table, control columns
    from splt_bench.harness.leaderboard import publish
    from splt_bench.harness.score import provenance, score

    score("hopper-v1", "autopilot:level=expert", 2, out=tmp_path / "res" / "ap.json",
          progress=False, overrides=provenance(None, out, None))
    tables = publish([tmp_path / "res"], tmp_path / "board")
    assert list(tables) == ["hopper-v1.medium-expert-v1"]
    table = (tmp_path / "board" / "tables" / "hopper-v1.medium-expert-v1.md").read_text()
    header = next(line for line in table.splitlines() if line.startswith("| Agent"))
    assert "Normalised score" in header and "Driving score" not in header
    assert "paper" not in table.split(header)[1]      # no paper number for an autopilot row


def test_an_exported_sb3_actor_acts_as_sb3_does(tmp_path):
    pytest.importorskip("stable_baselines3")
    import gymnasium as gym
    from stable_baselines3 import SAC

    from splt_bench.oracles.sac import actor_tensors

    model = SAC("MlpPolicy", gym.make("Hopper-v5"), seed=0, device="cpu")
    path = tmp_path / "actor.safetensors"
    save_file(actor_tensors(model), str(path))
    actor = oracle.load_actor(path, 11, 3)
    obs = np.random.default_rng(0).normal(size=(5, 11)).astype(np.float32)
    ours = actor(torch.as_tensor(obs)).detach().numpy()
    theirs = np.stack([model.predict(o, deterministic=True)[0] for o in obs])
    np.testing.assert_allclose(ours, theirs, atol=1e-6)


def test_a_resumed_oracle_run_equals_an_uninterrupted_one(tmp_path):
    pytest.importorskip("stable_baselines3")
    from safetensors.torch import load_file

    from splt_bench.oracles.sac import train_sac

    kw = dict(eval_every=150, learning_starts=100, log=lambda m: None)
    whole = train_sac("Hopper-v5", 3, 300, tmp_path / "a", **kw)
    train_sac("Hopper-v5", 3, 150, tmp_path / "b", **kw)
    resumed = train_sac("Hopper-v5", 3, 300, tmp_path / "b", resume=True, **kw)
    assert [p["eval_return"] for p in whole] == [p["eval_return"] for p in resumed]
    a, b = load_file(str(tmp_path / "a" / "actor-300.safetensors")), load_file(
        str(tmp_path / "b" / "actor-300.safetensors"))
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert json.loads((tmp_path / "b" / "curve.json").read_text())["curve"][-1]["steps"] == 300


def test_train_oracle_refuses_a_driving_task_in_one_line():
    from typer.testing import CliRunner

    from splt_bench.cli import app

    result = CliRunner().invoke(app, ["train-oracle", "brake-or-go-v1"])
    assert result.exit_code == 2
    assert "brake-or-go-v1 is not one" in result.output


def test_a_damaged_oracle_state_is_refused_in_one_line(tmp_path):
    pytest.importorskip("stable_baselines3")
    from splt_bench.core.errors import SpltBenchError
    from splt_bench.oracles.sac import train_sac

    state = tmp_path / "run" / "state"
    state.mkdir(parents=True)
    (state / "meta.json").write_text('{"curve": []}')
    with pytest.raises(SpltBenchError, match="not a resumable SAC state") as e:
        train_sac("Hopper-v5", 0, 10, tmp_path / "run", resume=True, log=lambda m: None)
    assert "\n" not in str(e.value)


# Shard 0's content sha256 by the CPU's vendor and torch's CPU capability: MuJoCo data is the
# same bytes on one kind of CPU, not across kinds (README, "Same bytes on which machines").
# PUBLISHED: the published manifest's content, made on Intel AVX-512 machines. AMD: measured on
# a 2-core AMD EPYC with AVX2 (2026-12-17; halfcheetah only, hopper-v2's data came later) and on
# one with AVX-512 (Zen 5, 2026-12-24), whose halfcheetah shard is the AVX2 machine's.
PUBLISHED = "the published manifest's content"
SHARD0 = {"halfcheetah-v1/medium-v1": {
    "GenuineIntel:AVX512": PUBLISHED,
    "AuthenticAMD:AVX2": "049e15fe0af985185f34a37e8636107c9201dddbb764972db7055ade83df5c23",
    "AuthenticAMD:AVX512": "049e15fe0af985185f34a37e8636107c9201dddbb764972db7055ade83df5c23"},
    "hopper-v2/medium-v1": {
    "GenuineIntel:AVX512": PUBLISHED,
    "AuthenticAMD:AVX512": "0ea1f8c58eebd696fd16a227045685b49f111fe5acd778e4b351b98ca288b854"}}


@pytest.mark.parametrize("dataset", sorted(SHARD0))
def test_a_published_control_shard_regenerates(tmp_path, dataset):
    """Shard 0 of a published control dataset regenerates from the committed oracle: the
    published content on the publishing kind of CPU, the recorded content on the others."""
    import torch

    from splt_bench.core.resources import datasets_dir
    from splt_bench.core.versions import machine_facts
    from splt_bench.data.generate import GenerateConfig, _write_shard, generate_shard

    kind = f"{machine_facts().get('cpu_vendor')}:{torch.backends.cpu.get_cpu_capability()}"
    if kind not in SHARD0[dataset]:
        pytest.skip(f"no recorded {dataset} shard for a {kind} CPU")

    published = json.loads((datasets_dir() / dataset / "manifest.json").read_text())
    g = published["generator"]
    config = GenerateConfig(g["task_id"], g["steps"], g["seed"], g["episodes_per_shard"])
    assert config.identity() == g          # same recipe, spec and oracle weights
    records, params = generate_shard(config, 0)
    shard = _write_shard(tmp_path, config, 0, records, params)
    expected = SHARD0[dataset][kind]
    if expected == PUBLISHED:
        expected = published["shards"][0]["content_sha256"]
    assert shard["content_sha256"] == expected


def test_tune_agents_ranks_control_agents_by_return():
    from splt_bench.harness.tune import tune_agents

    # the committed expert oracle runs forward; a zero action does not move the cheetah
    agents = ["constant:action=0,0,0,0,0,0", "autopilot:level=expert"]
    report = tune_agents("halfcheetah-v1", agents, episodes=2)
    zero, expert = report["rows"]
    assert report["ranked_by"] == "return" and report["best_row"] == 1
    assert expert["return"] > zero["return"] + 1000
    assert expert["normalized_score"] > zero["normalized_score"]
    assert zero["return_ci95"][0] <= zero["return"] <= zero["return_ci95"][1]
