"""The SPLT Transformer (Villaflor et al., ICML 2022, section 4): a policy VAE and a world VAE.

Four networks on the shared GPT stack, all over the same tokens (one per observation, one per
action, normalised by the dataset statistics):

* world encoder q_w and policy encoder q_pi: full attention, mean over the (unpadded) token
  outputs, an MLP to n independent c-way categoricals, straight-through samples;
* policy decoder f_pi (causal): predicts a_t at the token of o_t;
* world decoder f_w (causal): predicts, at the token of a_t, the normalised delta o_{t+1} - o_t,
  the reward r_t and the discounted return V_t of s_{t+1}.

Each latent becomes one embedding added to every token of its decoder. Loss: 5 x action MSE +
next-observation, reward and value MSEs (normalised units) + beta (KL_w + KL_pi) to the uniform
prior, in bits. ``failure_weight`` (default 1, the paper) re-weights the windows that hold a
failure in the reward and value MSEs, as if they were drawn that many times more often.
Per-task values (the reference configs per task family) are the tasks' ``[models.splt]`` tables.

Difference from the reference code (documented): the encoders average over the unpadded tokens
only; the reference also pools the zero padding past an episode's end.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from splt_bench.models.gpt import GPT, SequenceModelConfig, init_weights
from splt_bench.models.latents import kl_to_uniform_bits, sample_straight_through
from splt_bench.models.sequence import NormalisedModel, StepDecoder, failure_steps, masked_mse
from splt_bench.models.tokens import StepTokens


@dataclass
class SPLTConfig(SequenceModelConfig):
    """SPLT hyperparameters; defaults are the paper's toy values (reference toy config)."""

    c: int = 2                 # values per latent
    n_w: int = 2               # world latents
    n_pi: int = 3              # policy latents (c^(n_w + n_pi) = 32 candidates)
    beta: float = 1e-3         # KL weight
    horizon: int = 5           # h, planning horizon in steps
    gamma: float = 0.99
    action_weight: float = 5.0
    # Windows that hold a failure (a terminal step with a negative reward: a crash) count this
    # many times in the world decoder's reward and value losses. 1 is the paper's loss; above 1
    # is this suite's ablation (issue 15), for failures too rare for an MSE head to learn.
    failure_weight: float = 1.0

    @property
    def plan_steps(self) -> int:
        """Steps the planner's sequences span: ``history`` of context and ``horizon`` ahead."""
        return self.history + self.horizon

    @property
    def untrained_plan_steps(self) -> int:
        """Plan steps past the training window: their positions never received a gradient."""
        return max(0, self.plan_steps - self.window)

    @property
    def block_size(self) -> int:
        return 2 * max(self.window, self.plan_steps)


class Encoder(nn.Module):
    """q(z | trajectory): full attention, masked mean over tokens, MLP to (n, c) logits."""

    def __init__(self, cfg: SPLTConfig, n_latent: int) -> None:
        super().__init__()
        self.n, self.c = n_latent, cfg.c
        self.tokens = StepTokens(cfg.obs_dim, cfg.act_dim, cfg.n_embd, cfg.block_size)
        self.gpt = GPT(cfg.gpt())
        self.head = nn.Sequential(nn.Linear(cfg.n_embd, cfg.n_embd), nn.GELU(),
                                  nn.Linear(cfg.n_embd, n_latent * cfg.c))

    def forward(self, obs: torch.Tensor, act: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        x = self.tokens.interleave(obs, act)
        x = x + self.tokens.positions(0, x.shape[1])
        h = self.gpt(x, causal=False)                                # (B, 2K, E)
        m = mask.repeat_interleave(2, dim=1).unsqueeze(-1)           # (B, 2K, 1)
        pooled = (h * m).sum(1) / m.sum(1).clamp(min=1.0)
        return self.head(pooled).view(-1, self.n, self.c)


class SPLT(NormalisedModel):
    def __init__(self, cfg: SPLTConfig) -> None:
        super().__init__(cfg)
        self.world_encoder = Encoder(cfg, cfg.n_w)
        self.policy_encoder = Encoder(cfg, cfg.n_pi)
        self.policy_decoder = StepDecoder(cfg, cfg.n_pi, {"action": cfg.act_dim})
        self.world_decoder = StepDecoder(cfg, cfg.n_w, {"delta": cfg.obs_dim, "reward": 1,
                                                    "value": 1})
        self.apply(init_weights)

    def loss(self, batch: dict[str, torch.Tensor]) -> tuple[torch.Tensor, dict[str, float]]:
        """Negative ELBOs of both VAEs on a batch of windows (``OfflineDataset.windows`` keys)."""
        nm = self.norm
        mask = batch["mask"]                                           # (B, K)
        obs, act = nm.norm("obs", batch["observations"]), nm.norm("act", batch["actions"])
        delta = nm.norm("delta", batch["next_observations"] - batch["observations"])
        reward = nm.norm("reward", batch["rewards"].unsqueeze(-1))
        value = nm.norm("value", batch["values"].unsqueeze(-1))
        obs, act = obs * mask[..., None], act * mask[..., None]

        logits_w = self.world_encoder(obs, act, mask)
        logits_pi = self.policy_encoder(obs, act, mask)
        z_w, z_pi = sample_straight_through(logits_w), sample_straight_through(logits_pi)

        def mse(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
            return masked_mse(pred, target, mask)

        failed = failure_steps(batch).any(1)                                   # (B,)
        weighted = mask * (1.0 + (self.cfg.failure_weight - 1.0) * failed.float())[:, None]

        tokens_pi = self.policy_decoder.tokens.interleave(obs, act)
        h_pi = self.policy_decoder.hidden(tokens_pi, 0, self.policy_decoder.latent(z_pi))
        action_loss = mse(self.policy_decoder.read(h_pi[:, 0::2])["action"], act)

        tokens_w = self.world_decoder.tokens.interleave(obs, act)
        h_w = self.world_decoder.hidden(tokens_w, 0, self.world_decoder.latent(z_w))
        out = self.world_decoder.read(h_w[:, 1::2])
        obs_loss = mse(out["delta"], delta)
        reward_loss = masked_mse(out["reward"], reward, weighted)
        value_loss = masked_mse(out["value"], value, weighted)

        kl_w, kl_pi = kl_to_uniform_bits(logits_w), kl_to_uniform_bits(logits_pi)
        loss = (self.cfg.action_weight * action_loss + obs_loss + reward_loss + value_loss
                + self.cfg.beta * (kl_w + kl_pi))
        logs = {"loss": loss.item(), "action": action_loss.item(), "obs": obs_loss.item(),
                "reward": reward_loss.item(), "value": value_loss.item(),
                "kl_w": kl_w.item(), "kl_pi": kl_pi.item()}
        return loss, logs
