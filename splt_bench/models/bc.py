"""Behaviour cloning with a Transformer over the (o, a) history (the paper's BC baseline).

The same two-token-per-step decoder as SPLT's policy decoder, without a latent, trained on the
action loss only; the action is read at the last observation token. Context 5 at test time,
training windows of 10 steps (reference code: its ``bc_train`` config).

Difference from the reference code, documented: the action head is linear in normalised units
(the reference squashes it with tanh, which cannot reach actions more than one std from the mean).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from splt_bench.models.gpt import SequenceModelConfig, init_weights
from splt_bench.models.sequence import NormalisedModel, StepDecoder, masked_mse


@dataclass
class BCConfig(SequenceModelConfig):
    gamma: float = 1.0         # only used for the dataset statistics

    @property
    def block_size(self) -> int:
        return 2 * max(self.window, self.history)


class BC(NormalisedModel):
    def __init__(self, cfg: BCConfig) -> None:
        super().__init__(cfg, ("obs", "act"))
        self.policy = StepDecoder(cfg, 0, {"action": cfg.act_dim})
        self.apply(init_weights)

    def loss(self, batch: dict[str, torch.Tensor]) -> tuple[torch.Tensor, dict[str, float]]:
        mask = batch["mask"]
        obs = self.norm.norm("obs", batch["observations"]) * mask[..., None]
        act = self.norm.norm("act", batch["actions"]) * mask[..., None]
        h = self.policy.hidden(self.policy.tokens.interleave(obs, act), 0)
        loss = masked_mse(self.policy.read(h[:, 0::2])["action"], act, mask)
        return loss, {"loss": loss.item()}

    @torch.inference_mode()
    def act(self, context: dict[str, torch.Tensor]) -> torch.Tensor:
        """Raw actions (N, act_dim) from contexts obs (N, k, D) and act (N, k - 1, A)."""
        obs = self.norm.norm("obs", context["observations"])
        act = self.norm.norm("act", context["actions"])
        t = self.policy.tokens
        tokens = torch.cat([t.interleave(obs[:, :-1], act), t.embed_obs(obs[:, -1:])], dim=1)
        return self.norm.denorm("act", self.policy.read(self.policy.hidden(tokens, 0)[:, -1])[
            "action"])
