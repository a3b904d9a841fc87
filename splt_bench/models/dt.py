"""Decision Transformer (Chen et al. 2021) as in the SPLT reference code
(avillaflor/SPLT-transformer, its DT baseline).

Three tokens per step, R_t, o_t, a_t, each a Linear embedding of its normalised value, a
LayerNorm and learned positions (no timestep embedding). The action is read at the token of o_t.
The return-to-go includes r_t, undiscounted (gamma = 1). At test time the agent starts from a
target return and subtracts each reward it receives. Training windows of 10 steps, context 5.

Difference from the reference code, documented: the action head is linear in normalised units
(the reference uses tanh).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from splt_bench.models.gpt import GPT, SequenceModelConfig, init_weights
from splt_bench.models.sequence import NormalisedModel, masked_mse


@dataclass
class DTConfig(SequenceModelConfig):
    gamma: float = 1.0         # return-to-go discount

    @property
    def block_size(self) -> int:
        return 3 * max(self.window, self.history)


class DT(NormalisedModel):
    def __init__(self, cfg: DTConfig) -> None:
        super().__init__(cfg, ("obs", "act", "return"))
        e = cfg.n_embd
        self.ret, self.obs, self.act_emb = nn.Linear(1, e), nn.Linear(cfg.obs_dim, e), nn.Linear(
            cfg.act_dim, e)
        self.ln = nn.LayerNorm(e)
        self.pos = nn.Parameter(torch.zeros(1, cfg.block_size, e))
        self.gpt = GPT(cfg.gpt())
        self.head = nn.Linear(e, cfg.act_dim)
        self.apply(init_weights)

    def _tokens(self, rtg: torch.Tensor, obs: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
        """(B, K, 1), (B, K, D), (B, K, A) -> (B, 3K, E): R_0, o_0, a_0, R_1, ..."""
        r, o, a = self.ln(self.ret(rtg)), self.ln(self.obs(obs)), self.ln(self.act_emb(act))
        x = torch.stack([r, o, a], dim=2).flatten(1, 2)
        return x + self.pos[:, :x.shape[1]]

    def loss(self, batch: dict[str, torch.Tensor]) -> tuple[torch.Tensor, dict[str, float]]:
        mask = batch["mask"]
        obs = self.norm.norm("obs", batch["observations"]) * mask[..., None]
        act = self.norm.norm("act", batch["actions"]) * mask[..., None]
        rtg = self.norm.norm("return", batch["returns"][..., None]) * mask[..., None]
        h = self.gpt(self._tokens(rtg, obs, act))
        loss = masked_mse(self.head(h[:, 1::3]), act, mask)
        return loss, {"loss": loss.item()}

    @torch.inference_mode()
    def act(self, context: dict[str, torch.Tensor]) -> torch.Tensor:
        """Raw actions (N, A) from obs (N, k, D), act (N, k - 1, A), returns-to-go (N, k)."""
        obs = self.norm.norm("obs", context["observations"])
        n, k = obs.shape[:2]
        act = torch.cat([self.norm.norm("act", context["actions"]),
                         torch.zeros(n, 1, self.cfg.act_dim)], dim=1)   # placeholder a_t
        rtg = self.norm.norm("return", context["returns"][..., None])
        h = self.gpt(self._tokens(rtg, obs, act)[:, :3 * k - 1])
        return self.norm.denorm("act", self.head(h[:, -1]))
