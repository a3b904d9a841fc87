import json
import math
import shutil

import pytest
import torch

from splt_bench.agents.splt_search import SPLTAgent, aggregate, candidate_grid, plan, select
from splt_bench.core.errors import AgentSpecError, SpltBenchError
from splt_bench.data import load
from splt_bench.harness.score import score
from splt_bench.models import checkpoint
from splt_bench.models.config import TrainConfig
from splt_bench.models.latents import enumerate_latents, kl_to_uniform_bits, pair_indices
from splt_bench.models.recipes import fit
from splt_bench.models.splt import SPLT, SPLTConfig
from splt_bench.models.train import train

TINY = dict(n_layer=1, n_head=2, n_embd=32)


def index_of(onehot):
    c = onehot.shape[-1]
    digits = onehot.argmax(-1)
    return sum(int(d) * c ** (len(digits) - 1 - k) for k, d in enumerate(digits))


def test_latent_enumeration_matches_the_selection_reshape():
    w_of, pi_of = pair_indices(2, 3, 2)
    z_w, z_pi = enumerate_latents(2, 2)[w_of], enumerate_latents(3, 2)[pi_of]
    assert z_w.shape == (32, 2, 2) and z_pi.shape == (32, 3, 2)
    assert [index_of(z) for z in enumerate_latents(3, 2)] == list(range(8))
    total = torch.tensor([10.0 * index_of(w) + index_of(p) for w, p in zip(z_w, z_pi)])
    grid = candidate_grid(total.repeat(3), 3, 4, 8)          # 3 episodes
    for j in range(4):
        for i in range(8):
            assert grid[1, j, i] == 10 * j + i


def test_max_min_picks_the_robust_policy():
    # R[j (world), i (policy)]: policy 0 wins big in world 0 and crashes in world 1
    returns = torch.tensor([[[90.0, 60.0, 50.0], [-50.0, 55.0, 52.0]]])
    best, value = select(returns, "min")
    assert best.item() == 1 and value.item() == 55.0
    best, value = select(returns, "max")
    assert best.item() == 0 and value.item() == 90.0
    assert select(returns, "mean")[0].item() == 1
    assert aggregate(returns, "cvar:0.5").tolist() == [[-50.0, 55.0, 50.0]]


def test_kl_matches_its_closed_form():
    logits = torch.randn(7, 3, 2)
    p = logits.softmax(-1)
    entropy_bits = -(p * p.log2()).sum(-1)
    expected = (math.log2(2) - entropy_bits).sum(-1).mean()
    assert kl_to_uniform_bits(logits).item() == pytest.approx(expected.item(), rel=1e-5)
    q = p[..., 1]
    reference = (q * q.log2() + (1 - q) * (1 - q).log2() + 1).sum(-1).mean()   # the ref's form
    assert kl_to_uniform_bits(logits).item() == pytest.approx(reference.item(), rel=1e-5)
    assert kl_to_uniform_bits(torch.zeros(4, 2, 3)).item() == pytest.approx(0.0, abs=1e-6)


def test_cached_planner_equals_naive():
    torch.manual_seed(0)
    model = SPLT(SPLTConfig(**TINY)).eval()
    obs, act = torch.randn(3, 5, 4) * 5, torch.randn(3, 4, 1)
    for k, h in [(5, 5), (1, 3), (3, 1)]:
        a1, _, R1, _ = plan(model, obs[:, -k:], act[:, 5 - k:][:, : k - 1], h, cached=True)
        a2, _, R2, _ = plan(model, obs[:, -k:], act[:, 5 - k:][:, : k - 1], h, cached=False)
        torch.testing.assert_close(R1, R2, atol=1e-4, rtol=1e-5)
        torch.testing.assert_close(a1, a2, atol=1e-5, rtol=1e-5)


def test_bench_planner_reports_latency_ratios_and_training_throughput():
    from splt_bench.bench import bench_planner

    figures = bench_planner(repeats=1, train_updates=1, warmup=0, batch=4)
    for prefix in ("", "paper_", "batch100_", "h10_"):
        cached, naive = figures[f"{prefix}cached_ms"], figures[f"{prefix}naive_ms"]
        assert cached > 0 and naive > 0
        assert figures[f"{prefix}ratio"] == pytest.approx(naive / cached, rel=0.05, abs=0.01)
    assert figures["train_samples_per_s_fp32"] > 0 and figures["train_samples_per_s_bf16"] > 0
    assert figures["train_dropout_masks"] == "lane-blocks"     # the cpu recipe's, as trained


def test_learning_rate_schedule_is_applied():
    cfg = TrainConfig(updates=100, lr=1e-3, warmup=10, schedule="cosine", min_lr_frac=0.1)
    assert cfg.lr_at(0) == pytest.approx(1e-4) and cfg.lr_at(9) == pytest.approx(1e-3)
    assert cfg.lr_at(99) == pytest.approx(1e-4, rel=0.01)
    assert TrainConfig(lr=1e-4).lr_at(5000) == 1e-4


def tiny_model(dataset):
    torch.manual_seed(0)
    model = SPLT(SPLTConfig(**TINY))
    model.norm.set(dataset.stats())
    return model


def test_short_training_lowers_the_loss_and_round_trips(small_dataset, tmp_path, monkeypatch):
    dataset = load(small_dataset)
    model = tiny_model(dataset)
    cfg = TrainConfig(updates=80, batch_size=64, lr=3e-3, warmup=5, schedule="cosine",
                      checkpoint_every=1000)
    used, step = [], torch.optim.AdamW.step

    def spy(self, *args, **kwargs):        # the learning rate each optimiser step really used
        used.append(self.param_groups[0]["lr"])
        return step(self, *args, **kwargs)

    monkeypatch.setattr(torch.optim.AdamW, "step", spy)
    meta = train(model, "splt", dataset.windows(10), cfg, tmp_path / "ckpt",
                 {"training_seed": 0}, progress=False)
    history = meta["loss_history"]
    assert history[-1]["loss"] < 0.7 * history[0]["loss"]
    assert len(used) == 80 and used[0] == pytest.approx(3e-3 / 5)    # warmup, then cosine
    assert used[50] == pytest.approx(cfg.lr_at(50)) and used[79] < used[50] < used[5]
    assert history[1]["lr"] == used[50]
    loaded, config, _ = checkpoint.load(tmp_path / "ckpt")
    assert config["kind"] == "splt" and config["train"]["updates"] == 80
    obs, act = torch.randn(2, 5, 4) * 5, torch.randn(2, 4, 1)
    torch.testing.assert_close(plan(model.eval(), obs, act, 5)[2], plan(loaded, obs, act, 5)[2])


def test_rerunning_a_finished_run_keeps_it_and_other_settings_are_refused(small_dataset,
                                                                         tmp_path):
    out = tmp_path / "run"
    fit("splt", small_dataset, 0, out, updates=10, progress=False)
    weights = (out / "model.safetensors").read_bytes()

    again = fit("splt", small_dataset, 0, out, updates=10, progress=False)
    assert again["already_trained"] and again["updates"] == 10
    assert (out / "model.safetensors").read_bytes() == weights

    with pytest.raises(checkpoint.CheckpointError, match="another 'train' setting"):
        fit("splt", small_dataset, 1, out, updates=10, progress=False)
    assert (out / "model.safetensors").read_bytes() == weights


def test_failure_weight_counts_failure_windows_as_if_repeated(small_dataset):
    # c = 1 makes every latent sample the same and dropout 0 the rest deterministic, so a
    # batch's loss is a function of its windows alone
    dataset = load(small_dataset)
    torch.manual_seed(0)
    windows = {k: torch.as_tensor(v) for k, v in dataset.windows(10).items()}
    failed = ((windows["terminals"] > 0) & (windows["rewards"] < 0)).any(1)
    assert failed.any() and not failed.all()
    pick = torch.cat([torch.nonzero(failed)[:2, 0], torch.nonzero(~failed)[:6, 0]])
    batch = {k: v[pick] for k, v in windows.items()}
    repeated = {k: torch.cat([v[:2]] * 3 + [v[2:]]) for k, v in batch.items()}

    def logs(weight, b):
        torch.manual_seed(0)
        model = SPLT(SPLTConfig(**TINY, c=1, dropout=0.0, failure_weight=weight))
        model.norm.set(dataset.stats())
        return model.loss(b)[1]

    weighted, plain = logs(3.0, batch), logs(1.0, repeated)
    for head in ("reward", "value"):
        assert weighted[head] == pytest.approx(plain[head], rel=1e-5)
        assert weighted[head] != pytest.approx(logs(1.0, batch)[head], rel=1e-3)
    assert weighted["obs"] == pytest.approx(logs(1.0, batch)["obs"], rel=1e-6)


def test_model_fields_are_set_checked_and_part_of_a_runs_identity(small_dataset, tmp_path):
    out = tmp_path / "run"
    fit("splt", small_dataset, 0, out, updates=4, progress=False,
        model_fields={"failure_weight": 3})
    config = json.loads((out / "config.json").read_text())
    assert config["model"]["failure_weight"] == 3.0
    with pytest.raises(checkpoint.CheckpointError, match="another 'model' setting"):
        fit("splt", small_dataset, 0, out, updates=4, progress=False)
    # a config written before a field existed is the same run as that field's default
    plain = tmp_path / "plain"
    fit("splt", small_dataset, 0, plain, updates=4, progress=False)
    config = json.loads((plain / "config.json").read_text())
    del config["model"]["failure_weight"]
    (plain / "config.json").write_text(json.dumps(config))
    assert fit("splt", small_dataset, 0, plain, updates=4, progress=False)["already_trained"]
    for fields, message in (({"nope": 1}, "'nope' is not a splt model config field"),
                            ({"obs_dim": 3}, "'obs_dim' is not"),
                            ({"n_w": 2.5}, "n_w = 2.5 should be of type int")):
        with pytest.raises(SpltBenchError, match=message):
            fit("splt", small_dataset, 0, tmp_path / "bad", updates=4, progress=False,
                model_fields=fields)
    assert not (tmp_path / "bad").exists()


def test_training_windows_cover_the_planners_history_and_horizon(small_dataset, tmp_path,
                                                                  caplog):
    # the toy's planner spans history 5 + horizon 5 = its 10-step window; horizon 8 spans 13
    meta = fit("splt", small_dataset, 0, tmp_path / "h8", updates=2, progress=False,
               model_fields={"horizon": 8})
    model, config, _ = checkpoint.load(tmp_path / "h8")
    assert config["model"]["window"] == 13 and "untrained_plan_steps" not in meta
    trained = model.world_decoder.tokens.pos.detach()[0].norm(dim=-1)          # (2 x 13,)
    assert bool((trained > 0).all())
    # a window set explicitly is kept (how older checkpoints are reproduced), and said
    meta = fit("splt", small_dataset, 0, tmp_path / "w10", updates=2, progress=False,
               model_fields={"horizon": 8, "window": 10})
    model, config, _ = checkpoint.load(tmp_path / "w10")
    assert config["model"]["window"] == 10 and meta["untrained_plan_steps"] == 3
    assert float(model.world_decoder.tokens.pos.detach()[0, 20:].norm()) == 0.0
    with caplog.at_level("WARNING"):
        SPLTAgent(model)
    assert "positions of its last 3 steps were never trained" in caplog.text
    from splt_bench.harness.health import positions_report

    report = positions_report(model)
    assert (report["plan_steps"], report["untrained_plan_steps"]) == (13, 3)
    assert report["position_norm_past_window"]["world_decoder"] == [0.0, 0.0, 0.0]


@pytest.fixture
def saved_checkpoint(small_dataset, tmp_path):
    dataset = load(small_dataset)
    model = tiny_model(dataset).eval()
    checkpoint.save(tmp_path / "ckpt", model, "splt", {"train": {}},
                    {"training_seed": 3, "task_id": "brake-or-go-v1",
                     "dataset": {"id": dataset.dataset_id, "manifest_sha256": dataset.sha256}})
    return tmp_path / "ckpt"


def test_bad_checkpoints_give_clear_errors(saved_checkpoint, tmp_path):
    broken = tmp_path / "missing"
    shutil.copytree(saved_checkpoint, broken)
    (broken / "train_meta.json").unlink()
    with pytest.raises(checkpoint.CheckpointError, match="train_meta.json: missing"):
        checkpoint.load(broken)
    wrong = tmp_path / "wrong"
    shutil.copytree(saved_checkpoint, wrong)
    config = json.loads((wrong / "config.json").read_text())
    config["model"]["n_embd"] = 64
    config["model"]["n_head"] = 4
    (wrong / "config.json").write_text(json.dumps(config))
    with pytest.raises(checkpoint.CheckpointError, match="has shape .* the config gives"):
        checkpoint.load(wrong)
    config["model"]["colour"] = "red"
    (wrong / "config.json").write_text(json.dumps(config))
    with pytest.raises(checkpoint.CheckpointError, match="unknown model config field 'colour'"):
        checkpoint.load(wrong)


def test_checkpoint_agent_through_the_harness(saved_checkpoint):
    results = score("brake-or-go-v1", f"{saved_checkpoint}:planner=cvar:0.5", 4, progress=False)
    assert results["agent"]["source"] == "checkpoint"
    assert results["agent"]["params"] == {"planner": "cvar:0.5"}
    assert results["training_seed"] == 3 and results["dataset"]["id"].startswith("brake-or-go")
    eps = results["episodes"]
    assert all(e["failure"] is None and e["predicted_return"] is not None for e in eps)
    terms = results["prediction_terms"]     # R_ij: discounted, with the value bootstrap
    assert terms == {"discount": results["agent"]["config"]["model"]["gamma"],
                     "horizon": results["agent"]["config"]["model"]["horizon"],
                     "bootstrap": True}
    assert all(e["prediction"]["decisions"] == e["length"] for e in eps)
    assert set(eps[0]["trace"]) == {"chosen_min", "chosen_max", "chosen_mean", "world_spread",
                                    "best_min", "best_max", "best_mean", "min_max_disagree"}
    for e in eps:     # the chosen row's spread is its max - min
        t = {k: v["mean"] for k, v in e["trace"].items()}
        assert t["world_spread"] == pytest.approx(t["chosen_max"] - t["chosen_min"])
        assert t["best_min"] <= t["best_mean"] <= t["best_max"]
        assert 0.0 <= t["min_max_disagree"] <= 1.0
    with pytest.raises(AgentSpecError, match="planner = 'best' should be one of"):
        score("brake-or-go-v1", f"{saved_checkpoint}:planner=best", 2, progress=False)
    with pytest.raises(AgentSpecError, match="unexpected keyword argument 'beam'"):
        score("brake-or-go-v1", f"{saved_checkpoint}:beam=4", 2, progress=False)


@pytest.mark.slow
def test_reference_checkpoint_reproduces_the_toy_result():
    """The committed splt-toy-reference on the first 25 evaluation seeds: every episode succeeds
    and its mean return is within 1.0 of IDM(t)'s on the same seeds (on all 100: 78.3 against
    78.6, the paper's 78.5 / 100 %, in leaderboard/results), while the max planner (the paper's
    ablation) crashes. 25 seeds keep the test cheap; the max planner first crashes at the 5th."""
    results = score("brake-or-go-v1", "splt-toy-reference", 25, progress=False)
    idm_t = score("brake-or-go-v1", "autopilot:z_p=0.4", 25, progress=False)
    assert results["summary"]["success_rate"]["mean"] == 100.0
    assert results["summary"]["return"]["mean"] >= idm_t["summary"]["return"]["mean"] - 1.0
    optimistic = score("brake-or-go-v1", "splt-toy-reference:planner=max", 25, progress=False)
    assert optimistic["summary"]["success_rate"]["mean"] < 100.0
    assert optimistic["summary"]["return"]["mean"] < results["summary"]["return"]["mean"]


def test_inspect_reports_latents_and_the_world_decoder(saved_checkpoint, small_dataset):
    from splt_bench.harness.health import inspect_checkpoint, latent_report, plot

    report = inspect_checkpoint(saved_checkpoint, small_dataset, windows=64)
    assert report["trained_on_this_dataset"] and report["windows"] == 64
    assert len(report["world_latents"]) == 2 and len(report["policy_latents"]) == 3
    for lat in report["world_latents"] + report["policy_latents"]:
        assert sum(lat["usage"]) == pytest.approx(1.0) and lat["kl_bits"] >= -1e-6
    assert set(report["world_decoder_error"]) == {"delta", "reward", "value"}
    assert report["return_spread"]["mean"] >= 0.0
    assert plot(report)[:4] == b"\x89PNG"
    # a latent every window encodes the same way carries nothing, however sure it is
    dead = torch.tensor([[[4.0, -4.0]]]).repeat(50, 1, 1)
    assert latent_report(dead)[0]["information_bits"] == pytest.approx(0.0, abs=1e-6)
    assert latent_report(dead)[0]["kl_bits"] > 0.9
    split = torch.cat([dead[:25], -dead[25:]])                       # half one way, half other
    assert latent_report(split)[0]["information_bits"] == pytest.approx(0.998, abs=0.01)


def test_inspect_reads_the_world_decoder_at_the_datas_failures(saved_checkpoint, small_dataset):
    from splt_bench.data import load
    from splt_bench.harness.health import failure_report, failure_steps
    from splt_bench.models import checkpoint

    model, _, _ = checkpoint.load(saved_checkpoint)
    windows = load(small_dataset).windows(model.cfg.window, model.cfg.gamma)
    where = failure_steps(windows)
    assert where.any(), "the toy data has crashes"
    # a failure is a terminal step with a penalty; a step past the episode's end is none
    assert (windows["terminals"][where] > 0).all() and (windows["rewards"][where] < 0).all()
    report = failure_report(model.eval(), windows)
    assert report["steps"] == report["reward_steps"] == int(where.sum())
    # the value head is read one step before: failures at a window's first step have none
    assert report["value_steps"] == int(where[:, 1:].sum())
    assert report["realised_reward"] == pytest.approx(float(windows["rewards"][where].mean()))
    assert report["realised_value"] is not None
    p = report["predicted_reward"]
    assert p["min_over_latents"]["mean"] <= p["mean_over_latents"]["mean"] <= \
        p["max_over_latents"]["mean"]
    assert all(0.0 <= v["caught"] <= 1.0 for v in p.values())
    calm = {k: v[~where.any(1)] for k, v in windows.items()}
    assert failure_report(model, calm) is None


def test_planner_report_names_the_world_latent_max_min_hedges_against(saved_checkpoint,
                                                                     small_dataset,
                                                                     monkeypatch):
    from splt_bench.agents import splt_search
    from splt_bench.harness.health import planner_report
    from splt_bench.models import checkpoint

    model, _, _ = checkpoint.load(saved_checkpoint)
    windows = load(small_dataset).windows(model.cfg.window, model.cfg.gamma)
    real = planner_report(model.eval(), windows, contexts=16)
    assert real["contexts"] == 16 and sum(real["worst_world_share"]) == pytest.approx(1.0)
    assert len(real["worst_world_share"]) == model.cfg.c ** model.cfg.n_w
    ranges = real["policy_range"]
    assert min(ranges.values()) >= 0.0 and 0.0 <= real["min_picks_best_mean"] <= 1.0

    # a world where latent 1 is a crash for every policy, worst for policy 0, and policy 0
    # is the best on average: max-min always hedges against world 1 and never picks policy 0
    def fake_plan(model, obs, act, horizon, *args, **kwargs):
        c_w, c_pi = model.cfg.c ** model.cfg.n_w, model.cfg.c ** model.cfg.n_pi
        R = torch.full((len(obs), c_w, c_pi), 10.0)
        R[:, :, 0] = 20.0
        R[:, 1, :] = -40.0
        R[:, 1, 0] = -50.0
        return None, None, R, {}

    monkeypatch.setattr(splt_search, "plan", fake_plan)
    report = planner_report(model, windows, contexts=8)
    assert report["worst_world_share"][1] == 1.0 and report["min_picks_best_mean"] == 0.0
    assert report["policy_range"]["min"] == pytest.approx(10.0)
    assert report["world_range"] == pytest.approx(sum([70.0] + [50.0] * 7) / 8)
