"""Pieces shared by the sequence models: dataset normalisation, the (o, a)-token decoder, and
the masked loss."""

from __future__ import annotations

from typing import Any

import torch
from torch import nn

from splt_bench.data.reader import DatasetStats
from splt_bench.models.gpt import GPT, KVCache
from splt_bench.models.latents import LatentEmbedding
from splt_bench.models.tokens import StepTokens


def failure_steps(windows: dict[str, Any]) -> Any:
    """(W, K) bool, of numpy arrays or tensors alike: the windows' failure steps, terminal steps
    with a negative reward (a crash, or another event that ends the episode with a penalty)."""
    return (windows["terminals"] > 0) & (windows["rewards"] < 0) & (windows["mask"] > 0)


def masked_mse(pred: torch.Tensor, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Mean over unmasked steps of the squared error summed over dims; (B, K, D) vs mask (B, K).
    A mask of non-negative weights gives the weighted mean."""
    per_step = ((pred.float() - target) ** 2).sum(-1)
    return (per_step * mask).sum() / mask.sum()


class Normaliser(nn.Module):
    """Dataset statistics as buffers, so they travel inside the checkpoint.

    ``names`` picks which statistics a model keeps: obs, act, delta (next obs - obs), reward,
    value (discounted return of s_{t+1}), return (return-to-go including r_t).
    """

    def __init__(self, obs_dim: int, act_dim: int,
                 names: tuple[str, ...] = ("obs", "act", "delta", "reward", "value")) -> None:
        super().__init__()
        self.names = names
        for name in names:
            dim = {"obs": obs_dim, "delta": obs_dim, "act": act_dim}.get(name, 1)
            self.register_buffer(f"{name}_mean", torch.zeros(dim))
            self.register_buffer(f"{name}_std", torch.ones(dim))

    def set(self, stats: DatasetStats) -> None:
        for name in self.names:
            for kind in ("mean", "std"):
                value = torch.as_tensor(getattr(stats, f"{name}_{kind}"), dtype=torch.float32)
                getattr(self, f"{name}_{kind}").copy_(value.reshape(-1))

    def norm(self, name: str, x: torch.Tensor) -> torch.Tensor:
        return (x - getattr(self, f"{name}_mean")) / getattr(self, f"{name}_std")

    def denorm(self, name: str, x: torch.Tensor) -> torch.Tensor:
        return x * getattr(self, f"{name}_std") + getattr(self, f"{name}_mean")


class NormalisedModel(nn.Module):
    """A model's shared head: its config and the :class:`Normaliser` of the statistics it keeps
    (the first module built, so every kind's parameter initialisation order is unchanged)."""

    def __init__(self, cfg, names: tuple[str, ...] | None = None) -> None:
        super().__init__()
        self.cfg = cfg
        self.norm = (Normaliser(cfg.obs_dim, cfg.act_dim) if names is None
                     else Normaliser(cfg.obs_dim, cfg.act_dim, names))


class StepDecoder(nn.Module):
    """A causal stack over (o, a) tokens; with ``n_latent`` > 0 every token also gets the
    latent embedding (SPLT's decoders; BC has none). Heads read chosen tokens."""

    def __init__(self, cfg: Any, n_latent: int, heads: dict[str, int]) -> None:
        super().__init__()
        self.tokens = StepTokens(cfg.obs_dim, cfg.act_dim, cfg.n_embd, cfg.block_size)
        self.latent = LatentEmbedding(n_latent, cfg.c, cfg.n_embd) if n_latent else None
        self.gpt = GPT(cfg.gpt())
        self.heads = nn.ModuleDict({k: nn.Linear(cfg.n_embd, d) for k, d in heads.items()})

    def hidden(self, x: torch.Tensor, start: int, z_emb: torch.Tensor | None = None,
               cache: KVCache | None = None) -> torch.Tensor:
        """Token embeddings (B, T, E) at positions start.. -> hidden states (B, T, E)."""
        x = x + self.tokens.positions(start, x.shape[1])
        if z_emb is not None:
            x = x + z_emb[:, None]
        return self.gpt(x, causal=True, cache=cache)

    def read(self, h: torch.Tensor) -> dict[str, torch.Tensor]:
        return {k: head(h) for k, head in self.heads.items()}


