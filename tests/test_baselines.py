import dataclasses

import pytest
import torch

from splt_bench.agents.policy import dt_target
from splt_bench.core.errors import DatasetError
from splt_bench.core.io import sha256_file
from splt_bench.core.resources import datasets_dir
from splt_bench.data import load
from splt_bench.data.reference import write
from splt_bench.harness.isolation import load_agent
from splt_bench.harness.score import score
from splt_bench.models import checkpoint
from splt_bench.models.config import TrainConfig
from splt_bench.models.iql import expectile_loss
from splt_bench.models.recipes import model_config
from splt_bench.models.train import train

TINY = {"bc": dict(n_layer=1, n_head=2, n_embd=32), "dt": dict(n_layer=1, n_head=2, n_embd=32),
        "iql": dict(hidden=32, layers=2), "splt": dict(n_layer=1, n_head=2, n_embd=32),
        "tt": dict(n_layer=1, n_head=2, n_embd=32, n_bins=20)}


def tiny(kind, dataset):
    torch.manual_seed(0)
    cfg = model_config(kind, dataset.task_id, 4, 1, TINY[kind])
    model = checkpoint.build(kind, dataclasses.asdict(cfg), kind)
    if kind == "tt":
        model.fit_discretiser(dataset.windows(cfg.window, cfg.gamma))
    else:
        model.norm.set(dataset.stats(cfg.gamma))
    return model, cfg


@pytest.fixture(scope="module")
def checkpoints(small_dataset, tmp_path_factory):
    """A briefly trained tiny checkpoint of every model kind."""
    dataset = load(small_dataset)
    root = tmp_path_factory.mktemp("ckpts")
    write(small_dataset, dataset.dataset_id, dataset.sha256, dataset.task_id)   # DT(e)'s target
    made = {}
    for kind in TINY:
        model, cfg = tiny(kind, dataset)
        meta = {"task_id": dataset.task_id, "training_seed": 0, "dataset_max_return": 99.0,
                "dataset": {"id": dataset.dataset_id, "manifest_sha256": dataset.sha256,
                            "path": str(small_dataset)}}
        made[kind] = (train(model, kind, dataset.windows(cfg.window, cfg.gamma),
                            TrainConfig(updates=60, batch_size=64, lr=3e-3, warmup=5,
                                        checkpoint_every=1000), root / kind, meta,
                            progress=False), root / kind)
    return made


@pytest.mark.parametrize("kind", ["bc", "dt", "tt", "iql"])
def test_short_training_lowers_the_loss(checkpoints, kind):
    history = checkpoints[kind][0]["loss_history"]
    assert history[-1]["loss"] < history[0]["loss"]


def test_iql_expectile_loss_closed_form():
    diff = torch.tensor([-1.0, 2.0])
    assert expectile_loss(diff, 0.7).item() == pytest.approx((0.3 * 1 + 0.7 * 4) / 2)
    assert expectile_loss(diff, 0.5).item() == pytest.approx(0.5 * (1 + 4) / 2)


def test_dt_target_modes(tmp_path):
    published = datasets_dir() / "brake-or-go-v1" / "idm-mix-v1"
    dataset = {"id": "brake-or-go-v1/idm-mix-v1",
               "manifest_sha256": sha256_file(published / "manifest.json")}
    meta = {"dataset_max_return": 99.5, "dataset": dataset}
    assert dt_target("max", meta)[0] == 99.5
    assert dt_target(0.85, meta)[0] == pytest.approx(0.85 * 99.5)
    expert, rule = dt_target("expert", meta)
    assert "best data controller" in rule
    # the recorded expert return is the expert's mean return on the dataset task's tuning seeds
    tuned = score("brake-or-go-v1", "autopilot:z_p=0.4", 100, split="tune", progress=False)
    assert tuned["eval_seeds"] == list(range(1000, 1100))            # tuning, not eval, seeds
    assert expert == pytest.approx(tuned["summary"]["return"]["mean"], rel=1e-12)
    with pytest.raises(ValueError, match="target = 'best' should be"):
        dt_target("best", meta)
    # another dataset (another manifest) has no recorded expert return until it is measured
    other = {"id": "brake-or-go-v1/idm-mix-v1", "manifest_sha256": "0" * 64,
             "path": str(tmp_path)}
    with pytest.raises(DatasetError, match="no recorded expert return"):
        dt_target("expert", {**meta, "dataset": other})
    write(tmp_path, other["id"], other["manifest_sha256"], "brake-or-go-v1")
    assert dt_target("expert", {**meta, "dataset": other})[0] == expert


def test_dt_reports_its_target_and_follows_the_rewards(checkpoints):
    folder = checkpoints["dt"][1]
    results = score("brake-or-go-v1", f"{folder}:target=0.5", 3, progress=False)
    assert results["agent"]["config"]["agent"]["target_return"] == pytest.approx(49.5)
    assert all(e["predicted_return"] == pytest.approx(49.5) for e in results["episodes"])
    # its return-to-go is the target less the rewards so far: predicted - realised is the same
    # at every decision, target - episode return, on undiscounted terms to the episode's end
    assert results["prediction_terms"] == {"discount": 1.0, "horizon": None, "bootstrap": False}
    eps = results["episodes"]
    gap = sum(e["length"] * (49.5 - e["reward_sum"]) for e in eps) / sum(e["length"] for e in eps)
    assert results["summary"]["optimism_gap"]["mean"] == pytest.approx(gap)
    assert all(e["trace"]["target"]["mean"] == pytest.approx(e["prediction"]["predicted_mean"])
               for e in eps)


def test_tt_traces_its_beams(checkpoints):
    results = score("brake-or-go-v1", f"{checkpoints['tt'][1]}:beam_width=8", 3, progress=False)
    assert results["prediction_terms"]["bootstrap"] is True
    for e in results["episodes"]:
        t = e["trace"]
        assert t["beam_value"]["mean"] == pytest.approx(e["prediction"]["predicted_mean"])
        assert t["beam_spread"]["mean"] >= 0.0


AGENTS = ["autopilot", "autopilot:z_p=0.4:noise=0.1", "random", "constant:action=-0.5",
          "splt", "splt:planner=mean", "bc", "dt", "dt:target=expert", "iql",
          "tt:beam_width=8", "tt:aggressive=true:beam_width=8:horizon=2"]


@pytest.mark.parametrize("spec", AGENTS)
def test_every_agent_type_loads_acts_in_space_and_survives_reset(checkpoints, toy_spec, spec):
    kind, _, options = spec.partition(":")
    if kind in checkpoints:
        spec = str(checkpoints[kind][1]) + (f":{options}" if options else "")
    loaded = load_agent(spec, toy_spec)
    first = score("brake-or-go-v1", loaded, 4, progress=False)
    again = score("brake-or-go-v1", loaded, 4, progress=False)        # same agent, new reset
    for results in (first, again):
        assert all(e["failure"] is None for e in results["episodes"])
        assert results["summary"]["clipped_actions"] == 0             # inside the action space
    assert [e["return"] for e in first["episodes"]] == [e["return"] for e in again["episodes"]]


def test_tune_picks_the_best_target_on_tuning_seeds(checkpoints, monkeypatch):
    from splt_bench.harness import tune

    splits, real = [], tune.score

    def spy(*args, **kwargs):
        splits.append(kwargs.get("split"))
        return real(*args, **kwargs)

    monkeypatch.setattr(tune, "score", spy)
    folder = str(checkpoints["dt"][1])
    table = tune.tune_dt_target("brake-or-go-v1", folder, fractions=(0.2, 1.0), episodes=5)
    assert splits == ["tune", "tune"] and table["seeds"] == "tune"
    assert [r["fraction"] for r in table["rows"]] == [0.2, 1.0]
    assert [r["target_return"] for r in table["rows"]] == pytest.approx([0.2 * 99.0, 99.0])
    best = max(table["rows"], key=lambda r: (r["return"], -r["fraction"]))
    assert table["best_fraction"] == best["fraction"]
    direct = score("brake-or-go-v1", f"{folder}:target=1.0", 5, split="tune", progress=False)
    assert table["rows"][1]["return"] == direct["summary"]["return"]["mean"]


def test_tune_agents_compares_on_tuning_seeds_and_ties_go_to_the_baseline():
    from splt_bench.harness.tune import tune_agents

    # going at full speed through a stochastic brake event crashes; the autopilot brakes
    report = tune_agents("brake-or-go-v1", ["constant:action=1.0", "autopilot", "autopilot"],
                         episodes=20)
    rows = report["rows"]
    assert report["seeds"] == "tune" and [r["agent"] for r in rows] == [
        "constant:action=1.0", "autopilot", "autopilot"]
    assert rows[0]["crashed_pct"] > 0 and rows[1]["success_rate"] > rows[0]["success_rate"]
    assert rows[1] == rows[2] and report["best_row"] == 1
    direct = score("brake-or-go-v1", "autopilot", 20, split="tune", progress=False)
    assert rows[1]["success_rate"] == direct["summary"]["success_rate"]["mean"]
    evaluation = score("brake-or-go-v1", "autopilot", 20, progress=False)
    assert [e["seed"] for e in direct["episodes"]] != [e["seed"] for e in evaluation["episodes"]]
