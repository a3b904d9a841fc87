"""Discrete latents: c-way categoricals with straight-through sampling, their KL to the uniform
prior, their embedding, and the enumeration of every (world, policy) latent pair."""

from __future__ import annotations

import math

import torch
from torch import nn


def sample_straight_through(logits: torch.Tensor, generator: torch.Generator | None = None
                            ) -> torch.Tensor:
    """One-hot samples (B, n, c) whose gradient is that of the probabilities (DreamerV2)."""
    probs = logits.softmax(-1)
    index = torch.multinomial(probs.reshape(-1, probs.shape[-1]).float(), 1, generator=generator)
    onehot = torch.zeros_like(probs).reshape(-1, probs.shape[-1]).scatter_(1, index, 1.0)
    return onehot.view_as(probs) + probs - probs.detach()


def kl_to_uniform_bits(logits: torch.Tensor) -> torch.Tensor:
    """KL(q || Uniform(c)) in bits, summed over the n latents, averaged over the batch.

    Per latent: sum_c p log2(p c) = log2 c - H_2(p); for c = 2 this is the reference's
    ``p log2 p + (1 - p) log2 (1 - p) + 1``.
    """
    logp = logits.float().log_softmax(-1)
    c = logits.shape[-1]
    kl = (logp.exp() * (logp + math.log(c))).sum(-1) / math.log(2)
    return kl.sum(-1).mean()


def enumerate_latents(n: int, c: int) -> torch.Tensor:
    """All c^n one-hot latents (c^n, n, c); latent i holds the base-c digits of i, most
    significant first."""
    index = torch.arange(c ** n)
    digits = torch.stack([(index // c ** (n - 1 - k)) % c for k in range(n)], dim=1)
    return torch.nn.functional.one_hot(digits, c).float()


def pair_indices(n_w: int, n_pi: int, c: int) -> tuple[torch.Tensor, torch.Tensor]:
    """(world index, policy index) of every candidate, world major: k = j * c^n_pi + i.

    So candidate scores (c^(n_w + n_pi),) reshape to R[j, i] with ``view(c^n_w, c^n_pi)``.
    """
    k = torch.arange(c ** (n_w + n_pi))
    return k // c ** n_pi, k % c ** n_pi


class LatentEmbedding(nn.Module):
    """One E-vector per (latent, value); the chosen ones are averaged, then Linear + LayerNorm.

    Written as z @ table so the straight-through gradient reaches the encoder.
    """

    def __init__(self, n: int, c: int, n_embd: int) -> None:
        super().__init__()
        self.table = nn.Parameter(torch.randn(n, c, n_embd) * 0.02)
        self.proj = nn.Linear(n_embd, n_embd)
        self.ln = nn.LayerNorm(n_embd)

    def forward(self, z: torch.Tensor) -> torch.Tensor:   # (B, n, c) -> (B, E)
        return self.ln(self.proj(torch.einsum("bnc,nce->be", z, self.table) / z.shape[1]))
