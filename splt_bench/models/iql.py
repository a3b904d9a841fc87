"""Implicit Q-Learning (Kostrikov et al. 2022), as in the SPLT repo's rlkit-style IQL.

Twin Q and a V network (MLPs), a Gaussian actor with a state-independent log-std squashed into
[-6, 0] by a sigmoid, all on normalised observations and actions. One update: V by expectile
regression (tau 0.7) on the target twin-Q minimum; Q towards r + gamma (1 - terminated) V(s');
the actor by advantage-weighted regression with weight min(exp(A / temperature), 100); then a
soft update (5e-3) of the target Qs. Toy values: 3 hidden layers of 256, temperature 10
(the SPLT reference code's IQL baseline). Single transitions; only crashes (``terminated``)
stop bootstrapping, where the reference also cut at timeouts. ``return_range`` applies IQL's
D4RL locomotion reward scaling (off by default: the SPLT reference's IQL trains on raw rewards).
"""

from __future__ import annotations

import copy
import itertools
from dataclasses import dataclass

import torch
from torch import nn

from splt_bench.models.sequence import NormalisedModel


@dataclass
class IQLConfig:
    obs_dim: int = 4
    act_dim: int = 1
    hidden: int = 256              # units per hidden layer of the Q, V and actor MLPs
    layers: int = 3                # hidden layers per MLP
    expectile: float = 0.7         # tau of the expectile regression of V on Q
    temperature: float = 10.0      # alpha in exp((Q - V) / alpha); inverse temperature 0.1
    max_weight: float = 100.0
    gamma: float = 0.99
    target_tau: float = 5e-3
    window: int = 1
    history: int = 1
    # IQL's D4RL locomotion rule (its code's ``normalize``): > 0 scales the rewards so that the
    # dataset's episode returns span this range (IQL uses 1000); ``train`` then sets
    # ``reward_scale = return_range / (max return - min return)``. 0 keeps the raw rewards.
    return_range: float = 0.0
    reward_scale: float = 1.0      # rewards are multiplied by this in the Q target


def mlp(inputs: int, hidden: int, layers: int, outputs: int) -> nn.Sequential:
    dims = [inputs] + [hidden] * layers
    body = [m for a, b in itertools.pairwise(dims) for m in (nn.Linear(a, b), nn.ReLU())]
    return nn.Sequential(*body, nn.Linear(dims[-1], outputs))


def expectile_loss(diff: torch.Tensor, expectile: float) -> torch.Tensor:
    """mean(|tau - 1(u < 0)| u^2) of u = target - prediction."""
    weight = torch.where(diff < 0, 1.0 - expectile, expectile)
    return (weight * diff ** 2).mean()


class IQL(NormalisedModel):
    def __init__(self, cfg: IQLConfig) -> None:
        super().__init__(cfg, ("obs", "act"))
        sa = cfg.obs_dim + cfg.act_dim
        self.q1, self.q2 = mlp(sa, cfg.hidden, cfg.layers, 1), mlp(sa, cfg.hidden, cfg.layers, 1)
        self.v = mlp(cfg.obs_dim, cfg.hidden, cfg.layers, 1)
        self.actor = mlp(cfg.obs_dim, cfg.hidden, cfg.layers, cfg.act_dim)
        self.log_std_logit = nn.Parameter(torch.zeros(cfg.act_dim))
        self.q1_target, self.q2_target = copy.deepcopy(self.q1), copy.deepcopy(self.q2)
        for p in [*self.q1_target.parameters(), *self.q2_target.parameters()]:
            p.requires_grad_(False)

    def loss(self, batch: dict[str, torch.Tensor]) -> tuple[torch.Tensor, dict[str, float]]:
        cfg = self.cfg
        s = self.norm.norm("obs", batch["observations"][:, 0])
        a = self.norm.norm("act", batch["actions"][:, 0])
        s2 = self.norm.norm("obs", batch["next_observations"][:, 0])
        r, done = batch["rewards"][:, 0] * cfg.reward_scale, batch["terminals"][:, 0]
        sa = torch.cat([s, a], dim=-1)
        with torch.no_grad():
            q_target = torch.minimum(self.q1_target(sa), self.q2_target(sa))[:, 0]
            next_v = self.v(s2)[:, 0]
        v = self.v(s)[:, 0]
        v_loss = expectile_loss(q_target - v, cfg.expectile)
        target = r + cfg.gamma * (1.0 - done) * next_v
        q_loss = ((self.q1(sa)[:, 0] - target) ** 2).mean() + (
            (self.q2(sa)[:, 0] - target) ** 2).mean()
        weight = torch.exp((q_target - v.detach()) / cfg.temperature).clamp(max=cfg.max_weight)
        dist = torch.distributions.Normal(self.actor(s), self.std())
        actor_loss = -(weight * dist.log_prob(a).sum(-1)).mean()
        loss = v_loss + q_loss + actor_loss
        return loss, {"loss": loss.item(), "v": v_loss.item(), "q": q_loss.item(),
                      "actor": actor_loss.item()}

    def std(self) -> torch.Tensor:
        return torch.exp(-6.0 * torch.sigmoid(self.log_std_logit))     # log-std in [-6, 0]

    @torch.no_grad()
    def after_update(self) -> None:
        tau = self.cfg.target_tau
        for net, target in ((self.q1, self.q1_target), (self.q2, self.q2_target)):
            for p, t in zip(net.parameters(), target.parameters(), strict=True):
                t.mul_(1.0 - tau).add_(tau * p)

    @torch.inference_mode()
    def act(self, context: dict[str, torch.Tensor]) -> torch.Tensor:
        """Deterministic mean action (N, A) for the last observation of each context."""
        s = self.norm.norm("obs", context["observations"][:, -1])
        return self.norm.denorm("act", self.actor(s))
