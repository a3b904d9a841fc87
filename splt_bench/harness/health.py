"""``splt-bench inspect CHECKPOINT --dataset DIR``: is an SPLT model's world model alive?

On up to ``windows`` windows of the dataset (a fixed random sample, seed 0), for each latent
of the world and policy encoders:

* ``kl_bits``: the posterior's KL to the uniform prior (the term the loss pays for);
* ``usage``: the share of windows whose posterior mode is each value;
* ``information_bits``: H(mean posterior) - mean H(posterior), an estimate of the mutual
  information between window and latent. A latent that every window encodes the same way has
  0 and carries nothing, whatever its KL.

For the world decoder, per head (next-observation delta, reward, value) in normalised units:
the error under the encoder's own latent (its posterior mode) and the mean error over every
world latent. Equal errors mean the decoder ignores its latent. And the spread of its
predicted one-step return r_t + gamma V_t across world latents for the same context: max -
min over world latents, averaged over the windows' steps, in return units and as a share of
the data's value spread (the 5-95 % range of V). This is what lets max-min and max planners
differ; near 0, they cannot.

Failures (``failures``): on every window that holds one of the data's failure steps (a terminal
step with a negative reward: a crash), the world decoder's predicted reward at that step and its
predicted value one step earlier, under the encoder's own latent and the mean / min / max over
world latents, against the realised figures. If even the own latent's prediction misses the
penalty, the heads average the rare failures away; if the own latent predicts it but the min
over latents does not, no world latent the planner enumerates stands for the failure.

Planner (``planner``): the full plan (every policy x world latent, the model's own horizon)
from up to ``PLANNER_CONTEXTS`` of the sampled windows' first ``history`` steps. Which world
latent the max-min choice hedges against (``worst_world_share``: a world latent that is the
worst in nearly every context makes min over worlds plan against it always); how far the
policies' returns differ under each aggregate (``policy_range``: mean over contexts of max_i
- min_i of min_j R_ij, mean_j R_ij and max_j R_ij; when min_j leaves the policies nearly equal,
the max-min choice rests on small differences); and how often max-min picks the policy with the
best mean over worlds (``min_picks_best_mean``).

Positions (``positions``): the training window against the planner's ``history + horizon``
steps. Learned positions past the window never get a gradient (their norm stays 0), so the plan's
last steps run on untrained positions; ``train`` now trains on windows that cover the plan (see
:func:`splt_bench.models.recipes.covering_window`).
"""

from __future__ import annotations

import io
import math
from pathlib import Path
from typing import Any

import numpy as np
import torch

from splt_bench.core.errors import SpltBenchError
from splt_bench.data import load
from splt_bench.models import checkpoint
from splt_bench.models.latents import enumerate_latents
from splt_bench.models.sequence import failure_steps

DEFAULT_WINDOWS = 2048
BATCH = 256
PLANNER_CONTEXTS = 512


def _entropy_bits(p: torch.Tensor) -> torch.Tensor:
    return -(p * p.clamp_min(1e-12).log2()).sum(-1)


def latent_report(logits: torch.Tensor) -> list[dict[str, Any]]:
    """Per latent of one encoder, from its logits (W, n, c)."""
    p = logits.float().softmax(-1)                                    # (W, n, c)
    c = p.shape[-1]
    kl = math.log2(c) - _entropy_bits(p)                               # (W, n)
    mode = torch.nn.functional.one_hot(p.argmax(-1), c).float().mean(0)   # (n, c)
    info = _entropy_bits(p.mean(0)) - _entropy_bits(p).mean(0)         # (n,)
    return [{"latent": j, "kl_bits": float(kl[:, j].mean()), "usage": mode[j].tolist(),
             "information_bits": max(0.0, float(info[j]))} for j in range(p.shape[1])]


def _batch_inputs(model, b: dict[str, torch.Tensor]):
    """A batch's normalised, masked observations (B, K, obs) and actions (B, K, act), and the
    world decoder's normalised targets per head."""
    nm, mask = model.norm, b["mask"]
    obs = nm.norm("obs", b["observations"]) * mask[..., None]
    act = nm.norm("act", b["actions"]) * mask[..., None]
    target = {"delta": nm.norm("delta", b["next_observations"] - b["observations"]),
              "reward": nm.norm("reward", b["rewards"].unsqueeze(-1)),
              "value": nm.norm("value", b["values"].unsqueeze(-1))}
    return obs, act, target


def _world_outputs(model, obs: torch.Tensor, act: torch.Tensor, world_logits: torch.Tensor
                   ) -> list[dict[str, torch.Tensor]]:
    """The world decoder's heads at every action token (B, K, .), once per world latent
    (enumerated order) and last under the encoder's own latent (its posterior mode)."""
    cfg, dec = model.cfg, model.world_decoder
    emb_all = dec.latent(enumerate_latents(cfg.n_w, cfg.c))                   # (C_w, E)
    own = torch.nn.functional.one_hot(world_logits.argmax(-1), cfg.c).float()
    tokens = dec.tokens.interleave(obs, act)
    z = [emb_all[k].expand(len(obs), -1) for k in range(len(emb_all))] + [dec.latent(own)]
    return [dec.read(dec.hidden(tokens, 0, e)[:, 1::2]) for e in z]


@torch.inference_mode()
def inspect_splt(model, windows: dict[str, np.ndarray]) -> dict[str, Any]:
    cfg, nm = model.cfg, model.norm
    all_logits = {"world": [], "policy": []}
    heads = ("delta", "reward", "value")
    own_err = {h: 0.0 for h in heads}
    any_err = {h: 0.0 for h in heads}
    spread_sum, tokens = 0.0, 0.0
    n = len(windows["mask"])
    for start in range(0, n, BATCH):
        b = {k: torch.as_tensor(v[start:start + BATCH]) for k, v in windows.items()}
        mask = b["mask"]
        obs, act, target = _batch_inputs(model, b)
        lw = model.world_encoder(obs, act, mask)
        all_logits["world"].append(lw)
        all_logits["policy"].append(model.policy_encoder(obs, act, mask))
        m = mask[..., None]
        tokens += float(mask.sum())
        *every, own = _world_outputs(model, obs, act, lw)
        for bucket, outs in ((any_err, every), (own_err, [own])):
            for out in outs:
                for h in heads:
                    err = float((((out[h] - target[h]) ** 2).mean(-1, keepdim=True) * m).sum())
                    bucket[h] += err / len(outs)
        returns = torch.stack([nm.denorm("reward", out["reward"])[..., 0]
                               + cfg.gamma * nm.denorm("value", out["value"])[..., 0]
                               for out in every])                      # (C_w, B, K)
        spread_sum += float(((returns.max(0).values - returns.min(0).values) * mask).sum())
    values = windows["values"][windows["mask"] > 0]
    lo, hi = np.percentile(values, [5, 95]) if len(values) else (0.0, 0.0)
    spread = spread_sum / max(tokens, 1.0)
    return {
        "windows": n,
        "world_latents": latent_report(torch.cat(all_logits["world"])),
        "policy_latents": latent_report(torch.cat(all_logits["policy"])),
        "world_decoder_error": {h: {"own_latent": own_err[h] / tokens,
                                    "any_latent": any_err[h] / tokens} for h in heads},
        "return_spread": {"mean": spread, "value_range_5_95": float(hi - lo),
                          "share_of_value_range": spread / float(hi - lo) if hi > lo else None},
    }


@torch.inference_mode()
def failure_report(model, windows: dict[str, np.ndarray]) -> dict[str, Any] | None:
    """Does the world decoder predict the penalty of the data's failures? At each failure step
    (see :func:`failure_steps`; a failure counts once per window that holds it), the predicted
    reward r_t, and one step earlier the predicted value V_{t-1} (the return of s_t, which
    holds the penalty): under the encoder's own latent (which has seen the failure) and the
    mean, min and max over every world latent, against the realised figures. ``caught`` is the
    share of steps where the prediction reaches at least half the realised penalty (value:
    at least half of the realised V_{t-1}). None when the windows hold no failure step."""
    nm = model.norm
    where = failure_steps(windows)
    rows = np.flatnonzero(where.any(1))
    if not len(rows):
        return None
    before = np.zeros_like(where)
    before[:, :-1] = where[:, 1:]                  # the step before a failure, in the window
    got: dict[str, dict[str, list[np.ndarray]]] = {"reward": {}, "value": {}}
    for start in range(0, len(rows), BATCH):
        pick = rows[start:start + BATCH]
        b = {k: torch.as_tensor(v[pick]) for k, v in windows.items()}
        obs, act, _ = _batch_inputs(model, b)
        *every, own = _world_outputs(model, obs, act, model.world_encoder(obs, act, b["mask"]))
        for head, at, realised in (("reward", where, b["rewards"]),
                                   ("value", before, b["values"])):
            at = torch.as_tensor(at[pick])
            pred = torch.stack([nm.denorm(head, o[head])[..., 0] for o in every])  # (C_w,B,K)
            mine = nm.denorm(head, own[head])[..., 0]
            for name, x in (("realised", realised), ("own_latent", mine),
                            ("mean_over_latents", pred.mean(0)),
                            ("min_over_latents", pred.min(0).values),
                            ("max_over_latents", pred.max(0).values)):
                got[head].setdefault(name, []).append(x[at].numpy())
    report: dict[str, Any] = {"steps": int(where[rows].sum())}
    for head, parts in got.items():
        v = {k: np.concatenate(x).astype(np.float64) for k, x in parts.items()}
        realised = v.pop("realised")
        report[f"{head}_steps"] = len(realised)   # value: not at a window's first step
        report[f"realised_{head}"] = float(realised.mean()) if len(realised) else None
        report[f"predicted_{head}"] = {
            name: {"mean": float(pred.mean()), "caught": float((pred <= realised / 2).mean())}
            for name, pred in v.items()} if len(realised) else None
    return report


def inspect_checkpoint(folder: Path, dataset: Path, windows: int = DEFAULT_WINDOWS
                       ) -> dict[str, Any]:
    model, config, meta = checkpoint.load(folder)
    if config["kind"] != "splt":
        raise SpltBenchError(f"{folder}: a {config['kind']} checkpoint; inspect reads SPLT "
                             "checkpoints (their latents and world model)")
    ds = load(dataset)
    trained = (meta.get("dataset") or {}).get("manifest_sha256")
    every = ds.windows(model.cfg.window, model.cfg.gamma)
    pick = np.sort(np.random.default_rng(0).choice(len(every["mask"]),
                                                    min(windows, len(every["mask"])),
                                                    replace=False))
    sampled = {k: v[pick] for k, v in every.items()}
    report = inspect_splt(model.eval(), sampled)
    # every window with a failure step in it, up to the same number (failures are rare)
    failing = np.flatnonzero(failure_steps(every).any(1))[:windows]
    failures = failure_report(model, {k: v[failing] for k, v in every.items()})
    planner = planner_report(model, sampled)
    return {"checkpoint": str(folder), "dataset": {"id": ds.dataset_id,
                                                   "manifest_sha256": ds.sha256},
            "trained_on_this_dataset": trained == ds.sha256, **report, "failures": failures,
            "planner": planner, "positions": positions_report(model)}


def positions_report(model) -> dict[str, Any]:
    """The training window against what the planner spans; the norm of each decoder's learned
    position embedding per step past the window (0: never trained)."""
    cfg = model.cfg
    past = {}
    for name in ("policy_decoder", "world_decoder"):
        pos = getattr(model, name).tokens.pos.detach()[0]               # (block, E)
        past[name] = [float(pos[2 * k:2 * k + 2].norm())                # block covers the plan
                      for k in range(cfg.window, cfg.plan_steps)]
    return {"window": cfg.window, "plan_steps": cfg.plan_steps,
            "untrained_plan_steps": cfg.untrained_plan_steps, "position_norm_past_window": past}


def planner_report(model, windows: dict[str, np.ndarray], contexts: int = PLANNER_CONTEXTS
                   ) -> dict[str, Any] | None:
    """What the max-min choice rests on, from dataset contexts (see the module docstring).
    None when no window holds ``history`` valid steps."""
    from splt_bench.agents.splt_search import plan, select

    k = model.cfg.history
    full = np.flatnonzero(windows["mask"][:, :k].all(1))[:contexts]
    if not len(full):
        return None
    obs = torch.as_tensor(windows["observations"][full, :k])            # (N, k, obs_dim)
    act = torch.as_tensor(windows["actions"][full, :k - 1])             # (N, k - 1, act_dim)
    returns = []
    with torch.no_grad():
        for start in range(0, len(full), BATCH // 4):
            sl = slice(start, start + BATCH // 4)
            returns.append(plan(model, obs[sl], act[sl], model.cfg.horizon)[2])
    R = torch.cat(returns)                                               # (N, C_w, C_pi)
    best, _ = select(R, "min")
    worst = R[torch.arange(len(R)), :, best].argmin(1)                   # (N,)
    by = {"min": R.min(1).values, "mean": R.mean(1), "max": R.max(1).values}   # (N, C_pi) each
    return {"contexts": len(R), "horizon": model.cfg.horizon,
            "worst_world_share": torch.bincount(worst, minlength=R.shape[1]).div(len(R)).tolist(),
            "policy_range": {how: float((v.max(1).values - v.min(1).values).mean())
                             for how, v in by.items()},
            "world_range": float((R.max(1).values - R.min(1).values).mean()),
            "min_picks_best_mean": float((best == by["mean"].argmax(1)).float().mean())}


def plot(report: dict[str, Any]) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fails = report.get("failures")
    fig, axes = plt.subplots(1, 4 if fails else 3, figsize=(18 if fails else 14, 4))
    names, info, kl = [], [], []
    for side in ("world", "policy"):
        for lat in report[f"{side}_latents"]:
            names.append(f"{side[0]}{lat['latent']}")
            info.append(lat["information_bits"])
            kl.append(lat["kl_bits"])
    x = np.arange(len(names))
    axes[0].bar(x - 0.2, kl, 0.4, label="KL to prior")
    axes[0].bar(x + 0.2, info, 0.4, label="information")
    axes[0].set_xticks(x, names)
    axes[0].set(title="latents (w = world, p = policy), bits")
    axes[0].legend(fontsize=8)
    err = report["world_decoder_error"]
    heads = list(err)
    x = np.arange(len(heads))
    axes[1].bar(x - 0.2, [err[h]["own_latent"] for h in heads], 0.4, label="own latent")
    axes[1].bar(x + 0.2, [err[h]["any_latent"] for h in heads], 0.4, label="any latent")
    axes[1].set_xticks(x, heads)
    axes[1].set(title="world decoder MSE (normalised)")
    axes[1].legend(fontsize=8)
    rs = report["return_spread"]
    axes[2].bar([0, 1], [rs["mean"], rs["value_range_5_95"]], color=["#c44e52", "#8c8c8c"])
    axes[2].set_xticks([0, 1], ["spread across\nworld latents", "data's V range\n(5-95 %)"])
    axes[2].set(title="predicted one-step return r + γV")
    if fails:
        groups = [(h, fails[f"realised_{h}"], fails[f"predicted_{h}"])
                  for h in ("reward", "value") if fails[f"predicted_{h}"]]
        x = np.arange(len(groups))
        for i, (label, key) in enumerate((("realised", None), ("own latent", "own_latent"),
                                          ("min over latents", "min_over_latents"))):
            axes[3].bar(x + (i - 1) * 0.27, [r if key is None else p[key]["mean"]
                                            for _, r, p in groups], 0.27, label=label)
        axes[3].set_xticks(x, ["r_t at failure" if h == "reward" else "V_t-1 before it"
                               for h, _, _ in groups])
        axes[3].axhline(0, color="k", lw=0.5)
        axes[3].set(title=f"at the data's failures ({fails['steps']} steps)")
        axes[3].legend(fontsize=8)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()
