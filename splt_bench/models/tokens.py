"""Trajectory tokens: one token per observation and one per action (SPLT, BC)."""

from __future__ import annotations

import torch
from torch import nn


class StepTokens(nn.Module):
    """Linear embeddings of normalised observations and actions, a LayerNorm, and learned
    positions. Tokens interleave as o_0, a_0, o_1, a_1, ..."""

    def __init__(self, obs_dim: int, act_dim: int, n_embd: int, block_size: int) -> None:
        super().__init__()
        self.obs, self.act = nn.Linear(obs_dim, n_embd), nn.Linear(act_dim, n_embd)
        self.ln = nn.LayerNorm(n_embd)
        self.pos = nn.Parameter(torch.zeros(1, block_size, n_embd))

    def interleave(self, obs: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
        """(B, K, obs_dim), (B, K, act_dim) -> (B, 2K, E) token embeddings, without positions."""
        o, a = self.ln(self.obs(obs)), self.ln(self.act(act))
        return torch.stack([o, a], dim=2).flatten(1, 2)

    def embed_obs(self, obs: torch.Tensor) -> torch.Tensor:
        return self.ln(self.obs(obs))

    def embed_act(self, act: torch.Tensor) -> torch.Tensor:
        return self.ln(self.act(act))

    def positions(self, start: int, length: int) -> torch.Tensor:
        if start + length > self.pos.shape[1]:
            raise ValueError(f"tokens {start}..{start + length} exceed the block size "
                             f"{self.pos.shape[1]}")
        return self.pos[:, start:start + length]
