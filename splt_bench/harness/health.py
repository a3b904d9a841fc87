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

DEFAULT_WINDOWS = 2048
BATCH = 256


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


@torch.inference_mode()
def inspect_splt(model, windows: dict[str, np.ndarray]) -> dict[str, Any]:
    cfg, nm = model.cfg, model.norm
    all_logits = {"world": [], "policy": []}
    heads = ("delta", "reward", "value")
    own_err = {h: 0.0 for h in heads}
    any_err = {h: 0.0 for h in heads}
    spread_sum, tokens = 0.0, 0.0
    z_all = enumerate_latents(cfg.n_w, cfg.c)                          # (C_w, n_w, c)
    emb_all = model.world_decoder.latent(z_all)                        # (C_w, E)
    n = len(windows["mask"])
    for start in range(0, n, BATCH):
        b = {k: torch.as_tensor(v[start:start + BATCH]) for k, v in windows.items()}
        mask = b["mask"]
        obs = nm.norm("obs", b["observations"]) * mask[..., None]
        act = nm.norm("act", b["actions"]) * mask[..., None]
        target = {"delta": nm.norm("delta", b["next_observations"] - b["observations"]),
                  "reward": nm.norm("reward", b["rewards"].unsqueeze(-1)),
                  "value": nm.norm("value", b["values"].unsqueeze(-1))}
        lw = model.world_encoder(obs, act, mask)
        all_logits["world"].append(lw)
        all_logits["policy"].append(model.policy_encoder(obs, act, mask))
        tokens_w = model.world_decoder.tokens.interleave(obs, act)
        m = mask[..., None]
        count = float(mask.sum())
        tokens += count
        own = torch.nn.functional.one_hot(lw.argmax(-1), cfg.c).float()
        preds = []
        for k in range(len(z_all) + 1):          # k < C_w: every world latent; last: its own
            z_emb = (emb_all[k].expand(len(mask), -1) if k < len(z_all)
                     else model.world_decoder.latent(own))
            out = model.world_decoder.read(model.world_decoder.hidden(tokens_w, 0, z_emb)[:, 1::2])
            errors = {h: float((((out[h] - target[h]) ** 2).mean(-1, keepdim=True) * m).sum())
                      for h in heads}
            bucket = own_err if k == len(z_all) else any_err
            for h in heads:
                bucket[h] += errors[h] / (1 if k == len(z_all) else len(z_all))
            if k < len(z_all):
                preds.append(nm.denorm("reward", out["reward"])[..., 0]
                             + cfg.gamma * nm.denorm("value", out["value"])[..., 0])
        returns = torch.stack(preds)                                   # (C_w, B, K)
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
    report = inspect_splt(model.eval(), {k: v[pick] for k, v in every.items()})
    return {"checkpoint": str(folder), "dataset": {"id": ds.dataset_id,
                                                   "manifest_sha256": ds.sha256},
            "trained_on_this_dataset": trained == ds.sha256, **report}


def plot(report: dict[str, Any]) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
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
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()
