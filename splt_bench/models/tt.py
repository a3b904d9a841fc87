"""Trajectory Transformer (Janner et al. 2021) as used by the SPLT paper (its reference
code's TT baseline configs).

Every dimension of a transition is one token: observation dims, action dims, reward, value
(toy: 4 + 1 + 1 + 1 = 7 tokens per step), each discretised into 100 per-dimension quantile
bins (decoded as bin midpoints). A causal GPT predicts the next token with one output head per
transition dimension; cross-entropy with weight 5 on action tokens. The value is the discounted
return of s_{t+1} (gamma 0.99). Beam search lives in ``splt_bench.agents.tt_beam``.

Differences from the reference code, documented: no stop token and no attention masking of
earlier value tokens; the learning rate follows the configured schedule exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from splt_bench.models.gpt import GPT, SequenceModelConfig, init_weights


@dataclass
class TTConfig(SequenceModelConfig):
    n_bins: int = 100
    gamma: float = 0.99
    action_weight: float = 5.0

    @property
    def transition_dim(self) -> int:
        return self.obs_dim + self.act_dim + 2

    @property
    def block_size(self) -> int:
        return self.transition_dim * max(self.window, self.history + 6)


class QuantileDiscretiser(nn.Module):
    """Per-dimension quantile bins: ``edges`` (dims, n_bins + 1); bins decode to midpoints."""

    def __init__(self, dims: int, n_bins: int) -> None:
        super().__init__()
        self.n_bins = n_bins
        self.register_buffer("edges", torch.zeros(dims, n_bins + 1))

    def fit(self, data: np.ndarray) -> None:
        """data (rows, dims): edges at the 0, 1/N, ..., 1 quantiles of each dimension."""
        q = np.quantile(data.astype(np.float64), np.linspace(0, 1, self.n_bins + 1), axis=0).T
        self.edges.copy_(torch.as_tensor(q, dtype=torch.float32))

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        """(..., dims) values -> (..., dims) bin indices in [0, n_bins)."""
        inner = self.edges[:, 1:-1]                                    # (dims, n_bins - 1)
        flat = x.reshape(-1, x.shape[-1])
        bins = torch.stack([torch.bucketize(flat[:, d].contiguous(), inner[d].contiguous(),
                                            right=True) for d in range(x.shape[-1])], dim=1)
        return bins.clamp(0, self.n_bins - 1).reshape(x.shape)

    def decode(self, bins: torch.Tensor, dims: torch.Tensor | None = None) -> torch.Tensor:
        """Bin indices (..., dims) -> midpoints; or for given dimension indices ``dims``."""
        mids = (self.edges[:, 1:] + self.edges[:, :-1]) / 2            # (dims, n_bins)
        if dims is None:
            dims = torch.arange(bins.shape[-1]).expand_as(bins)
        return mids[dims, bins]

    def expectation(self, probs: torch.Tensor, dim: int) -> torch.Tensor:
        """Mean value of dimension ``dim`` under bin probabilities (..., n_bins)."""
        mids = (self.edges[dim, 1:] + self.edges[dim, :-1]) / 2
        return probs @ mids


class TT(nn.Module):
    def __init__(self, cfg: TTConfig) -> None:
        super().__init__()
        self.cfg = cfg
        d, n = cfg.transition_dim, cfg.n_bins
        self.discretiser = QuantileDiscretiser(d, n)
        self.embed = nn.Embedding(d * n, cfg.n_embd)
        self.pos = nn.Parameter(torch.zeros(1, cfg.block_size, cfg.n_embd))
        self.gpt = GPT(cfg.gpt())
        self.heads = nn.Parameter(torch.randn(d, cfg.n_embd, n) * 0.02)   # one per dimension
        self.apply(init_weights)
        weights = torch.ones(d)
        weights[cfg.obs_dim:cfg.obs_dim + cfg.act_dim] = cfg.action_weight
        self.register_buffer("dim_weights", weights)

    def transitions(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        """Windows -> joint raw vectors (B, K, transition_dim): obs, action, reward, value."""
        return torch.cat([batch["observations"], batch["actions"],
                          batch["rewards"][..., None], batch["values"][..., None]], dim=-1)

    def fit_discretiser(self, windows: dict[str, np.ndarray]) -> None:
        joint = self.transitions({k: torch.as_tensor(v) for k, v in windows.items()})
        rows = joint[:, 0].numpy()                                   # each step once
        self.discretiser.fit(rows)

    def logits(self, tokens: torch.Tensor, start: int, cache=None) -> torch.Tensor:
        """Token ids (B, T) at positions start.. -> logits (B, T, n_bins) for the next token."""
        d = self.cfg.transition_dim
        x = self.embed(tokens) + self.pos[:, start:start + tokens.shape[1]]
        h = self.gpt(x, causal=True, cache=cache)                       # (B, T, E)
        next_dim = (torch.arange(start, start + tokens.shape[1]) + 1) % d
        return torch.einsum("bte,ten->btn", h, self.heads[next_dim])

    def tokenize(self, joint: torch.Tensor) -> torch.Tensor:
        """(B, K, d) raw -> (B, K d) token ids (dimension offsets added)."""
        bins = self.discretiser.encode(joint)
        offsets = torch.arange(joint.shape[-1]) * self.cfg.n_bins
        return (bins + offsets).flatten(1)

    def loss(self, batch: dict[str, torch.Tensor]) -> tuple[torch.Tensor, dict[str, float]]:
        d, n = self.cfg.transition_dim, self.cfg.n_bins
        tokens = self.tokenize(self.transitions(batch))                # (B, K d)
        logits = self.logits(tokens[:, :-1], 0)
        target = tokens[:, 1:] % n
        mask = batch["mask"].repeat_interleave(d, dim=1)[:, 1:]
        weight = self.dim_weights[torch.arange(1, tokens.shape[1]) % d] * mask
        ce = F.cross_entropy(logits.float().reshape(-1, n), target.reshape(-1),
                             reduction="none").view_as(target)
        loss = (ce * weight).sum() / mask.sum()
        return loss, {"loss": loss.item()}
